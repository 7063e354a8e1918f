#include "config/option_reader.hpp"

#include "core/error.hpp"
#include "core/petsc_check.hpp"

#include <cctype>
#include <cmath>
#include <cstdlib>
#include <sstream>

namespace mps {

namespace {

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

} // namespace

std::optional<double> parseReal(const std::string &text) {
  const std::string t = trim(text);
  if (t.empty()) return std::nullopt;
  char *end = nullptr;
  const double v = std::strtod(t.c_str(), &end);
  if (end != t.c_str() + t.size() || !std::isfinite(v)) return std::nullopt;
  return v;
}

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
  const auto v = parseReal(*t);
  if (!v) throw ConfigError("key '" + key + "': '" + *t + "' is not a number");
  return *v;
}

double OptionReader::real(const std::string &key, double fallback) const {
  return has(key) ? real(key) : fallback;
}

int OptionReader::integer(const std::string &key, int fallback) const {
  if (!has(key)) return fallback;
  const double v = real(key);
  if (v != std::floor(v) || std::fabs(v) > 2e9) throw ConfigError("key '" + key + "': expected a whole number");
  return static_cast<int>(v);
}

bool OptionReader::boolean(const std::string &key, bool fallback) const {
  const auto t = text(key);
  if (!t) return fallback;
  std::string v = trim(*t);
  for (char &c : v) c = static_cast<char>(std::tolower(static_cast<unsigned char>(c)));
  if (v == "true" || v == "yes" || v == "on" || v == "1") return true;
  if (v == "false" || v == "no" || v == "off" || v == "0") return false;
  throw ConfigError("key '" + key + "': '" + *t + "' is not true or false");
}

std::string OptionReader::string(const std::string &key, const std::string &fallback) const {
  const auto t = text(key);
  if (!t) return fallback;
  if (t->empty()) throw ConfigError("key '" + key + "' is empty");
  return *t;
}

std::vector<double> OptionReader::reals(const std::string &key, std::size_t count) const {
  const auto t = text(key);
  if (!t) throw ConfigError("missing required key '" + key + "'");
  std::vector<double> values;
  std::stringstream stream(*t);
  std::string item;
  while (std::getline(stream, item, ',')) {
    const auto v = parseReal(item);
    if (!v) throw ConfigError("key '" + key + "': '" + trim(item) + "' is not a number");
    values.push_back(*v);
  }
  if (values.size() != count)
    throw ConfigError("key '" + key + "': expected a list of " + std::to_string(count) + " numbers, got " +
                      std::to_string(values.size()));
  return values;
}

Vec3 OptionReader::vec3(const std::string &key) const {
  const auto v = reals(key, 3);
  return {v[0], v[1], v[2]};
}

std::vector<std::string> OptionReader::allNames() const {
  char *all = nullptr;
  throwOnPetscError(PetscOptionsGetAll(m_options, &all), "PetscOptionsGetAll");
  std::vector<std::string> names;
  std::stringstream stream(all ? all : "");
  std::string word;
  while (stream >> word)
    if (word.size() > 1 && word[0] == '-' && !parseReal(word)) names.push_back(word.substr(1));
  PetscFree(all);
  return names;
}

std::vector<std::string> OptionReader::namesInSection(const std::string &prefix) const {
  std::vector<std::string> out;
  const std::string flat = flatName(prefix).substr(1) + "_";
  for (const std::string &name : allNames()) {
    if (name.size() <= flat.size()) continue;
    bool match = true;
    for (std::size_t i = 0; i < flat.size() && match; ++i)
      match = std::tolower(static_cast<unsigned char>(name[i])) == std::tolower(static_cast<unsigned char>(flat[i]));
    if (match) out.push_back(name);
  }
  return out;
}

} // namespace mps
