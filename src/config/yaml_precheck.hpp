#pragma once
// yaml_precheck: reads a case file with libyaml before PETSc loads it, so that a syntax error,
// an unsupported structure or an unknown key is reported with its file and line.
#include <string>
#include <vector>

namespace mps {

struct FlatYamlKey {
  std::string name;   ///< flattened key ("tank_length"), as PETSc's YAML loader names it
  std::string dotted; ///< the same key as the user wrote its path ("tank.length")
  int line = 0;     ///< 1-based line of the key in the file
};

/// Parses `path` and returns its flattened keys in file order.
/// Throws ConfigError naming file and line for: a missing or unreadable file, a YAML syntax
/// error, a top level that is not a map, a list of maps, an alias, a duplicate key.
std::vector<FlatYamlKey> flattenYamlKeys(const std::string &path);

/// flattenYamlKeys() plus a check of every key against the key table; throws ConfigError
/// "FILE:LINE: unknown key 'a.b'" for the first unknown one.
void precheckCaseFile(const std::string &path);

} // namespace mps
