#pragma once
// OptionReader: typed, checked reads of case keys from a PETSc options database.
// Keys are named as the user writes them ("tank.length"); the reader looks up the flattened
// PETSc option ("-tank_length"), so a value from the case file and one from the command line
// are the same thing. PETSc parses the values (PetscOptionsStringToReal, StringToBool,
// GetStringArray) with its error printing off, after blanks around a number are trimmed (a
// value from a sweep.csv row may end in "\r"; PetscOptionsGetReal would refuse it); every bad
// value throws ConfigError naming the key.
#include "core/vec3.hpp"

#include <petscsys.h>

#include <optional>
#include <string>
#include <utility>
#include <vector>

namespace mps {

class OptionReader {
public:
  /// \param options the database to read (nullptr: PETSc's global one)
  explicit OptionReader(PetscOptions options = nullptr) : m_options(options) {}

  bool has(const std::string &key) const;
  std::optional<std::string> text(const std::string &key) const;
  /// A finite number; PETSc's symbolic values (PETSC_DEFAULT, DECIDE, ...) are no numbers here.
  double real(const std::string &key) const; ///< required
  long integer(const std::string &key) const; ///< required; a whole number
  bool boolean(const std::string &key) const; ///< true/false, yes/no, on/off, 1/0; a bare flag is true
  std::string string(const std::string &key) const; ///< required; not empty
  std::string string(const std::string &key, const std::string &fallback) const;
  /// A list of exactly `count` numbers ("[1, 2, 3]" in YAML, "1,2,3" on the command line).
  std::vector<double> reals(const std::string &key, std::size_t count) const;
  Vec3 vec3(const std::string &key) const;
  /// A list of words ("[a, b]" in YAML, "a,b" on the command line).
  std::vector<std::string> words(const std::string &key) const;

  /// Names (as given, case kept) of the options not read yet that start with `prefix_`.
  std::vector<std::string> namesInSection(const std::string &prefix) const;
  /// Names of the options not read yet (PetscOptionsLeftGet), without the leading '-'.
  std::vector<std::string> unreadNames() const;
  /// Every option not read yet as (name without '-', value as stored; "" for a bare flag), from
  /// PETSc's bookkeeping (PetscOptionsLeftGet), not from re-splitting its text. Unlike the typed
  /// reads, this does not mark an option as read, so PETSc's PetscOptionsLeftGet still tells
  /// which ones the solver never read.
  std::vector<std::pair<std::string, std::string>> unreadOptions() const;

private:
  PetscOptions m_options;
};

} // namespace mps
