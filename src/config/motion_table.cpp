#include "config/motion_table.hpp"

#include "core/error.hpp"

#include <cctype>
#include <cerrno>
#include <cmath>
#include <cstdlib>
#include <cstring>
#include <fstream>
#include <optional>
#include <sstream>

namespace mps {

const char *const kMotionColumnNames[6] = {"surge", "sway", "heave", "roll", "pitch", "yaw"};

namespace {

constexpr int kTimeColumn = -1;
constexpr std::size_t kMinimumRows = 4;

/// Splits a line at commas, semicolons, tabs and spaces; empty fields between separators are dropped.
std::vector<std::string> splitFields(const std::string &line) {
  std::string spaced = line;
  for (char &c : spaced)
    if (c == ',' || c == ';' || c == '\t' || c == '\r') c = ' ';
  std::istringstream stream(spaced);
  std::vector<std::string> fields;
  for (std::string f; stream >> f;) fields.push_back(f);
  return fields;
}

/// A whole field as a finite double; nullopt if any character is left over.
std::optional<double> parseReal(const std::string &text) {
  if (text.empty()) return std::nullopt;
  char *end = nullptr;
  const double v = std::strtod(text.c_str(), &end);
  if (end != text.c_str() + text.size() || !std::isfinite(v)) return std::nullopt;
  return v;
}

bool isSkipped(const std::string &line) {
  const auto first = line.find_first_not_of(" \t\r");
  return first == std::string::npos || line[first] == '#';
}

class MotionFileReader {
public:
  explicit MotionFileReader(const std::string &path) : m_path(path) { m_table.path = path; }

  MotionTable read() {
    std::ifstream in(m_path);
    if (!in) throw ConfigError("motion.file: cannot open '" + m_path + "': " + std::strerror(errno));
    std::string line;
    while (std::getline(in, line)) {
      ++m_line;
      if (isSkipped(line)) continue;
      if (m_columns.empty())
        readHeader(splitFields(line));
      else
        readRow(splitFields(line));
    }
    if (m_columns.empty()) fail(m_line, "no header line (expected column names such as 'time,surge')");
    if (m_table.time.size() < kMinimumRows)
      fail(m_line, "only " + std::to_string(m_table.time.size()) + " rows; at least " + std::to_string(kMinimumRows) +
                       " are needed");
    return m_table;
  }

private:
  [[noreturn]] void fail(int line, const std::string &what) const {
    throw ConfigError("motion.file " + m_path + ":" + std::to_string(line) + ": " + what);
  }

  int columnIndex(const std::string &name) const {
    if (name == "time") return kTimeColumn;
    for (int d = 0; d < 6; ++d)
      if (name == kMotionColumnNames[d]) return d;
    fail(m_line, "unknown column '" + name + "' (expected time and any of surge sway heave roll pitch yaw)");
  }

  void readHeader(const std::vector<std::string> &names) {
    bool has_time = false;
    for (std::string name : names) {
      for (char &ch : name) ch = static_cast<char>(std::tolower(static_cast<unsigned char>(ch)));
      const int c = columnIndex(name);
      for (int seen : m_columns)
        if (seen == c) fail(m_line, "column '" + name + "' appears twice");
      has_time = has_time || c == kTimeColumn;
      m_columns.push_back(c);
    }
    if (!has_time) fail(m_line, "no 'time' column");
    if (m_columns.size() < 2) fail(m_line, "no motion column (surge sway heave roll pitch yaw)");
  }

  void readRow(const std::vector<std::string> &fields) {
    if (fields.size() != m_columns.size())
      fail(m_line, "expected " + std::to_string(m_columns.size()) + " numbers, got " + std::to_string(fields.size()));
    for (std::size_t k = 0; k < fields.size(); ++k) {
      const auto v = parseReal(fields[k]);
      if (!v) fail(m_line, "'" + fields[k] + "' is not a number");
      const int c = m_columns[k];
      if (c == kTimeColumn) {
        if (!m_table.time.empty() && *v <= m_table.time.back())
          fail(m_line, "time " + fields[k] + " does not increase (previous row: " +
                           std::to_string(m_table.time.back()) + ")");
        m_table.time.push_back(*v);
      } else {
        m_table.value[c].push_back(c >= 3 ? *v * M_PI / 180.0 : *v);
      }
    }
  }

  std::string m_path;
  int m_line = 0;
  std::vector<int> m_columns; ///< per field: kTimeColumn or the DOF index
  MotionTable m_table;
};

} // namespace

MotionTable readMotionTable(const std::string &path) { return MotionFileReader(path).read(); }

} // namespace mps
