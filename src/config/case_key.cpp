#include "config/case_key.hpp"

#include "config/case_config.hpp"

#include <nlohmann/json.hpp>

#include <algorithm>
#include <cctype>
#include <cmath>
#include <filesystem>
#include <sstream>
#include <stdexcept>

namespace mps {

namespace {

constexpr double kDegree = M_PI / 180.0;

std::string str(double v) {
  std::ostringstream s;
  s.precision(10);
  s << v;
  return s.str();
}

// ---------------------------------------------------------------- rows by type

CaseKey row(std::string name, KeyType type, std::string unit, std::string meaning) {
  CaseKey key;
  key.name = std::move(name);
  key.type = type;
  key.unit = std::move(unit);
  key.meaning = std::move(meaning);
  if (key.unit == "deg") key.scale = kDegree;
  return key;
}

CaseKey number(std::string name, std::string unit, double fallback, Range range, std::string meaning) {
  CaseKey key = row(std::move(name), KeyType::Real, std::move(unit), std::move(meaning));
  key.fallback = fallback;
  key.range = range;
  return key;
}

CaseKey requiredNumber(std::string name, std::string unit, Range range, std::string meaning) {
  CaseKey key = row(std::move(name), KeyType::Real, std::move(unit), std::move(meaning));
  key.required = true;
  key.default_text = "required";
  key.range = range;
  return key;
}

/// A number whose default is another key's value or a function of others (default_text says which).
CaseKey numberWithDefaultText(std::string name, std::string unit, std::string default_text, Range range, std::string meaning) {
  CaseKey key = row(std::move(name), KeyType::Real, std::move(unit), std::move(meaning));
  key.default_text = std::move(default_text);
  key.range = range;
  return key;
}

CaseKey wholeNumber(std::string name, std::string unit, double fallback, Range range, std::string meaning) {
  CaseKey key = number(std::move(name), std::move(unit), fallback, range, std::move(meaning));
  key.type = KeyType::Integer;
  return key;
}

CaseKey flag(std::string name, bool fallback, std::string meaning) {
  CaseKey key = row(std::move(name), KeyType::Boolean, "-", std::move(meaning));
  key.fallback = fallback;
  return key;
}

CaseKey choice(std::string name, std::string fallback, std::vector<Choice> choices, std::string meaning) {
  CaseKey key = row(std::move(name), KeyType::Choice, "-", std::move(meaning));
  key.fallback = std::move(fallback);
  key.choices = std::move(choices);
  return key;
}

CaseKey text(std::string name, std::string default_text, std::string meaning) {
  CaseKey key = row(std::move(name), KeyType::Text, "-", std::move(meaning));
  key.default_text = std::move(default_text);
  return key;
}

CaseKey numbers(std::string name, std::string unit, std::size_t count, std::string default_text, std::string meaning) {
  CaseKey key = row(std::move(name), KeyType::Reals, std::move(unit), std::move(meaning));
  key.count = count;
  key.default_text = std::move(default_text);
  return key;
}

// ---------------------------------------------------------------- binding a row to a field

void assign(double &field, const KeyValue &v, double scale) { field = std::get<double>(v) * scale; }
void assign(int &field, const KeyValue &v, double) { field = static_cast<int>(std::get<double>(v)); }
void assign(long &field, const KeyValue &v, double) { field = static_cast<long>(std::get<double>(v)); }
void assign(bool &field, const KeyValue &v, double) { field = std::get<bool>(v); }
void assign(std::string &field, const KeyValue &v, double) { field = std::get<std::string>(v); }
void assign(Vec3 &field, const KeyValue &v, double) {
  const auto &x = std::get<std::vector<double>>(v);
  field = {x[0], x[1], x[2]};
}

KeyValue valueOf(double field, double scale) { return field / scale; }
KeyValue valueOf(int field, double) { return static_cast<double>(field); }
KeyValue valueOf(long field, double) { return static_cast<double>(field); }
KeyValue valueOf(bool field, double) { return field; }
KeyValue valueOf(const std::string &field, double) { return field; }
KeyValue valueOf(const Vec3 &field, double) { return std::vector<double>{field.x, field.y, field.z}; }

/// The row with store and load of the field `access(config)` (a generic lambda returning a reference).
template <class Access> CaseKey bound(CaseKey key, Access access) {
  const double scale = key.scale;
  const std::string name = key.name;
  key.store = [access, scale](CaseConfig &c, const KeyValue &v) { assign(access(c), v, scale); };
  key.load = [access, scale, name](const CaseConfig &c) { return std::vector<KeyedValue>{{name, valueOf(access(c), scale)}}; };
  return key;
}

/// A choice stored as an enum: `values[i]` for `key.choices[i]`.
template <class Enum, class Access> CaseKey boundChoice(CaseKey key, std::vector<Enum> values, Access access) {
  const std::vector<Choice> choices = key.choices;
  const std::string name = key.name;
  key.store = [=](CaseConfig &c, const KeyValue &v) {
    for (std::size_t i = 0; i < choices.size(); ++i)
      if (choices[i].name == std::get<std::string>(v)) access(c) = values[i];
  };
  key.load = [=](const CaseConfig &c) {
    const auto at = std::find(values.begin(), values.end(), access(c)) - values.begin();
    return std::vector<KeyedValue>{{name, choices[static_cast<std::size_t>(at)].name}};
  };
  return key;
}

// ---------------------------------------------------------------- the table

void addTankAndFluid(std::vector<CaseKey> &keys) {
  keys.push_back(bound(requiredNumber("tank.length", "m", positive(),
                                      "tank extent along x (tank frame: origin at a bottom corner, x along the "
                                      "length, y along the width, z up)"),
                       [](auto &c) -> auto & { return c.tank_size.x; }));
  keys.push_back(bound(requiredNumber("tank.width", "m", positive(), "tank extent along y"),
                       [](auto &c) -> auto & { return c.tank_size.y; }));
  keys.push_back(bound(requiredNumber("tank.height", "m", positive(), "tank extent along z"),
                       [](auto &c) -> auto & { return c.tank_size.z; }));
  keys.push_back(bound(wholeNumber("tank.dimensions", "-", 3, between(2, false, 3, false),
                                   "3, or 2: the x-z plane only (tank.width and the y of probes and gauges "
                                   "ignored; surge, heave and pitch motion; energies per metre of breadth)"),
                       [](auto &c) -> auto & { return c.dimensions; }));
  CaseKey depth = numberWithDefaultText("fluid.depth", "m", "required: this or `fluid.box`", positive(),
                                "still water from z = 0 to this depth (below tank.height)");
  keys.push_back(depth);
  CaseKey box = numbers("fluid.box", "m", 6, "required: this or `fluid.depth`",
                        "a block of fluid `[x0, y0, z0, x1, y1, z1]` inside the tank (dam break); "
                        "case_resolved.yaml gives the fluid as a box");
  box.store = [](CaseConfig &c, const KeyValue &v) {
    const auto &b = std::get<std::vector<double>>(v);
    c.fluid_lo = {b[0], b[1], b[2]};
    c.fluid_hi = {b[3], b[4], b[5]};
  };
  box.load = [](const CaseConfig &c) {
    return std::vector<KeyedValue>{
        {"fluid.box", std::vector<double>{c.fluid_lo.x, c.fluid_lo.y, c.fluid_lo.z, c.fluid_hi.x, c.fluid_hi.y, c.fluid_hi.z}}};
  };
  keys.push_back(box);
  keys.push_back(bound(number("fluid.density", "kg/m^3", 1000.0, positive(), "density rho"),
                       [](auto &c) -> auto & { return c.density; }));
  keys.push_back(bound(number("fluid.viscosity", "m^2/s", 1.0e-6, nonNegative(),
                              "kinematic viscosity nu (0 skips the viscous term)"),
                       [](auto &c) -> auto & { return c.viscosity; }));
  keys.push_back(bound(number("gravity", "m/s^2", 9.81, nonNegative(), "gravitational acceleration, along -z of the earth frame"),
                       [](auto &c) -> auto & { return c.gravity; }));
}

void addParticlesAndTime(std::vector<CaseKey> &keys) {
  keys.push_back(bound(requiredNumber("particles.spacing", "m", positive(),
                                      "initial particle distance l0 (at most a quarter of the smallest tank side)"),
                       [](auto &c) -> auto & { return c.spacing; }));
  keys.push_back(bound(number("particles.skin", "l0", 0.5, between(0, true, 2, false),
                              "halo margin beyond re_laplacian; a step may move a particle at most half of it"),
                       [](auto &c) -> auto & { return c.skin; }));
  keys.push_back(bound(requiredNumber("time.end", "s", positive(), "simulated time to reach"),
                       [](auto &c) -> auto & { return c.time_end; }));
  keys.push_back(bound(requiredNumber("time.dt", "s", positive(),
                                      "time step, at most time.end (the largest step when time.courant limits it)"),
                       [](auto &c) -> auto & { return c.dt; }));
  keys.push_back(bound(number("time.courant", "-", 0.2, between(0, false, 0.5, false),
                              "dt <= courant l0 / max |u| of the fluid, chosen after every step (grows at most "
                              "25 % a step, never above the calm step 0.26 l0 / sqrt(g d), d the fluid depth: "
                              "docs/stability.md; 0 = fixed dt)"),
                       [](auto &c) -> auto & { return c.courant; }));
}

const char *const kTranslations = "amplitude of the translation (surge along x, sway y, heave z): "
                                  "value = amplitude sin(omega t + phase)";
const char *const kRotations = "amplitude of the rotation (roll about x, pitch y, yaw z): "
                               "value = amplitude sin(omega t + phase)";

/// The harmonic of every DOF: amplitudes, then frequencies, then phases (so that the key table
/// merges each group into one row). A DOF given by motion.file is not written back.
void addDofs(std::vector<CaseKey> &keys) {
  auto harmonic = [](int d, double DofMotion::*part) {
    return [d, part](auto &c) -> auto & { return c.motion.dof[d].*part; };
  };
  auto unlessFromTable = [](CaseKey key, int d) {
    const auto load = key.load;
    key.load = [load, d](const CaseConfig &c) { return c.motion.fromTable(d) ? std::vector<KeyedValue>{} : load(c); };
    return key;
  };
  const std::string base = "motion.";
  for (int d = 0; d < kDofCount; ++d)
    keys.push_back(unlessFromTable(bound(number(base + kMotionColumnNames[d] + ".amplitude", d < 3 ? "m" : "deg", 0.0,
                                                anyNumber(), d < 3 ? kTranslations : kRotations),
                                         harmonic(d, &DofMotion::amplitude)),
                                   d));
  for (int d = 0; d < kDofCount; ++d) {
    CaseKey omega = bound(numberWithDefaultText(base + kMotionColumnNames[d] + ".omega", "rad/s", "motion.omega", nonNegative(),
                                        "circular frequency of the DOF"),
                          harmonic(d, &DofMotion::omega));
    omega.derive = [d](CaseConfig &c) { c.motion.dof[d].omega = c.motion.omega; };
    keys.push_back(unlessFromTable(omega, d));
  }
  for (int d = 0; d < kDofCount; ++d)
    keys.push_back(unlessFromTable(bound(number(base + kMotionColumnNames[d] + ".phase", "deg", 0.0, anyNumber(),
                                                "phase of the DOF"),
                                         harmonic(d, &DofMotion::phase)),
                                   d));
}

void addMotion(std::vector<CaseKey> &keys) {
  keys.push_back(bound(number("motion.omega", "rad/s", 0.0, nonNegative(), "default circular frequency of every DOF"),
                       [](auto &c) -> auto & { return c.motion.omega; }));
  CaseKey center = bound(numbers("motion.center", "m", 3, "tank centre", "rotation centre, tank frame"),
                         [](auto &c) -> auto & { return c.motion.center; });
  center.derive = [](CaseConfig &c) { c.motion.center = 0.5 * c.tank_size; };
  keys.push_back(center);
  CaseKey file = text("motion.file", "none",
                      "a time series of the motion, replacing the harmonic of every DOF it has a column for (see "
                      "below); path relative to the case file's folder, or absolute");
  file.load = [](const CaseConfig &c) {
    if (c.motion.table.empty()) return std::vector<KeyedValue>{};
    return std::vector<KeyedValue>{{"motion.file", std::filesystem::absolute(c.motion.table.path).string()}};
  };
  keys.push_back(file);
  addDofs(keys);
}

void addProbesAndGauges(std::vector<CaseKey> &keys) {
  CaseKey probe = numbers("probes.<name>", "m", 3, "none", "a pressure probe `[x, y, z]` on a wall, tank frame");
  probe.load = [](const CaseConfig &c) {
    std::vector<KeyedValue> out;
    for (const Probe &p : c.probes) out.push_back({"probes." + p.name, valueOf(p.position, 1.0)});
    return out;
  };
  keys.push_back(probe);
  CaseKey gauge = numbers("gauges.<name>", "m", 2, "none",
                          "a wave-elevation gauge `[x, y]`, tank frame: the free-surface height there (see below)");
  gauge.load = [](const CaseConfig &c) {
    std::vector<KeyedValue> out;
    for (const Gauge &g : c.gauges) out.push_back({"gauges." + g.name, std::vector<double>{g.x, g.y}});
    return out;
  };
  keys.push_back(gauge);
}

void addOutput(std::vector<CaseKey> &keys) {
  CaseKey dir = bound(text("output.dir", "`out/<case file name>`", "output folder"),
                      [](auto &c) -> auto & { return c.output_dir; });
  dir.derive = [](CaseConfig &c) { c.output_dir = "out/" + c.case_name; };
  keys.push_back(dir);
  keys.push_back(bound(number("output.every", "s", 0.0, nonNegative(),
                              "field output interval, parallel HDF5 + XDMF (0 = none: no I/O time)"),
                       [](auto &c) -> auto & { return c.output_every; }));
  CaseKey fields = row("output.fields", KeyType::Names, "-", "fields written besides position, a list");
  fields.choices = {{"position", ""}, {"velocity", ""}, {"pressure", ""}, {"number_density", ""}, {"kind", ""},
                    {"owner", ""}, {"id", ""}};
  fields.fallback = std::vector<std::string>{"velocity", "pressure", "number_density", "kind", "owner", "id"};
  fields.store = [](CaseConfig &c, const KeyValue &v) {
    c.output_fields.clear();
    for (const std::string &f : std::get<std::vector<std::string>>(v))
      if (f != "position") c.output_fields.push_back(f);
  };
  fields.load = [](const CaseConfig &c) {
    std::vector<std::string> all{"position"};
    all.insert(all.end(), c.output_fields.begin(), c.output_fields.end());
    return std::vector<KeyedValue>{{"output.fields", all}};
  };
  keys.push_back(fields);
  keys.push_back(boundChoice(choice("output.frame", "earth",
                                    {{"earth", "fields.xmf shows the particles and the tank outline where the tank is: "
                                               "positions moved by the tank's pose, velocities (relative to the tank) "
                                               "turned into the earth's axes, written beside the tank-frame ones"},
                                     {"tank", "fields.xmf shows the tank frame: the tank stands still on screen"}},
                                    "the frame ParaView shows the field output in"),
                             std::vector<OutputFrame>{OutputFrame::Earth, OutputFrame::Tank},
                             [](auto &c) -> auto & { return c.output_frame; }));
  keys.push_back(bound(number("output.checkpoint_every", "s", 0.0, nonNegative(),
                              "checkpoint interval in simulated time (0: only at the end, on SIGTERM/SIGUSR1 and every "
                              "`output.checkpoint_wall_minutes`)"),
                       [](auto &c) -> auto & { return c.checkpoint_every; }));
  keys.push_back(bound(wholeNumber("output.checkpoint_keep", "-", 2, atLeast(1), "newest checkpoints kept in OUTPUT_DIR/checkpoints"),
                       [](auto &c) -> auto & { return c.checkpoint_keep; }));
  keys.push_back(bound(number("output.checkpoint_wall_minutes", "min", 30.0, nonNegative(),
                              "a checkpoint after this much wall-clock time since the last one (0 = off): a killed "
                              "job loses at most that much. Cost: one checkpoint (65 bytes a particle, about 0.1 s for "
                              "26 000 particles here) per interval"),
                       [](auto &c) -> auto & { return c.checkpoint_wall_minutes; }));
  keys.push_back(bound(number("output.probe_every", "s", 0.0, nonNegative(), "probe sampling interval (0 = every step)"),
                       [](auto &c) -> auto & { return c.probe_every; }));
  keys.push_back(boundChoice(choice("output.probe_mode", "wall",
                                    {{"wall", "wetted wall particles in the sensor's footprint, like a wall sensor"},
                                     {"sphere", "the kernel-weighted mean of every particle within output.probe_radius"}},
                                    "how a probe reads the particles (see below)"),
                             std::vector<ProbeMode>{ProbeMode::Wall, ProbeMode::Sphere},
                             [](auto &c) -> auto & { return c.probe_mode; }));
  keys.push_back(bound(number("output.probe_footprint", "l0", 1.0, positive(),
                              "radius of a wall probe's footprint disc on its wall"),
                       [](auto &c) -> auto & { return c.probe_footprint; }));
  keys.push_back(bound(number("output.probe_radius", "l0", 2.1, positive(), "radius of a sphere probe's averaging sphere"),
                       [](auto &c) -> auto & { return c.probe_radius; }));
  keys.push_back(bound(number("output.gauge_radius", "l0", 1.5, positive(),
                              "radius of a wave gauge's vertical column: the gauge reads the top of the highest fluid "
                              "particle in it; on a surface of slope s it reads high by up to radius times s, and "
                              "within the radius of a wall it sees the run-up film on the wall"),
                       [](auto &c) -> auto & { return c.gauge_radius; }));
  keys.push_back(bound(flag("output.energy_budget", false,
                            "write energy.csv: the fluid's mechanical energy in the tank frame and what each part "
                            "of the step changed (body force, viscosity, collisions, pressure, wall clamps, pressure "
                            "clamp); totals in summary.json. Cost: a few passes over the fluid a step, and one more "
                            "gradient where the pressure clamp acts"),
                       [](auto &c) -> auto & { return c.energy_budget; }));
  keys.push_back(bound(wholeNumber("output.progress_every", "steps", 0, nonNegative(),
                                   "progress line interval (0: about 100 lines per run)"),
                       [](auto &c) -> auto & { return c.progress_every; }));
}

void addMps(std::vector<CaseKey> &keys) {
  keys.push_back(bound(number("mps.re_gradient", "l0", 2.1, between(1, true, 6, true),
                              "support radius of number density, gradient, divergence (the paper's)"),
                       [](auto &c) -> auto & { return c.mps.re_gradient; }));
  keys.push_back(bound(number("mps.re_laplacian", "l0", 2.1, between(1, true, 8, true),
                              "support radius of the Laplacian, at least mps.re_gradient (the paper's: 4.01)"),
                       [](auto &c) -> auto & { return c.mps.re_laplacian; }));
  keys.push_back(bound(number("mps.gamma", "-", 0.01, between(0, false, 1, false), "blending of the mixed-source PPE, eq. 8"),
                       [](auto &c) -> auto & { return c.mps.gamma; }));
  keys.push_back(bound(number("mps.density_time_scale", "s", 0.0, nonNegative(),
                              "time scale tau of eq. 8's number-density term and of the collision model's rate, the "
                              "same whatever dt a step takes (0: 0.125 l0 / sqrt(g d), d the fluid depth; "
                              "ARCHITECTURE.md says why)"),
                       [](auto &c) -> auto & { return c.mps.density_time_scale; }));
  keys.push_back(bound(flag("mps.density_compression_only", false,
                            "experimental (no paper, no convergence study): eq. 8's number-density term acts on compression "
                            "(n* > n0) only: a deficit under the free "
                            "surface is the kernel's truncation, not an expansion"),
                       [](auto &c) -> auto & { return c.mps.density_compression_only; }));
  keys.push_back(boundChoice(
      choice("mps.source_divergence", "mps",
             {{"mps", "the MPS divergence model D/n0 sum (u_j - u_i).r / r^2 W (the paper's)"},
              {"density_rate", "-(Dn/Dt)/n0 from the kernel's derivative: Khayyer & Gotoh 2009's higher-order source"}},
             "how eq. 8's velocity-divergence term is computed"),
      std::vector<SourceDivergence>{SourceDivergence::Mps, SourceDivergence::DensityRate},
      [](auto &c) -> auto & { return c.mps.source_divergence; }));
  keys.push_back(boundChoice(
      choice("mps.divergence_relaxation", "time_scale",
             {{"step", "the divergence the last step left in u^n is removed in one step"},
              {"time_scale", "it relaxes over max(tau, dt), tau the density term's time scale: as much per second "
                             "whatever dt the steps take"}},
             "over what time eq. 8 removes the divergence left in u^n"),
      std::vector<DivergenceRelaxation>{DivergenceRelaxation::Step, DivergenceRelaxation::TimeScale},
      [](auto &c) -> auto & { return c.mps.divergence_relaxation; }));
  keys.push_back(bound(number("mps.surface_low", "n0", 0.8, between(0, true, 1, false),
                              "below this number density ratio a particle is surface (the paper's)"),
                       [](auto &c) -> auto & { return c.mps.surface_low; }));
  keys.push_back(bound(number("mps.surface_high", "n0", 0.97, between(0, true, 1, false),
                              "at or above this ratio (at least mps.surface_low) a particle is interior (the paper's)"),
                       [](auto &c) -> auto & { return c.mps.surface_high; }));
  keys.push_back(bound(number("mps.surface_asymmetry", "|F|0", 0.9, positive(),
                              "between the two, surface if |F| exceeds this times |F|0 (the paper's)"),
                       [](auto &c) -> auto & { return c.mps.surface_asymmetry; }));
  keys.push_back(bound(number("mps.collision_distance", "l0", 0.9, between(0, false, 1, true),
                              "collision model: approaching pairs closer than this exchange momentum (0 = off; "
                              "the paper's scheme: 0.5)"),
                       [](auto &c) -> auto & { return c.mps.collision_distance; }));
  keys.push_back(bound(number("mps.collision_restitution", "-", 0.2, between(0, false, 1, false),
                              "collision model restitution coefficient"),
                       [](auto &c) -> auto & { return c.mps.collision_restitution; }));
  keys.push_back(boundChoice(
      choice("mps.collision_relaxation", "time_scale",
             {{"step", "all of the exchange each step (Lee et al. 2011): its dissipation follows dt"},
              {"time_scale", "the share min(1, dt / tau) of it each step, tau mps.density_time_scale: the same per "
                             "second whatever dt the steps take"}},
             "how much of the collision model's exchange a step applies"),
      std::vector<CollisionRelaxation>{CollisionRelaxation::Step, CollisionRelaxation::TimeScale},
      [](auto &c) -> auto & { return c.mps.collision_relaxation; }));
  keys.push_back(boundChoice(choice("mps.gradient", "corrected_minimum",
                                    {{"conservative", "eq. 5, P_i + P_j (the paper's)"},
                                     {"minimum", "P_j - min P"},
                                     {"corrected", "C_i (P_j - P_i), Khayyer & Gotoh 2011"},
                                     {"corrected_minimum", "C_i (P_j - min P): corrective matrix, repulsive pairs"}},
                                    "pair pressure of the pressure gradient"),
                             std::vector<GradientForm>{GradientForm::Conservative, GradientForm::Minimum,
                                                       GradientForm::Corrected, GradientForm::CorrectedMinimum},
                             [](auto &c) -> auto & { return c.mps.gradient_form; }));
  keys.push_back(bound(number("mps.repulsion_radius", "l0", 1.0, between(0, false, 6, false),
                              "corrected_minimum: radius of the repulsive part (P_i - min P); 0 = mps.re_gradient, a "
                              "still lattice unstable to shear; 1 keeps still water still, with the collision model at "
                              "0.9 l0 for moving flows (docs/validation.md)"),
                       [](auto &c) -> auto & { return c.mps.repulsion_radius; }));
  keys.push_back(bound(number("mps.repulsion_strength", "-", 1.0, between(0, true, 20, false),
                              "experimental (no paper, no convergence study): corrected_minimum: factor on the repulsive part "
                              "(P_i - min P)"),
                       [](auto &c) -> auto & { return c.mps.repulsion_strength; }));
  keys.push_back(boundChoice(choice("mps.repulsion_shape", "kernel",
                                    {{"kernel", "eq. 3's W (Khayyer & Gotoh): a still lattice unstable to shear"},
                                     {"wendland", "a Wendland C2 gradient's force r (1 - r/re)^3: a still lattice stable"}},
                                    "corrected_minimum: pair weight of the repulsive part (P_i - min P); `wendland` is experimental (no "
                                    "paper, no convergence study)"),
                             std::vector<RepulsionShape>{RepulsionShape::Kernel, RepulsionShape::Wendland},
                             [](auto &c) -> auto & { return c.mps.repulsion_shape; }));
  keys.push_back(boundChoice(
      choice("mps.surface_condition", "half_layer",
             {{"particles", "P = 0 on the surface particles, rows truncated beyond them (the paper's)"},
              {"completed", "P = 0 on the surface particles, rows completed at the quasi-static pressure"},
              {"half_layer", "completed, the water line l0/2 beyond the surface particles' centres"}},
             "where the free surface's P = 0 of eq. 8 holds"),
      std::vector<SurfaceCondition>{SurfaceCondition::Particles, SurfaceCondition::Completed,
                                    SurfaceCondition::HalfLayer},
      [](auto &c) -> auto & { return c.mps.surface_condition; }));
  keys.push_back(bound(flag("mps.clamp_negative_pressure", true, "set negative pressure to 0 after each solve"),
                       [](auto &c) -> auto & { return c.mps.clamp_negative_pressure; }));
  keys.push_back(bound(number("mps.shifting", "-", 0.0, between(0, false, 20, false),
                              "particle shifting coefficient A (Lind et al. 2012): each step moves a fluid particle by "
                              "-A l0 |u| dt grad C, along the surface only at and next to the free surface, at most 0.1 l0, "
                              "and carries its velocity along to first order (0 = off)"),
                       [](auto &c) -> auto & { return c.mps.shifting; }));
}

void addParallel(std::vector<CaseKey> &keys) {
  keys.push_back(boundChoice(choice("parallel.partitioner", "metis",
                                    {{"metis", "graph partition of the cell grid weighted by work"},
                                     {"slabs", "along x"}},
                                    "cells to ranks"),
                             std::vector<Partitioner>{Partitioner::Metis, Partitioner::Slabs},
                             [](auto &c) -> auto & { return c.balance.partitioner; }));
  keys.push_back(bound(number("parallel.rebalance_threshold", "-", 1.1, zeroOrAbove(1),
                              "re-partition when max/mean work per rank exceeds this (0 = never)"),
                       [](auto &c) -> auto & { return c.balance.threshold; }));
  keys.push_back(bound(wholeNumber("parallel.rebalance_interval", "steps", 50, atLeast(1),
                                   "at least this many steps between two partitions"),
                       [](auto &c) -> auto & { return c.balance.interval; }));
  CaseKey solver = text("ppe.<option>", "CG + BoomerAMG (see below)",
                        "any KSP/PC option of the pressure solver, e.g. `ppe: {ksp_rtol: 1.0e-8}`");
  keys.push_back(solver);
}

std::vector<CaseKey> buildKeys() {
  std::vector<CaseKey> keys;
  addTankAndFluid(keys);
  addParticlesAndTime(keys);
  addMotion(keys);
  addProbesAndGauges(keys);
  addOutput(keys);
  addMps(keys);
  addParallel(keys);
  return keys;
}

std::string lower(std::string s) {
  std::transform(s.begin(), s.end(), s.begin(), [](unsigned char c) { return std::tolower(c); });
  return s;
}

bool startsWith(const std::string &s, const std::string &prefix) { return s.compare(0, prefix.size(), prefix) == 0; }

std::string flat(std::string dotted) {
  std::replace(dotted.begin(), dotted.end(), '.', '_');
  return dotted;
}

// ---------------------------------------------------------------- Markdown

std::string typeText(const CaseKey &key) {
  switch (key.type) {
  case KeyType::Real: return "number";
  case KeyType::Integer: return "whole number";
  case KeyType::Boolean: return "true/false";
  case KeyType::Choice: return "choice";
  case KeyType::Text: return "text";
  case KeyType::Reals: return "list of " + std::to_string(key.count) + " numbers";
  case KeyType::Names: return "list";
  }
  return "";
}

std::string rangeText(const CaseKey &key) {
  if (key.choices.empty()) return key.range.text().empty() ? "-" : key.range.text();
  std::string out;
  for (const Choice &c : key.choices) out += (out.empty() ? "`" : ", `") + c.name + "`";
  return out;
}

std::string defaultText(const CaseKey &key) {
  if (key.fallback) return "`" + formatValue(*key.fallback) + "`";
  return key.default_text.empty() ? "-" : key.default_text;
}

std::string meaningText(const CaseKey &key) {
  std::string out = key.meaning;
  for (const Choice &c : key.choices)
    if (!c.meaning.empty()) out += "; `" + c.name + "`: " + c.meaning;
  return out;
}

std::string escapeBars(const std::string &s) {
  std::string out;
  for (const char c : s) out += c == '|' ? std::string("\\|") : std::string(1, c);
  return out;
}

// ---------------------------------------------------------------- JSON (nlohmann/json)

nlohmann::ordered_json jsonValue(const KeyValue &value) {
  return std::visit([](const auto &v) { return nlohmann::ordered_json(v); }, value);
}

nlohmann::ordered_json jsonObject(const CaseKey &k) {
  nlohmann::ordered_json choices = nlohmann::ordered_json::array();
  for (const Choice &c : k.choices) choices.push_back(c.name);
  nlohmann::ordered_json o;
  o["key"] = k.name;
  o["flat"] = k.flatName();
  o["type"] = typeText(k);
  o["unit"] = k.unit;
  o["default"] = k.fallback ? jsonValue(*k.fallback) : nlohmann::ordered_json();
  o["default_text"] = defaultText(k);
  o["range"] = k.range.text();
  o["choices"] = choices;
  o["meaning"] = meaningText(k);
  return o;
}

} // namespace

// ---------------------------------------------------------------- Range

bool Range::contains(double v) const {
  if (zero_allowed && v == 0.0) return true;
  const bool above = low_open ? v > low : v >= low;
  const bool below = high_open ? v < high : v <= high;
  return above && below;
}

std::string Range::text() const {
  const bool bounded_low = std::isfinite(low), bounded_high = std::isfinite(high);
  std::string interval;
  if (bounded_low && bounded_high)
    interval = std::string(low_open ? "(" : "[") + str(low) + ", " + str(high) + (high_open ? ")" : "]");
  else if (bounded_low)
    interval = std::string(low_open ? "> " : ">= ") + str(low);
  else if (bounded_high)
    interval = std::string(high_open ? "< " : "<= ") + str(high);
  return zero_allowed ? "0 or " + interval : interval;
}

std::string Range::requirement() const {
  const bool bounded_low = std::isfinite(low), bounded_high = std::isfinite(high);
  std::string need;
  if (bounded_low && bounded_high)
    need = "lie in " + text();
  else if (bounded_low && low == 0)
    need = low_open ? "be positive" : "not be negative";
  else if (bounded_low)
    need = low_open ? "be above " + str(low) : "be at least " + str(low);
  else
    need = high_open ? "be below " + str(high) : "be at most " + str(high);
  return zero_allowed ? "must be 0 or " + need.substr(3) : "must " + need;
}

Range anyNumber() { return {}; }
Range positive() { return between(0, true, std::numeric_limits<double>::infinity(), true); }
Range nonNegative() { return between(0, false, std::numeric_limits<double>::infinity(), true); }
Range atLeast(double low) { return between(low, false, std::numeric_limits<double>::infinity(), true); }
Range between(double low, bool low_open, double high, bool high_open) {
  Range r;
  r.low = low;
  r.high = high;
  r.low_open = low_open;
  r.high_open = high_open;
  return r;
}
Range zeroOrAbove(double low) {
  Range r = between(low, true, std::numeric_limits<double>::infinity(), true);
  r.zero_allowed = true;
  return r;
}

// ---------------------------------------------------------------- CaseKey

std::string CaseKey::patternPrefix() const { return isPattern() ? name.substr(0, name.find('<')) : ""; }

std::string CaseKey::flatName() const { return flat(isPattern() ? patternPrefix() : name); }

const std::vector<CaseKey> &caseKeys() {
  static const std::vector<CaseKey> keys = buildKeys();
  return keys;
}

const CaseKey &caseKey(const std::string &dotted_name) {
  for (const CaseKey &k : caseKeys())
    if (k.name == dotted_name) return k;
  throw std::out_of_range("no case key '" + dotted_name + "'");
}

bool isKnownCaseKey(const std::string &flat_key) {
  const std::string key = lower(flat_key);
  for (const CaseKey &k : caseKeys()) {
    const std::string name = lower(k.flatName());
    if (k.isPattern() ? startsWith(key, name) && key.size() > name.size() : key == name) return true;
  }
  return false;
}

bool isInCaseSection(const std::string &flat_key) {
  const std::string key = lower(flat_key);
  for (const CaseKey &k : caseKeys()) {
    const auto dot = k.name.find('.');
    if (dot == std::string::npos ? key == k.name : startsWith(key, flat(k.name.substr(0, dot + 1)))) return true;
  }
  return false;
}

std::string formatValue(const KeyValue &value) {
  std::ostringstream s;
  s.precision(12);
  if (const auto *v = std::get_if<double>(&value)) s << *v;
  if (const auto *v = std::get_if<bool>(&value)) s << (*v ? "true" : "false");
  if (const auto *v = std::get_if<std::string>(&value)) s << *v;
  if (const auto *v = std::get_if<std::vector<double>>(&value)) {
    s << "[";
    for (std::size_t i = 0; i < v->size(); ++i) s << (i ? ", " : "") << (*v)[i];
    s << "]";
  }
  if (const auto *v = std::get_if<std::vector<std::string>>(&value)) {
    s << "[";
    for (std::size_t i = 0; i < v->size(); ++i) s << (i ? ", " : "") << (*v)[i];
    s << "]";
  }
  return s.str();
}

std::string caseKeysMarkdown() {
  struct Line {
    std::string names, rest;
  };
  std::vector<Line> lines;
  for (const CaseKey &k : caseKeys()) {
    const std::string rest = " | " + typeText(k) + " | " + escapeBars(k.unit) + " | " + escapeBars(defaultText(k)) +
                             " | " + escapeBars(rangeText(k)) + " | " + escapeBars(meaningText(k)) + " |";
    const std::string name = "`" + k.name + "`";
    if (!lines.empty() && lines.back().rest == rest)
      lines.back().names += ", " + name;
    else
      lines.push_back({name, rest});
  }
  std::string out = "| key | type | unit | default | range | meaning |\n|---|---|---|---|---|---|\n";
  for (const Line &l : lines) out += "| " + l.names + l.rest + "\n";
  return out;
}

std::string caseKeysJson() {
  std::string out = "[\n";
  const auto &keys = caseKeys();
  for (std::size_t i = 0; i < keys.size(); ++i)
    out += "  " + jsonObject(keys[i]).dump() + (i + 1 < keys.size() ? ",\n" : "\n"); // one key a line
  return out + "]\n";
}

PetscErrorCode listCaseKeysForHelp(MPI_Comm comm) {
  PetscFunctionBeginUser;
  PetscOptionsBegin(comm, nullptr, "mpslosh case keys: -section_key value overrides the case file (docs/case-file.md)",
                    nullptr);
  for (const CaseKey &key : caseKeys()) {
    const std::string option = "-" + key.flatName() + (key.isPattern() ? "<name>" : "");
    std::string fallback = defaultText(key);
    fallback.erase(std::remove(fallback.begin(), fallback.end(), '`'), fallback.end());
    std::string range = rangeText(key);
    range.erase(std::remove(range.begin(), range.end(), '`'), range.end());
    const std::string text = meaningText(key) + " [unit " + key.unit + "; default " + fallback + "; " + range + "]";
    char value[PETSC_MAX_PATH_LEN] = "";
    PetscBool set = PETSC_FALSE;
    PetscCall(PetscOptionsString(option.c_str(), text.c_str(), "docs/case-file.md", fallback.c_str(), value,
                                 sizeof value, &set));
  }
  PetscOptionsEnd();
  PetscFunctionReturn(0);
}

} // namespace mps
