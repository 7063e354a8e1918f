#pragma once
// OptionReader: typed, checked reads of case keys from a PETSc options database.
// Keys are named as the user writes them ("tank.length"); the reader looks up the flattened
// PETSc option ("-tank_length"), so a value from the case file and one from the command line
// are the same thing. Every bad value throws ConfigError naming the key.
#include "core/vec3.hpp"

#include <petscsys.h>

#include <optional>
#include <string>
#include <vector>

namespace mps {

class OptionReader {
public:
  /// \param options the database to read (nullptr: PETSc's global one)
  explicit OptionReader(PetscOptions options = nullptr) : m_options(options) {}

  bool has(const std::string &key) const;
  std::optional<std::string> text(const std::string &key) const;
  double real(const std::string &key) const; ///< required
  double real(const std::string &key, double fallback) const;
  int integer(const std::string &key, int fallback) const;
  bool boolean(const std::string &key, bool fallback) const; ///< true/false, yes/no, on/off, 1/0
  std::string string(const std::string &key, const std::string &fallback) const;
  /// A list of exactly `count` numbers ("[1, 2, 3]" in YAML, "1,2,3" on the command line).
  std::vector<double> reals(const std::string &key, std::size_t count) const;
  Vec3 vec3(const std::string &key) const;

  /// Names (as given, case kept) of all options in the database that start with `prefix_`.
  std::vector<std::string> namesInSection(const std::string &prefix) const;
  /// Names of all options in the database, without the leading '-'.
  std::vector<std::string> allNames() const;

private:
  PetscOptions m_options;
};

/// Parses a whole string as a finite double; nullopt if any character is left over.
std::optional<double> parseReal(const std::string &text);

} // namespace mps
