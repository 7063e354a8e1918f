#include "config/yaml_precheck.hpp"

#include "config/case_key.hpp"
#include "core/error.hpp"

#include <yaml.h>

#include <cerrno>
#include <cstdio>
#include <cstring>
#include <memory>
#include <set>

namespace mps {

namespace {

struct Frame {
  bool is_map = true;
  bool expecting_key = true;
  std::string key; ///< the key whose value is being read (maps only)
  int key_line = 0;
};

std::string joinPath(const std::vector<std::string> &path, const std::string &key, char separator = '_') {
  std::string out;
  for (const std::string &p : path) out += p + separator;
  return out + key;
}

class YamlWalker {
public:
  explicit YamlWalker(const std::string &path) : m_path(path) {}

  std::vector<FlatYamlKey> run(FILE *file) {
    yaml_parser_t parser;
    yaml_parser_initialize(&parser);
    std::unique_ptr<yaml_parser_t, void (*)(yaml_parser_t *)> guard(&parser, yaml_parser_delete);
    yaml_parser_set_input_file(&parser, file);
    bool saw_document_content = false;
    for (;;) {
      yaml_event_t event;
      if (!yaml_parser_parse(&parser, &event))
        fail(static_cast<int>(parser.problem_mark.line) + 1,
             std::string("YAML syntax error: ") + (parser.problem ? parser.problem : "unknown"));
      const int line = static_cast<int>(event.start_mark.line) + 1;
      const yaml_event_type_t type = event.type;
      std::string scalar;
      if (type == YAML_SCALAR_EVENT)
        scalar.assign(reinterpret_cast<const char *>(event.data.scalar.value), event.data.scalar.length);
      yaml_event_delete(&event);
      if (type == YAML_STREAM_END_EVENT) break;
      if (type == YAML_MAPPING_START_EVENT || type == YAML_SEQUENCE_START_EVENT || type == YAML_SCALAR_EVENT)
        saw_document_content = true;
      handle(type, scalar, line);
    }
    if (!saw_document_content) fail(1, "the case file is empty");
    return m_keys;
  }

private:
  [[noreturn]] void fail(int line, const std::string &what) const {
    throw ConfigError(m_path + ":" + std::to_string(line) + ": " + what);
  }

  void record(const std::string &key, int line) {
    const std::string flat = joinPath(m_map_path, key);
    const std::string dotted = joinPath(m_map_path, key, '.');
    if (!m_seen.insert(flat).second) fail(line, "duplicate key '" + dotted + "'");
    m_keys.push_back({flat, dotted, line});
  }

  void handle(yaml_event_type_t type, const std::string &scalar, int line) {
    switch (type) {
    case YAML_MAPPING_START_EVENT:
      if (m_stack.empty()) {
        m_stack.push_back({});
      } else if (!m_stack.back().is_map) {
        fail(line, "a list of maps is not supported (under '" + joinPath(m_map_path, m_stack.back().key, '.') + "')");
      } else {
        m_map_path.push_back(m_stack.back().key);
        m_stack.push_back({});
      }
      break;
    case YAML_MAPPING_END_EVENT:
      m_stack.pop_back();
      if (!m_stack.empty()) {
        m_map_path.pop_back();
        m_stack.back().expecting_key = true;
      }
      break;
    case YAML_SEQUENCE_START_EVENT:
      if (m_stack.empty()) fail(line, "the top level of a case file must be a map of sections");
      if (!m_stack.back().is_map) fail(line, "nested lists are not supported");
      record(m_stack.back().key, m_stack.back().key_line);
      m_stack.push_back({false, false, "", line});
      break;
    case YAML_SEQUENCE_END_EVENT:
      m_stack.pop_back();
      m_stack.back().expecting_key = true;
      break;
    case YAML_SCALAR_EVENT:
      if (m_stack.empty()) fail(line, "the top level of a case file must be a map of sections");
      if (!m_stack.back().is_map) break; // a list element
      if (m_stack.back().expecting_key) {
        if (scalar.empty()) fail(line, "empty key");
        m_stack.back().key = scalar;
        m_stack.back().key_line = line;
        m_stack.back().expecting_key = false;
      } else {
        record(m_stack.back().key, m_stack.back().key_line);
        m_stack.back().expecting_key = true;
      }
      break;
    case YAML_ALIAS_EVENT:
      fail(line, "YAML aliases are not supported");
    default:
      break;
    }
  }

  std::string m_path;
  std::vector<Frame> m_stack;
  std::vector<std::string> m_map_path;
  std::vector<FlatYamlKey> m_keys;
  std::set<std::string> m_seen;
};

} // namespace

std::vector<FlatYamlKey> flattenYamlKeys(const std::string &path) {
  FILE *file = std::fopen(path.c_str(), "rb");
  if (!file) throw ConfigError("cannot open case file '" + path + "': " + std::strerror(errno));
  std::unique_ptr<FILE, int (*)(FILE *)> closer(file, std::fclose);
  return YamlWalker(path).run(file);
}

void precheckCaseFile(const std::string &path) {
  for (const FlatYamlKey &key : flattenYamlKeys(path))
    if (!isKnownCaseKey(key.name))
      throw ConfigError(path + ":" + std::to_string(key.line) + ": unknown key '" + key.dotted +
                        "' (see the case-file keys in docs/case-file.md)");
}

} // namespace mps
