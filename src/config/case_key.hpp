#pragma once
// CaseKey: one row of the table of case keys (config/case_key.cpp), the one place where a key's
// name, type, unit, default, range and meaning are written. The table drives the reader
// (readCaseConfig: parse, default, range check, store), the YAML pre-check and the
// command-line check (which keys exist), case_resolved.yaml (toYaml) and the key table of docs/case-file.md
// (`mpslosh -print_case_keys markdown`, checked in ctest). Checks that involve two keys (fluid
// inside the tank, dt <= end, ...) stay in case_config.cpp with the key's use.
#include <petscsys.h>

#include <functional>
#include <limits>
#include <optional>
#include <string>
#include <variant>
#include <vector>

namespace mps {

struct CaseConfig;

enum class KeyType {
  Real,    ///< a number
  Integer, ///< a whole number
  Boolean, ///< true/false, yes/no, on/off, 1/0
  Choice,  ///< one of the key's choices
  Text,    ///< any non-empty text (a path, a folder, a PETSc option's value)
  Reals,   ///< a list of exactly `count` numbers ("[1, 2, 3]" in YAML, "1,2,3" on the command line)
  Names,   ///< a list of the key's choices
};

/// A value as the user writes it (user units: degrees, not radians).
using KeyValue = std::variant<double, bool, std::string, std::vector<double>, std::vector<std::string>>;

/// A value with the key it belongs to (dotted name; for a pattern key, the key itself: "probes.P").
struct KeyedValue {
  std::string key;
  KeyValue value;
};

/// The interval a number must lie in (in the key's unit), optionally with 0 as an "off" value.
struct Range {
  double low = -std::numeric_limits<double>::infinity();
  double high = std::numeric_limits<double>::infinity();
  bool low_open = true, high_open = true;
  bool zero_allowed = false; ///< 0 is allowed besides the interval ("0 = never")

  bool contains(double v) const;
  std::string text() const;        ///< "> 0", "[0, 0.5]", "0 or > 1"; "" for any number
  std::string requirement() const; ///< "must be positive", "must lie in [0, 1)", ...
};

Range anyNumber();
Range positive();    ///< (0, inf)
Range nonNegative(); ///< [0, inf)
Range atLeast(double low);
Range between(double low, bool low_open, double high, bool high_open);
Range zeroOrAbove(double low); ///< 0, or (low, inf)

struct Choice {
  std::string name;
  std::string meaning; ///< "" when the key's meaning says it all
};

struct CaseKey {
  std::string name; ///< dotted, as the user writes it: "mps.gamma"; a pattern ends in "<name>" or "<option>"
  KeyType type = KeyType::Real;
  std::string unit; ///< SI unit, l0, n0, ... or "-"
  std::optional<KeyValue> fallback; ///< the default, in user units; none: required or derived (see default_text)
  std::string default_text; ///< the table's default when there is no fallback value ("required", "tank centre")
  Range range;
  std::vector<Choice> choices; ///< Choice and Names keys
  std::size_t count = 0;       ///< Reals keys: the list's length
  std::string meaning;         ///< one line for the key table
  double scale = 1.0; ///< stored value = given value * scale (degrees are stored in radians)
  bool required = false;
  /// Stores a given or default value (user units) into the configuration; empty: read by hand in
  /// case_config.cpp (fluid.depth, motion.file and the patterns: probes, gauges, ppe options).
  std::function<void(CaseConfig &, const KeyValue &)> store;
  /// Sets the value of a key that was not given and has no fixed default (motion.center: the tank
  /// centre); runs in table order, after every key above it.
  std::function<void(CaseConfig &)> derive;
  /// The resolved values for case_resolved.yaml (empty: not written).
  std::function<std::vector<KeyedValue>(const CaseConfig &)> load;

  bool isPattern() const { return name.back() == '>'; }
  /// "probes." for "probes.<name>"; "" for a plain key.
  std::string patternPrefix() const;
  /// The flattened PETSc option name without '-': "mps_gamma" (a pattern: its prefix, "probes_").
  std::string flatName() const;
};

/// Every key a case may set, in the order of docs/case-file.md's table and case_resolved.yaml.
const std::vector<CaseKey> &caseKeys();

/// The row of a plain key ("mps.gamma"); throws std::out_of_range for another name.
const CaseKey &caseKey(const std::string &dotted_name);

/// True when `flat_key` is a case key: listed, a probe (`probes_NAME`), a gauge (`gauges_NAME`) or a
/// solver option (`ppe_...`).
bool isKnownCaseKey(const std::string &flat_key);

/// True when `flat_key` lies in one of the case file's sections (tank_, fluid_, motion_, ...),
/// so that a command-line option of that shape must be a known key.
bool isInCaseSection(const std::string &flat_key);

/// A value as text: YAML flow style ("[1, 2, 3]", "true", "0.01"; numbers with 12 digits).
std::string formatValue(const KeyValue &value);

/// The key table as Markdown (docs/case-file.md's table): key, type, unit, default, range, meaning.
/// Rows that differ only in the key's name are merged into one.
std::string caseKeysMarkdown();

/// The key table as JSON, one object a key: key, flat (PETSc option name), type, unit, default
/// (null when required or derived; default_text says what), range, choices, meaning. For scripts
/// that need the defaults (scripts/estimate.py, checked in ctest).
std::string caseKeysJson();

/// Registers every case key with PETSc's options database (PetscOptionsBegin), so that -help
/// lists each as -section_key with its value now, its default, unit, range and meaning. Queries
/// the keys (marks them as used): call after the case is read.
PetscErrorCode listCaseKeysForHelp(MPI_Comm comm);

} // namespace mps
