#include "config/case_config.hpp"

#include "config/case_key.hpp"
#include "config/option_reader.hpp"
#include "core/dimensions.hpp"
#include "core/error.hpp"

#include <algorithm>
#include <cstdlib>
#include <cctype>
#include <cmath>
#include <filesystem>
#include <sstream>

namespace mps {

namespace {

static_assert(kDofCount == 6, "kMotionColumnNames lists the six DOFs");
const char *const *const kDofNames = kMotionColumnNames;

std::string baseName(const std::string &path) {
  std::string name = path.substr(path.find_last_of('/') == std::string::npos ? 0 : path.find_last_of('/') + 1);
  const auto dot = name.find_last_of('.');
  return dot == std::string::npos ? name : name.substr(0, dot);
}

void require(bool ok, const std::string &message) {
  if (!ok) throw ConfigError(message);
}

std::string str(double v) {
  std::ostringstream s;
  s.precision(10);
  s << v;
  return s.str();
}

std::string lower(std::string s) {
  for (char &ch : s) ch = static_cast<char>(std::tolower(static_cast<unsigned char>(ch)));
  return s;
}

std::string unitSuffix(const CaseKey &key) {
  const bool interval = std::isfinite(key.range.low) && std::isfinite(key.range.high);
  return interval && key.unit != "-" ? " " + key.unit : "";
}

/// "'wall' (wetted ...) or 'sphere' (every ...)"
std::string choiceList(const CaseKey &key) {
  std::string out;
  for (std::size_t i = 0; i < key.choices.size(); ++i) {
    const Choice &c = key.choices[i];
    out += (i == 0 ? "" : i + 1 == key.choices.size() ? " or " : ", ") + ("'" + c.name + "'") +
           (c.meaning.empty() ? "" : " (" + c.meaning + ")");
  }
  return out;
}

bool isChoice(const CaseKey &key, const std::string &word) {
  return std::any_of(key.choices.begin(), key.choices.end(), [&](const Choice &c) { return c.name == word; });
}

/// A given key's value (user units), parsed by its type and checked against its range or choices.
KeyValue readValue(const OptionReader &in, const CaseKey &key) {
  switch (key.type) {
  case KeyType::Real:
  case KeyType::Integer: {
    const double v = key.type == KeyType::Integer ? static_cast<double>(in.integer(key.name)) : in.real(key.name);
    require(key.range.contains(v), key.name + " " + key.range.requirement() + unitSuffix(key) + ", got " + str(v));
    return v;
  }
  case KeyType::Boolean:
    return in.boolean(key.name);
  case KeyType::Choice: {
    const std::string word = in.string(key.name);
    require(isChoice(key, word), key.name + " must be " + choiceList(key) + ", got '" + word + "'");
    return word;
  }
  case KeyType::Text:
    return in.string(key.name);
  case KeyType::Reals:
    return in.reals(key.name, key.count);
  case KeyType::Names: {
    const std::vector<std::string> words = in.words(key.name);
    for (const std::string &word : words)
      require(isChoice(key, word), key.name + ": unknown value '" + word + "' (known: " + choiceList(key) + ")");
    return words;
  }
  }
  throw ConfigError("key '" + key.name + "' has no type");
}

/// Every plain key of the table, in table order: its given value, else its default, else its
/// derived value (which sees the keys above it); a missing required key is an error.
void readTableKeys(const OptionReader &in, CaseConfig &c) {
  for (const CaseKey &key : caseKeys()) {
    if (key.isPattern()) continue;
    if (in.has(key.name)) {
      const KeyValue value = readValue(in, key);
      if (key.store) key.store(c, value);
    } else if (key.required) {
      throw ConfigError("missing required key '" + key.name + "'");
    } else if (key.fallback && key.store) {
      key.store(c, *key.fallback);
    } else if (key.derive) {
      key.derive(c);
    }
  }
}

/// fluid.depth or fluid.box (one of them), inside the tank.
void readFluid(const OptionReader &in, CaseConfig &c) {
  const bool has_depth = in.has("fluid.depth"), has_box = in.has("fluid.box");
  require(has_depth != has_box, has_depth ? "give fluid.depth or fluid.box, not both"
                                          : "missing required key 'fluid.depth' (or 'fluid.box')");
  if (has_depth) {
    const double depth = in.real("fluid.depth");
    require(depth <= c.tank_size.z, "fluid.depth " + str(depth) + " exceeds tank.height " + str(c.tank_size.z));
    require(depth < c.tank_size.z, "fluid.depth " + str(depth) + " fills the tank: a free surface is needed "
                                   "(the PPE has no pressure reference without one)");
    c.fluid_lo = {0, 0, 0};
    c.fluid_hi = {c.tank_size.x, c.tank_size.y, depth};
    return;
  }
  for (int d = 0; d < 3; ++d) {
    require(c.fluid_lo[d] < c.fluid_hi[d], "fluid.box is empty: x0, y0, z0 must be below x1, y1, z1");
    require(c.fluid_lo[d] >= 0 && c.fluid_hi[d] <= c.tank_size[d] * (1 + 1e-12),
            "fluid.box [" + str(c.fluid_lo[d]) + ", " + str(c.fluid_hi[d]) + "] along " + "xyz"[d] +
                " lies outside the tank [0, " + str(c.tank_size[d]) + "]");
  }
}

void checkSpacingAndTime(const CaseConfig &c) {
  double smallest = 1e300; // over the resolved sides: a 2D run ignores the width
  for (int d = 0; d < 3; ++d)
    if (resolvesAxis(c.dimensions, d)) smallest = std::fmin(smallest, c.tank_size[d]);
  require(c.spacing <= smallest / 4, "particles.spacing " + str(c.spacing) +
                                         " is too coarse: the smallest tank side holds fewer than 4 particles");
  for (int d = 0; d < 3; ++d)
    require(!resolvesAxis(c.dimensions, d) || c.fluid_hi[d] - c.fluid_lo[d] >= c.spacing * (1 - 1e-9),
            std::string("the fluid is thinner than one particle spacing along ") + "xyz"[d]);
  require(c.dt <= c.time_end, "time.dt " + str(c.dt) + " exceeds time.end " + str(c.time_end));
  // the Courant limit lets a particle move courant l0 in a step; the halo holds 0.5 (skin - list skin) l0
  const double reach = 0.5 * (c.skin - kNeighborListSkin);
  require(c.courant <= reach * (1 + 1e-12),
          "time.courant " + str(c.courant) + " lets a particle move " + str(c.courant) + " l0 in a step, more than the " +
              str(reach) + " l0 the halo reaches with particles.skin " + str(c.skin) + ": lower time.courant to " +
              str(reach) + " or raise particles.skin to " + str(2 * c.courant + kNeighborListSkin));
}

/// motion.file as given: relative to the case file's folder unless absolute.
std::string motionFilePath(const std::string &given, const std::string &case_file) {
  const std::filesystem::path p(given);
  if (p.is_absolute()) return given;
  return (std::filesystem::path(case_file).parent_path() / p).lexically_normal().string();
}

/// Reads motion.file and checks that it covers the run and that no DOF is given twice.
void readMotionFile(const OptionReader &in, CaseConfig &c) {
  const std::string path = motionFilePath(in.string("motion.file"), c.case_file);
  c.motion.table = readMotionTable(path);
  const MotionTable &t = c.motion.table;
  require(t.firstTime() <= 0.0, "motion.file " + path + " starts at t = " + str(t.firstTime()) +
                                    " s; it must start at or before t = 0");
  require(t.lastTime() >= c.time_end * (1 - 1e-12), "motion.file " + path + " ends at t = " + str(t.lastTime()) +
                                                        " s, before time.end = " + str(c.time_end) + " s");
  for (int d = 0; d < kDofCount; ++d)
    require(!(t.has(d) && c.motion.dof[d].amplitude != 0.0),
            std::string("motion.") + kDofNames[d] + " is given twice: by a column of motion.file " + path +
                " and by motion." + kDofNames[d] + ".amplitude");
}

/// True for the DOFs that keep the x-z plane: surge (0), heave (2), pitch (4).
bool movesInPlane(int dof) { return dof == 0 || dof == 2 || dof == 4; }

void readMotion(const OptionReader &in, CaseConfig &c) {
  for (int d = 0; d < kDofCount; ++d) {
    const std::string base = std::string("motion.") + kDofNames[d];
    if (c.motion.dof[d].amplitude != 0.0)
      require(c.motion.dof[d].omega > 0, base + ".amplitude is set but no omega: give " + base + ".omega or motion.omega");
    require(c.dimensions == 3 || movesInPlane(d) || c.motion.dof[d].amplitude == 0.0,
            base + ".amplitude is set, but tank.dimensions 2 runs the x-z plane: only surge, heave and pitch move it");
  }
  if (in.has("motion.file")) readMotionFile(in, c);
  for (int d = 0; d < kDofCount; ++d)
    require(c.dimensions == 3 || movesInPlane(d) || !c.motion.fromTable(d),
            "motion.file " + c.motion.table.path + " has a " + kDofNames[d] +
                " column, but tank.dimensions 2 runs the x-z plane: only surge, heave and pitch move it");
}

/// A 2D run's probe must not lie on a y wall, which the x-z plane does not have.
void requireNoYWallProbe(const CaseConfig &c, const Probe &p) {
  double nearest_resolved = 1e300;
  for (int d : {0, 2}) nearest_resolved = std::min({nearest_resolved, p.position[d], c.tank_size[d] - p.position[d]});
  const double nearest_y = std::min(p.position.y, c.tank_size.y - p.position.y);
  require(nearest_y > 0.5 * c.spacing || nearest_resolved <= 0.5 * c.spacing,
          "probe '" + p.name + "' lies on the y wall at y = " + str(p.position.y) +
              ", which tank.dimensions 2 (the x-z plane) does not have: put it on an x or z wall");
}

void readProbes(const OptionReader &in, CaseConfig &c) {
  for (const std::string &name : in.namesInSection("probes")) {
    const std::string probe_name = name.substr(std::string("probes_").size());
    Probe p{probe_name, in.vec3("probes." + probe_name)};
    for (int d = 0; d < 3; ++d)
      require(p.position[d] >= -1e-9 && p.position[d] <= c.tank_size[d] + 1e-9,
              "probe '" + probe_name + "' at " + "xyz"[d] + " = " + str(p.position[d]) + " lies outside the tank [0, " +
                  str(c.tank_size[d]) + "]");
    if (c.dimensions == 2) {
      requireNoYWallProbe(c, p);
      p.position.y = c.planeY(); // the plane's particles all stand there
    }
    c.probes.push_back(p);
  }
}

/// A wall probe reads the wall particles behind the nearest tank face: it must lie on that face
/// (within l0/2), or it would read the pressure of a wall it is not on.
void requireWallProbes(const CaseConfig &c) {
  if (c.probe_mode != ProbeMode::Wall) return;
  for (const Probe &p : c.probes) {
    double nearest = 1e300;
    for (int d = 0; d < 3; ++d)
      if (resolvesAxis(c.dimensions, d)) nearest = std::min({nearest, p.position[d], c.tank_size[d] - p.position[d]});
    require(nearest <= 0.5 * c.spacing, "probe '" + p.name + "' lies " + str(nearest) +
                                            " m from the nearest tank wall: a wall probe (output.probe_mode wall) "
                                            "must lie on a wall, within l0/2; or use output.probe_mode sphere");
  }
}

void readGauges(const OptionReader &in, CaseConfig &c) {
  for (const std::string &name : in.namesInSection("gauges")) {
    const std::string gauge_name = name.substr(std::string("gauges_").size());
    const auto xy = in.reals("gauges." + gauge_name, 2);
    for (int d = 0; d < 2; ++d)
      require(xy[d] >= -1e-9 && xy[d] <= c.tank_size[d] + 1e-9,
              "gauge '" + gauge_name + "' at " + "xy"[d] + " = " + str(xy[d]) + " lies outside the tank [0, " +
                  str(c.tank_size[d]) + "]");
    c.gauges.push_back({gauge_name, xy[0], c.dimensions == 2 ? c.planeY() : xy[1]});
  }
}

/// The ppe.* options as given, for case_resolved.yaml. PETSc's KSP reads them itself; they are
/// not marked as read here, so that PressureSolver::settings() can name those it never read.
void readSolverOptions(const OptionReader &in, CaseConfig &c) {
  const std::string prefix = "ppe_";
  for (const auto &[name, value] : in.unreadOptions())
    if (name.size() > prefix.size() && lower(name.substr(0, prefix.size())) == prefix)
      c.solver_options.push_back({name.substr(prefix.size()), value});
  // mpslosh's own ppe_ options (PressureSolver registers them for -help): a bad value is the
  // case's error, found here on every rank alike, not a PETSc failure in the solver's set-up
  auto requireChoice = [](const SolverOption &o, const auto &choices) {
    std::string listed;
    for (const char *choice : choices) {
      if (o.value == choice) return;
      listed += (listed.empty() ? "" : " or ") + std::string(choice);
    }
    throw ConfigError("-ppe_" + o.name + " must be " + listed + ", got '" + o.value + "'");
  };
  for (const SolverOption &o : c.solver_options) {
    const std::string name = lower(o.name);
    if (name == "mat_type") requireChoice(o, kPpeMatrixTypes);
    if (name == "amg_stencil") requireChoice(o, kPpeAmgStencils);
    if (name == "setup_every") {
      char *end = nullptr;
      const long every = std::strtol(o.value.c_str(), &end, 10);
      require(!o.value.empty() && *end == '\0' && every >= 1,
              "-ppe_setup_every must be a whole number of at least 1, got '" + o.value + "'");
    }
  }
}

/// Checks between mps keys (each key's own range is the key table's).
void checkMps(const MpsParameters &m) {
  require(m.re_laplacian >= m.re_gradient,
          "mps.re_laplacian must lie in [re_gradient, 8) l0, got " + str(m.re_laplacian));
  require(m.surface_low <= m.surface_high, "need 0 < mps.surface_low <= mps.surface_high <= 1");
}

/// Options of the command line only, no case keys.
void readCommandLine(const OptionReader &in, CaseConfig &c) {
  c.restart = in.string("restart", "");
  c.force = in.has("force");
  c.dry_run = in.has("dry_run");
  c.help = in.has("help");
}

/// An ordered map of the resolved values: section -> key -> value, or key -> {member: value}.
struct YamlEntry {
  std::string name, value;
  std::vector<std::pair<std::string, std::string>> members; ///< a flow map (motion.surge: {amplitude: ...})
};
struct YamlSection {
  std::string name, value; ///< value: a top-level scalar (gravity)
  std::vector<YamlEntry> entries;
};

template <class T> T &findOrAdd(std::vector<T> &items, const std::string &name) {
  for (T &item : items)
    if (item.name == name) return item;
  items.push_back({name, "", {}});
  return items.back();
}

std::string yamlText(const KeyValue &value) {
  const std::string text = formatValue(value);
  return text.empty() ? "\"\"" : text;
}

std::string yamlOf(const std::vector<KeyedValue> &values) {
  std::vector<YamlSection> sections;
  for (const KeyedValue &v : values) {
    const auto first = v.key.find('.');
    YamlSection &section = findOrAdd(sections, v.key.substr(0, first));
    if (first == std::string::npos) {
      section.value = yamlText(v.value);
      continue;
    }
    const std::string rest = v.key.substr(first + 1);
    const auto second = rest.find('.');
    YamlEntry &entry = findOrAdd(section.entries, rest.substr(0, second));
    if (second == std::string::npos)
      entry.value = yamlText(v.value);
    else
      entry.members.push_back({rest.substr(second + 1), yamlText(v.value)});
  }
  std::ostringstream y;
  for (const YamlSection &s : sections) {
    if (s.entries.empty()) {
      y << s.name << ": " << s.value << "\n";
      continue;
    }
    y << s.name << ":\n";
    for (const YamlEntry &e : s.entries) {
      y << "  " << e.name << ": ";
      if (e.members.empty()) y << e.value;
      for (std::size_t i = 0; i < e.members.size(); ++i)
        y << (i == 0 ? "{" : ", ") << e.members[i].first << ": " << e.members[i].second << (i + 1 == e.members.size() ? "}" : "");
      y << "\n";
    }
  }
  return y.str();
}

/// The solver's settings in effect, then every other ppe option given (PETSc option names ignore case).
std::vector<SolverOption> solverOptionsInEffect(const CaseConfig &c, const std::vector<SolverOption> &settings) {
  std::vector<SolverOption> out = settings;
  for (const SolverOption &given : c.solver_options) {
    const bool known = std::any_of(out.begin(), out.end(), [&](const SolverOption &o) { return lower(o.name) == lower(given.name); });
    if (!known) out.push_back(given);
  }
  return out;
}

} // namespace

bool MotionConfig::translates() const {
  for (int d = 0; d < 3; ++d)
    if (dof[d].amplitude != 0 || fromTable(d)) return true;
  return false;
}
bool MotionConfig::rotates() const {
  for (int d = 3; d < 6; ++d)
    if (dof[d].amplitude != 0 || fromTable(d)) return true;
  return false;
}

long CaseConfig::stepCount() const { return static_cast<long>(std::ceil(time_end / dt - 1e-9)); }

double CaseConfig::densityTimeScale() const {
  return mps.density_time_scale > 0 ? mps.density_time_scale
                                    : kDensityTimeFactor * spacingCrossingTime(spacing, gravity, depth());
}

double CaseConfig::calmStep() const { return calmStepLimit(spacing, gravity, depth()); }

CaseConfig defaultCaseConfig() {
  CaseConfig c;
  for (const CaseKey &key : caseKeys())
    if (key.fallback && key.store) key.store(c, *key.fallback);
  return c;
}

CaseConfig readCaseConfig(const std::string &case_file, PetscOptions options) {
  const OptionReader in(options);
  CaseConfig c;
  c.case_file = case_file;
  c.case_name = baseName(case_file);
  readTableKeys(in, c);
  readFluid(in, c);
  checkSpacingAndTime(c);
  readMotion(in, c);
  readProbes(in, c);
  readGauges(in, c);
  requireWallProbes(c);
  checkMps(c.mps);
  readSolverOptions(in, c);
  readCommandLine(in, c);
  return c;
}

void rejectUnknownCaseOptions(PetscOptions options) {
  for (const std::string &name : OptionReader(options).unreadNames()) // all: nothing is read yet
    if (isInCaseSection(name) && !isKnownCaseKey(name))
      throw ConfigError("unknown option -" + name + " (see the case-file keys in docs/case-file.md)");
}

std::string toYaml(const CaseConfig &c, const SolverSettings &solver) {
  std::vector<KeyedValue> values;
  for (const CaseKey &key : caseKeys())
    if (key.load)
      for (const KeyedValue &v : key.load(c)) values.push_back(v);
  for (const SolverOption &o : solverOptionsInEffect(c, solver.in_effect)) values.push_back({"ppe." + o.name, o.value});
  std::string unread;
  for (const std::string &name : solver.unread) unread += (unread.empty() ? "" : ", ") + name;
  if (!unread.empty()) unread = "# ppe options the solver had not read when it was set up (misspelled?): " + unread + "\n";
  return "# resolved configuration of " + c.case_file + " (every value, defaults included)\n" + yamlOf(values) + unread;
}

} // namespace mps
