#include "config/option_reader.hpp"

#include "core/error.hpp"
#include "core/petsc_check.hpp"

#include <cctype>
#include <cmath>
#include <cstdlib>
#include <sstream>

namespace mps {

namespace {

constexpr PetscInt kMostWords = 64;

std::string flatName(const std::string &key) {
  std::string flat = "-" + key;
  for (char &c : flat)
    if (c == '.') c = '_';
  return flat;
}

std::string trim(const std::string &s) {
  std::size_t b = 0, e = s.size();
  while (b < e && std::isspace(static_cast<unsigned char>(s[b]))) ++b;
  while (e > b && std::isspace(static_cast<unsigned char>(s[e - 1]))) --e;
  return s.substr(b, e - b);
}

/// Runs a PETSc options query with PETSc's error printing off: a bad value is the user's
/// error, reported by the caller in one line, not a PETSc traceback. True when it succeeded.
template <class Query> bool quietly(Query query) {
  throwOnPetscError(PetscPushErrorHandler(PetscReturnErrorHandler, nullptr), "PetscPushErrorHandler");
  const PetscErrorCode code = query();
  throwOnPetscError(PetscPopErrorHandler(), "PetscPopErrorHandler");
  return code == 0;
}

/// PETSc also reads PETSC_DEFAULT, DECIDE, inf, nan and hex as numbers; a case key's number holds
/// digits, signs, points and exponents only.
bool looksNumeric(const std::string &text) {
  return !text.empty() && text.find_first_not_of("0123456789+-.eE") == std::string::npos;
}

/// One number of key `key` (blanks around it ignored: a sweep.csv row may end in "\r"), parsed
/// by PETSc (PetscOptionsStringToReal); finite.
double number(const std::string &key, const std::string &text) {
  const std::string t = trim(text);
  PetscReal value = 0;
  const bool parsed = looksNumeric(t) && quietly([&] { return PetscOptionsStringToReal(t.c_str(), &value); });
  if (!parsed || !std::isfinite(value)) throw ConfigError("key '" + key + "': '" + t + "' is not a number");
  return value;
}

} // namespace

bool OptionReader::has(const std::string &key) const {
  PetscBool set = PETSC_FALSE;
  throwOnPetscError(PetscOptionsHasName(m_options, nullptr, flatName(key).c_str(), &set), "PetscOptionsHasName");
  return set == PETSC_TRUE;
}

std::optional<std::string> OptionReader::text(const std::string &key) const {
  char buffer[PETSC_MAX_PATH_LEN] = {0};
  PetscBool set = PETSC_FALSE;
  throwOnPetscError(PetscOptionsGetString(m_options, nullptr, flatName(key).c_str(), buffer, sizeof buffer, &set),
                    "PetscOptionsGetString");
  if (!set) return std::nullopt;
  return std::string(buffer);
}

double OptionReader::real(const std::string &key) const {
  const auto t = text(key);
  if (!t) throw ConfigError("missing required key '" + key + "'");
  return number(key, *t);
}

long OptionReader::integer(const std::string &key) const {
  const double v = real(key); // PetscOptionsGetInt wraps a number beyond PetscInt silently
  if (v != std::floor(v) || std::fabs(v) > 2e9) throw ConfigError("key '" + key + "': expected a whole number");
  return static_cast<long>(v);
}

bool OptionReader::boolean(const std::string &key) const {
  const auto t = text(key);
  if (!t) throw ConfigError("missing required key '" + key + "'");
  const std::string word = trim(*t);
  if (word.empty()) return true; // a bare flag
  PetscBool value = PETSC_FALSE;
  if (!quietly([&] { return PetscOptionsStringToBool(word.c_str(), &value); }))
    throw ConfigError("key '" + key + "': '" + *t + "' is not true or false");
  return value == PETSC_TRUE;
}

std::string OptionReader::string(const std::string &key) const {
  const auto t = text(key);
  if (!t) throw ConfigError("missing required key '" + key + "'");
  if (t->empty()) throw ConfigError("key '" + key + "' is empty");
  return *t;
}

std::string OptionReader::string(const std::string &key, const std::string &fallback) const {
  return has(key) ? string(key) : fallback;
}

std::vector<double> OptionReader::reals(const std::string &key, std::size_t count) const {
  const auto t = text(key);
  if (!t) throw ConfigError("missing required key '" + key + "'");
  std::vector<double> values;
  std::stringstream stream(*t);
  for (std::string item; std::getline(stream, item, ',');) values.push_back(number(key, item));
  if (values.size() != count)
    throw ConfigError("key '" + key + "': expected a list of " + std::to_string(count) + " numbers, got " +
                      std::to_string(values.size()));
  return values;
}

Vec3 OptionReader::vec3(const std::string &key) const {
  const auto v = reals(key, 3);
  return {v[0], v[1], v[2]};
}

std::vector<std::string> OptionReader::words(const std::string &key) const {
  if (!has(key)) throw ConfigError("missing required key '" + key + "'");
  char *items[kMostWords] = {nullptr};
  PetscInt n = kMostWords;
  PetscBool set = PETSC_FALSE;
  throwOnPetscError(PetscOptionsGetStringArray(m_options, nullptr, flatName(key).c_str(), items, &n, &set),
                    "PetscOptionsGetStringArray");
  std::vector<std::string> out;
  for (PetscInt i = 0; i < n; ++i) {
    std::string word = trim(items[i]);
    word.erase(0, word.find_first_not_of("["));
    word.erase(word.find_last_not_of("]") + 1);
    if (!trim(word).empty()) out.push_back(trim(word));
    PetscFree(items[i]);
  }
  return out;
}

std::vector<std::pair<std::string, std::string>> OptionReader::unreadOptions() const {
  // PETSc's own bookkeeping of the options nobody has looked up: names and values as stored,
  // a value with blanks or a leading '-' included
  PetscInt count = 0;
  char **names = nullptr, **values = nullptr;
  throwOnPetscError(PetscOptionsLeftGet(m_options, &count, &names, &values), "PetscOptionsLeftGet");
  std::vector<std::pair<std::string, std::string>> options;
  for (PetscInt i = 0; i < count; ++i) options.push_back({names[i], values[i] ? values[i] : ""});
  throwOnPetscError(PetscOptionsLeftRestore(m_options, &count, &names, &values), "PetscOptionsLeftRestore");
  return options;
}

std::vector<std::string> OptionReader::unreadNames() const {
  std::vector<std::string> names;
  for (const auto &option : unreadOptions()) names.push_back(option.first);
  return names;
}

std::vector<std::string> OptionReader::namesInSection(const std::string &prefix) const {
  std::vector<std::string> out;
  const std::string flat = flatName(prefix).substr(1) + "_";
  for (const std::string &name : unreadNames()) {
    if (name.size() <= flat.size()) continue;
    bool match = true;
    for (std::size_t i = 0; i < flat.size() && match; ++i)
      match = std::tolower(static_cast<unsigned char>(name[i])) == std::tolower(static_cast<unsigned char>(flat[i]));
    if (match) out.push_back(name);
  }
  return out;
}

} // namespace mps
