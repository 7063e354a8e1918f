#include "config/case_config.hpp"

#include "config/case_schema.hpp"
#include "config/option_reader.hpp"
#include "core/error.hpp"

#include <algorithm>
#include <cmath>
#include <filesystem>
#include <sstream>

namespace mps {

namespace {

constexpr double kDegree = M_PI / 180.0;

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

void readTankAndFluid(const OptionReader &in, CaseConfig &c) {
  c.tank_size = {in.real("tank.length"), in.real("tank.width"), in.real("tank.height")};
  require(c.tank_size.x > 0, "tank.length must be positive, got " + str(c.tank_size.x));
  require(c.tank_size.y > 0, "tank.width must be positive, got " + str(c.tank_size.y));
  require(c.tank_size.z > 0, "tank.height must be positive, got " + str(c.tank_size.z));

  const bool has_depth = in.has("fluid.depth"), has_box = in.has("fluid.box");
  require(has_depth != has_box, has_depth ? "give fluid.depth or fluid.box, not both"
                                          : "missing required key 'fluid.depth' (or 'fluid.box')");
  if (has_depth) {
    const double depth = in.real("fluid.depth");
    require(depth > 0, "fluid.depth must be positive, got " + str(depth));
    require(depth <= c.tank_size.z, "fluid.depth " + str(depth) + " exceeds tank.height " + str(c.tank_size.z));
    require(depth < c.tank_size.z, "fluid.depth " + str(depth) + " fills the tank: a free surface is needed "
                                   "(the PPE has no pressure reference without one)");
    c.fluid_lo = {0, 0, 0};
    c.fluid_hi = {c.tank_size.x, c.tank_size.y, depth};
  } else {
    const auto b = in.reals("fluid.box", 6);
    c.fluid_lo = {b[0], b[1], b[2]};
    c.fluid_hi = {b[3], b[4], b[5]};
    for (int d = 0; d < 3; ++d) {
      require(c.fluid_lo[d] < c.fluid_hi[d], "fluid.box is empty: x0, y0, z0 must be below x1, y1, z1");
      require(c.fluid_lo[d] >= 0 && c.fluid_hi[d] <= c.tank_size[d] * (1 + 1e-12),
              "fluid.box [" + str(c.fluid_lo[d]) + ", " + str(c.fluid_hi[d]) + "] along " + "xyz"[d] +
                  " lies outside the tank [0, " + str(c.tank_size[d]) + "]");
    }
  }
  c.density = in.real("fluid.density", 1000.0);
  c.viscosity = in.real("fluid.viscosity", 1.0e-6);
  c.gravity = in.real("gravity", 9.81);
  require(c.density > 0, "fluid.density must be positive, got " + str(c.density));
  require(c.viscosity >= 0, "fluid.viscosity must not be negative, got " + str(c.viscosity));
  require(c.gravity >= 0, "gravity must not be negative, got " + str(c.gravity));
}

void readParticlesAndTime(const OptionReader &in, CaseConfig &c) {
  c.spacing = in.real("particles.spacing");
  require(c.spacing > 0, "particles.spacing must be positive, got " + str(c.spacing));
  const double smallest = std::fmin(c.tank_size.x, std::fmin(c.tank_size.y, c.tank_size.z));
  require(c.spacing <= smallest / 4, "particles.spacing " + str(c.spacing) +
                                         " is too coarse: the smallest tank side holds fewer than 4 particles");
  for (int d = 0; d < 3; ++d)
    require(c.fluid_hi[d] - c.fluid_lo[d] >= c.spacing * (1 - 1e-9),
            std::string("the fluid is thinner than one particle spacing along ") + "xyz"[d]);
  c.skin = in.real("particles.skin", 0.5);
  require(c.skin > 0 && c.skin <= 2, "particles.skin must lie in (0, 2] (units of l0), got " + str(c.skin));

  c.time_end = in.real("time.end");
  c.dt = in.real("time.dt");
  require(c.time_end > 0, "time.end must be positive, got " + str(c.time_end));
  require(c.dt > 0, "time.dt must be positive, got " + str(c.dt));
  require(c.dt <= c.time_end, "time.dt " + str(c.dt) + " exceeds time.end " + str(c.time_end));
  c.courant = in.real("time.courant", c.courant);
  require(c.courant >= 0 && c.courant <= 0.5, "time.courant must lie in [0, 0.5] (0: fixed dt), got " + str(c.courant));
}

/// motion.file as given: relative to the case file's folder unless absolute.
std::string motionFilePath(const std::string &given, const std::string &case_file) {
  const std::filesystem::path p(given);
  if (p.is_absolute()) return given;
  return (std::filesystem::path(case_file).parent_path() / p).lexically_normal().string();
}

/// Reads motion.file and checks that it covers the run and that no DOF is given twice.
void readMotionFile(const OptionReader &in, CaseConfig &c) {
  const std::string path = motionFilePath(in.string("motion.file", ""), c.case_file);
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

void readMotion(const OptionReader &in, CaseConfig &c) {
  const double default_omega = in.real("motion.omega", 0.0);
  require(default_omega >= 0, "motion.omega must not be negative, got " + str(default_omega));
  c.motion.center = in.has("motion.center") ? in.vec3("motion.center") : 0.5 * c.tank_size;
  for (int d = 0; d < kDofCount; ++d) {
    const std::string base = std::string("motion.") + kDofNames[d];
    const double unit = d < 3 ? 1.0 : kDegree;
    DofMotion &m = c.motion.dof[d];
    m.amplitude = in.real(base + ".amplitude", 0.0) * unit;
    m.omega = in.real(base + ".omega", default_omega);
    m.phase = in.real(base + ".phase", 0.0) * kDegree;
    require(m.omega >= 0, base + ".omega must not be negative, got " + str(m.omega));
    if (m.amplitude != 0.0)
      require(m.omega > 0, base + ".amplitude is set but no omega: give " + base + ".omega or motion.omega");
  }
  if (in.has("motion.file")) readMotionFile(in, c);
}

void readProbes(const OptionReader &in, CaseConfig &c) {
  for (const std::string &name : in.namesInSection("probes")) {
    const std::string probe_name = name.substr(std::string("probes_").size());
    Probe p{probe_name, in.vec3("probes." + probe_name)};
    for (int d = 0; d < 3; ++d)
      require(p.position[d] >= -1e-9 && p.position[d] <= c.tank_size[d] + 1e-9,
              "probe '" + probe_name + "' at " + "xyz"[d] + " = " + str(p.position[d]) + " lies outside the tank [0, " +
                  str(c.tank_size[d]) + "]");
    c.probes.push_back(p);
  }
}

/// A wall probe reads the wall particles behind the nearest tank face: it must lie on that face
/// (within l0/2), or it would read the pressure of a wall it is not on.
void requireWallProbes(const CaseConfig &c) {
  if (c.probe_mode != ProbeMode::Wall) return;
  for (const Probe &p : c.probes) {
    double nearest = 1e300;
    for (int d = 0; d < 3; ++d) nearest = std::min({nearest, p.position[d], c.tank_size[d] - p.position[d]});
    require(nearest <= 0.5 * c.spacing, "probe '" + p.name + "' lies " + str(nearest) +
                                            " m from the nearest tank wall: a wall probe (output.probe_mode wall) "
                                            "must lie on a wall, within l0/2; or use output.probe_mode sphere");
  }
}

/// "velocity, pressure" (YAML list flattened by PETSc) as names, each checked.
std::vector<std::string> fieldList(const std::string &text) {
  static const char *known[] = {"velocity", "pressure", "number_density", "kind", "owner", "id"};
  std::vector<std::string> fields;
  std::string item;
  std::istringstream s(text);
  while (std::getline(s, item, ',')) {
    item.erase(0, item.find_first_not_of(" []"));
    item.erase(item.find_last_not_of(" []") + 1);
    if (item.empty() || item == "position") continue;
    require(std::find(std::begin(known), std::end(known), item) != std::end(known),
            "output.fields: unknown field '" + item + "' (known: position, velocity, pressure, number_density, kind, "
            "owner, id)");
    fields.push_back(item);
  }
  return fields;
}

void readGauges(const OptionReader &in, CaseConfig &c) {
  for (const std::string &name : in.namesInSection("gauges")) {
    const std::string gauge_name = name.substr(std::string("gauges_").size());
    const auto xy = in.reals("gauges." + gauge_name, 2);
    for (int d = 0; d < 2; ++d)
      require(xy[d] >= -1e-9 && xy[d] <= c.tank_size[d] + 1e-9,
              "gauge '" + gauge_name + "' at " + "xy"[d] + " = " + str(xy[d]) + " lies outside the tank [0, " +
                  str(c.tank_size[d]) + "]");
    c.gauges.push_back({gauge_name, xy[0], xy[1]});
  }
}

void readOutputAndMps(const OptionReader &in, CaseConfig &c) {
  c.output_dir = in.string("output.dir", "out/" + c.case_name);
  c.output_every = in.real("output.every", 0.0);
  c.probe_every = in.real("output.probe_every", 0.0);
  c.output_fields = fieldList(in.string("output.fields", "velocity,pressure,number_density,kind,owner,id"));
  c.checkpoint_every = in.real("output.checkpoint_every", 0.0);
  c.checkpoint_keep = in.integer("output.checkpoint_keep", 2);
  c.checkpoint_wall_minutes = in.real("output.checkpoint_wall_minutes", 30.0);
  require(c.checkpoint_wall_minutes >= 0,
          "output.checkpoint_wall_minutes must not be negative, got " + str(c.checkpoint_wall_minutes));
  c.restart = in.string("restart", "");
  c.force = in.has("force");
  require(c.checkpoint_every >= 0, "output.checkpoint_every must not be negative, got " + str(c.checkpoint_every));
  require(c.checkpoint_keep >= 1, "output.checkpoint_keep must be at least 1");
  c.probe_radius = in.real("output.probe_radius", 2.1);
  c.probe_footprint = in.real("output.probe_footprint", 1.0);
  const std::string probe_mode = in.string("output.probe_mode", "wall");
  require(probe_mode == "wall" || probe_mode == "sphere",
          "output.probe_mode must be 'wall' (wetted wall particles in the sensor's footprint) or 'sphere' (every "
          "particle within output.probe_radius), got '" + probe_mode + "'");
  c.probe_mode = probe_mode == "sphere" ? ProbeMode::Sphere : ProbeMode::Wall;
  c.progress_every = in.integer("output.progress_every", 0);
  require(c.output_every >= 0, "output.every must not be negative, got " + str(c.output_every));
  require(c.probe_every >= 0, "output.probe_every must not be negative, got " + str(c.probe_every));
  require(c.probe_radius > 0, "output.probe_radius must be positive, got " + str(c.probe_radius));
  require(c.probe_footprint > 0, "output.probe_footprint must be positive, got " + str(c.probe_footprint));
  require(c.progress_every >= 0, "output.progress_every must not be negative");

  MpsParameters &m = c.mps;
  m.re_gradient = in.real("mps.re_gradient", m.re_gradient);
  m.re_laplacian = in.real("mps.re_laplacian", m.re_laplacian);
  m.gamma = in.real("mps.gamma", m.gamma);
  m.density_time_scale = in.real("mps.density_time_scale", m.density_time_scale);
  m.surface_low = in.real("mps.surface_low", m.surface_low);
  m.surface_high = in.real("mps.surface_high", m.surface_high);
  m.surface_asymmetry = in.real("mps.surface_asymmetry", m.surface_asymmetry);
  const std::string form = in.string("mps.gradient", "conservative");
  require(form == "conservative" || form == "minimum",
          "mps.gradient must be 'conservative' (eq. 5, P_i + P_j) or 'minimum' (P_j - min P), got '" + form + "'");
  m.gradient_form = form == "minimum" ? GradientForm::Minimum : GradientForm::Conservative;
  m.collision_distance = in.real("mps.collision_distance", m.collision_distance);
  m.collision_restitution = in.real("mps.collision_restitution", m.collision_restitution);
  require(m.collision_distance >= 0 && m.collision_distance < 1, "mps.collision_distance must lie in [0, 1) l0");
  require(m.collision_restitution >= 0 && m.collision_restitution <= 1, "mps.collision_restitution must lie in [0, 1]");
  m.clamp_negative_pressure = in.boolean("mps.clamp_negative_pressure", m.clamp_negative_pressure);
  require(m.re_gradient > 1.0 && m.re_gradient < 6.0, "mps.re_gradient must lie in (1, 6) l0, got " + str(m.re_gradient));
  require(m.re_laplacian >= m.re_gradient && m.re_laplacian < 8.0,
          "mps.re_laplacian must lie in [re_gradient, 8) l0, got " + str(m.re_laplacian));
  require(m.gamma >= 0 && m.gamma <= 1, "mps.gamma must lie in [0, 1], got " + str(m.gamma));
  require(m.density_time_scale >= 0, "mps.density_time_scale must not be negative (0: time.dt), got " +
                                         str(m.density_time_scale));
  require(m.surface_low > 0 && m.surface_low <= m.surface_high && m.surface_high <= 1.0,
          "need 0 < mps.surface_low <= mps.surface_high <= 1");
  require(m.surface_asymmetry > 0, "mps.surface_asymmetry must be positive");
}

void readParallel(const OptionReader &in, CaseConfig &c) {
  BalanceSettings &b = c.balance;
  const std::string partitioner = in.string("parallel.partitioner", "metis");
  require(partitioner == "metis" || partitioner == "slabs",
          "parallel.partitioner must be 'metis' or 'slabs', got '" + partitioner + "'");
  b.partitioner = partitioner == "slabs" ? Partitioner::Slabs : Partitioner::Metis;
  b.threshold = in.real("parallel.rebalance_threshold", b.threshold);
  b.interval = in.integer("parallel.rebalance_interval", static_cast<int>(b.interval));
  require(b.threshold == 0 || b.threshold > 1, "parallel.rebalance_threshold must be 0 (never) or above 1, got " +
                                                   str(b.threshold));
  require(b.interval >= 1, "parallel.rebalance_interval must be at least 1 step");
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

CaseConfig readCaseConfig(const std::string &case_file, PetscOptions options) {
  const OptionReader in(options);
  CaseConfig c;
  c.case_file = case_file;
  c.case_name = baseName(case_file);
  readTankAndFluid(in, c);
  readParticlesAndTime(in, c);
  readMotion(in, c);
  readProbes(in, c);
  readGauges(in, c);
  readOutputAndMps(in, c);
  requireWallProbes(c);
  readParallel(in, c);
  return c;
}

void rejectUnknownCaseOptions(PetscOptions options) {
  for (const std::string &name : OptionReader(options).allNames())
    if (isInCaseSection(name) && !isKnownCaseKey(name))
      throw ConfigError("unknown option -" + name + " (see the case-file keys in README.md)");
}

std::string toYaml(const CaseConfig &c) {
  std::ostringstream y;
  y.precision(12);
  auto v3 = [](const Vec3 &v) {
    std::ostringstream s;
    s.precision(12);
    s << "[" << v.x << ", " << v.y << ", " << v.z << "]";
    return s.str();
  };
  y << "# resolved configuration of " << c.case_file << " (every value, defaults included)\n";
  y << "tank: {length: " << c.tank_size.x << ", width: " << c.tank_size.y << ", height: " << c.tank_size.z << "}\n";
  y << "fluid:\n  box: [" << c.fluid_lo.x << ", " << c.fluid_lo.y << ", " << c.fluid_lo.z << ", " << c.fluid_hi.x
    << ", " << c.fluid_hi.y << ", " << c.fluid_hi.z << "]\n  density: " << c.density
    << "\n  viscosity: " << c.viscosity << "\n";
  y << "gravity: " << c.gravity << "\n";
  y << "particles: {spacing: " << c.spacing << ", skin: " << c.skin << "}\n";
  y << "time: {end: " << c.time_end << ", dt: " << c.dt << ", courant: " << c.courant << "}\n";
  y << "motion:\n  center: " << v3(c.motion.center) << "\n";
  if (!c.motion.table.empty()) y << "  file: " << std::filesystem::absolute(c.motion.table.path).string() << "\n";
  for (int d = 0; d < kDofCount; ++d) {
    if (c.motion.fromTable(d)) continue; // from motion.file
    const DofMotion &m = c.motion.dof[d];
    const double unit = d < 3 ? 1.0 : kDegree;
    y << "  " << kDofNames[d] << ": {amplitude: " << m.amplitude / unit << ", omega: " << m.omega
      << ", phase: " << m.phase / kDegree << "}\n";
  }
  if (!c.probes.empty()) {
    y << "probes:\n";
    for (const Probe &p : c.probes) y << "  " << p.name << ": " << v3(p.position) << "\n";
  }
  if (!c.gauges.empty()) {
    y << "gauges:\n";
    for (const Gauge &g : c.gauges) y << "  " << g.name << ": [" << g.x << ", " << g.y << "]\n";
  }
  std::string fields = "position";
  for (const std::string &f : c.output_fields) fields += ", " + f;
  y << "output: {dir: " << c.output_dir << ", every: " << c.output_every << ", fields: [" << fields
    << "], checkpoint_every: " << c.checkpoint_every << ", checkpoint_keep: " << c.checkpoint_keep
    << ", checkpoint_wall_minutes: " << c.checkpoint_wall_minutes
    << ", probe_every: " << c.probe_every
    << ", probe_mode: " << (c.probe_mode == ProbeMode::Sphere ? "sphere" : "wall")
    << ", probe_footprint: " << c.probe_footprint << ", probe_radius: " << c.probe_radius << ", progress_every: " << c.progress_every << "}\n";
  y << "mps: {re_gradient: " << c.mps.re_gradient << ", re_laplacian: " << c.mps.re_laplacian
    << ", gamma: " << c.mps.gamma << ", density_time_scale: " << c.mps.density_time_scale << ", surface_low: " << c.mps.surface_low << ", surface_high: " << c.mps.surface_high
    << ", surface_asymmetry: " << c.mps.surface_asymmetry
    << ", collision_distance: " << c.mps.collision_distance << ", collision_restitution: " << c.mps.collision_restitution
    << ", gradient: " << (c.mps.gradient_form == GradientForm::Minimum ? "minimum" : "conservative")
    << ", clamp_negative_pressure: " << (c.mps.clamp_negative_pressure ? "true" : "false") << "}\n";
  y << "parallel: {partitioner: " << (c.balance.partitioner == Partitioner::Slabs ? "slabs" : "metis")
    << ", rebalance_threshold: " << c.balance.threshold << ", rebalance_interval: " << c.balance.interval << "}\n";
  return y.str();
}

} // namespace mps
