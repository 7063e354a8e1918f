#pragma once
// CaseConfig: everything a run needs from its case file and command line, read once at start-up,
// validated, and then passed around as `const CaseConfig &` (never changed, never global).
// Units are SI; angles are stored in radians (the case file gives degrees). The defaults, ranges
// and meanings of the case keys are in the key table (config/case_key.cpp), not here: a
// CaseConfig that was not read is all zero (defaultCaseConfig() gives the defaults).
#include "config/motion_table.hpp"
#include "core/model_choices.hpp"
#include "core/vec3.hpp"

#include <petscsys.h>

#include <array>
#include <string>
#include <vector>

namespace mps {

enum class Dof { Surge = 0, Sway, Heave, Roll, Pitch, Yaw };
constexpr int kDofCount = 6;

/// One prescribed degree of freedom: value(t) = amplitude * sin(omega * t + phase).
struct DofMotion {
  double amplitude = 0.0; ///< m for surge/sway/heave, rad for roll/pitch/yaw
  double omega = 0.0;     ///< rad/s
  double phase = 0.0;     ///< rad
};

/// The tank motion: per DOF a harmonic (DofMotion) or a column of the motion.file table, which
/// then replaces the harmonic of that DOF (giving both for one DOF is an error).
struct MotionConfig {
  std::array<DofMotion, kDofCount> dof{};
  MotionTable table;  ///< empty without motion.file
  Vec3 center;        ///< rotation centre, tank frame
  double omega = 0.0; ///< motion.omega: the default omega of every DOF
  bool translates() const;
  bool rotates() const;
  bool fromTable(int dof) const { return !table.empty() && table.has(dof); }
};

/// How a pressure probe reads the particles (output.probe_mode).
enum class ProbeMode {
  Wall,   ///< wetted first-layer wall particles within the footprint disc on the probe's wall
  Sphere, ///< every fluid and wall particle within output.probe_radius (kernel-weighted)
};

struct Probe {
  std::string name;
  Vec3 position; ///< tank frame
};

/// A wave-elevation gauge: the free-surface height above the tank bottom at (x, y), tank frame.
struct Gauge {
  std::string name;
  double x = 0.0, y = 0.0;
};

/// The mps.* keys (meanings and defaults in the key table).
struct MpsParameters {
  double re_gradient = 0.0;  ///< l0; number density, gradient, divergence, F (paper sec. 2.2)
  double re_laplacian = 0.0; ///< l0; Laplacian (paper sec. 2.2)
  double gamma = 0.0;        ///< mixed-source blending, paper eq. 8
  double density_time_scale = 0.0; ///< s; tau of eq. 8's density term (0: kDensityTimeFactor l0 / sqrt(g d)), fixed whatever dt a step takes
  bool density_compression_only = false; ///< eq. 8's density term only where n* > n0
  SourceDivergence source_divergence = SourceDivergence::Mps; ///< eq. 8's divergence term
  DivergenceRelaxation divergence_relaxation = DivergenceRelaxation::TimeScale; ///< how u^n's divergence leaves eq. 8
  double surface_low = 0.0;  ///< n/n0 below which a particle is surface (paper sec. 2.5)
  double surface_high = 0.0; ///< n/n0 at or above which a particle is interior
  double surface_asymmetry = 0.0; ///< |F| threshold as a fraction of |F|0, paper eq. 11
  GradientForm gradient_form = GradientForm::CorrectedMinimum;
  double repulsion_radius = 0.0; ///< l0; corrected_minimum's repulsive part within it (0: re_gradient)
  RepulsionShape repulsion_shape = RepulsionShape::Kernel; ///< corrected_minimum's repulsive pair weight
  double repulsion_strength = 1.0; ///< factor on corrected_minimum's repulsive part
  SurfaceCondition surface_condition = SurfaceCondition::HalfLayer; ///< where the free surface's P = 0 holds
  double collision_distance = 0.0; ///< l0; collision model (Lee et al. 2011); 0 = off
  double collision_restitution = 0.0;
  CollisionRelaxation collision_relaxation = CollisionRelaxation::TimeScale; ///< the share of the exchange a step applies
  bool clamp_negative_pressure = false; ///< set P < 0 to 0 after each solve (see ARCHITECTURE.md)
  double shifting = 0.0; ///< A of particle shifting (mps/particle_shifting.hpp); 0 = off
};


struct CaseConfig {
  std::string case_file; ///< path as given
  std::string case_name; ///< file name without folder and extension

  Vec3 tank_size;        ///< length (x), width (y), height (z)
  int dimensions = 0;    ///< tank.dimensions: 3, or 2 (the x-z plane; core/dimensions.hpp)
  Vec3 fluid_lo, fluid_hi; ///< initial block of fluid, tank frame
  double density = 0.0;
  double viscosity = 0.0; ///< kinematic
  double gravity = 0.0;

  double spacing = 0.0; ///< l0
  double skin = 0.0;    ///< l0

  double time_end = 0.0;
  double dt = 0.0;      ///< the time step, and its upper bound when the Courant limit applies
  double courant = 0.0; ///< time.courant: dt <= courant l0 / max |u| (0: dt fixed)

  MotionConfig motion;
  std::vector<Probe> probes;
  std::vector<Gauge> gauges;

  std::string output_dir;
  double output_every = 0.0;
  std::vector<std::string> output_fields; ///< besides position: velocity, pressure, number_density, kind, owner, id
  OutputFrame output_frame = OutputFrame::Earth; ///< output.frame: the frame fields.xmf shows
  double checkpoint_every = 0.0;          ///< s; 0: only at the end and on SIGTERM/SIGUSR1
  int checkpoint_keep = 0;                ///< newest checkpoints kept in OUTPUT_DIR/checkpoints
  double checkpoint_wall_minutes = 0.0;   ///< a checkpoint after this much wall time since the last (0: off)
  std::string restart;                    ///< -restart FILE_OR_FOLDER (command line only); empty: start at t = 0
  bool force = false;                     ///< -force (command line only): a run from t = 0 may replace a finished one
  bool dry_run = false;                   ///< -dry_run (command line only): set the case up, print its layout, no step
  bool help = false;                      ///< -help (PETSc's): list every option with its default, set up, no step
  double probe_every = 0.0;
  ProbeMode probe_mode = ProbeMode::Wall;
  double probe_footprint = 0.0; ///< l0; radius of the sensor's disc on the wall (probe_mode wall)
  double probe_radius = 0.0;    ///< l0; radius of the averaging sphere (probe_mode sphere)
  double gauge_radius = 0.0;    ///< l0; radius of a wave gauge's column
  int progress_every = 0;    ///< steps; 0: about 100 lines per run
  bool energy_budget = false; ///< output.energy_budget: energy.csv and summary.json's energy_budget

  MpsParameters mps;
  BalanceSettings balance; ///< parallel.partitioner, parallel.rebalance_threshold, parallel.rebalance_interval
  std::vector<SolverOption> solver_options; ///< the ppe.* options as given (case file and command line)

  long stepCount() const; ///< steps at the fixed dt (the Courant limit may need more)
  /// d of l0 / sqrt(g d) (core/model_choices.hpp): the initial fluid block's height.
  double depth() const { return fluid_hi.z - fluid_lo.z; }
  /// tau of eq. (8)'s density term: mps.density_time_scale, or kDensityTimeFactor l0 / sqrt(g d).
  double densityTimeScale() const;
  /// The largest step still water stood calmly, kCalmStepFactor l0 / sqrt(g d).
  double calmStep() const;
  /// y of every particle, probe and gauge of a 2D run (tank.dimensions 2): the mid-breadth.
  double planeY() const { return 0.5 * tank_size.y; }
};

/// Every key at its default (the key table's); required and derived keys stay zero (tests).
CaseConfig defaultCaseConfig();

/// Reads and validates the case from the options database (the case file already inserted).
/// Throws ConfigError with a one-line message naming the key and the problem.
CaseConfig readCaseConfig(const std::string &case_file, PetscOptions options = nullptr);

/// Throws ConfigError for the first command-line or case option that lies in a case section
/// (tank_, fluid_, ...) but is no known key: a misspelling is an error, not ignored.
void rejectUnknownCaseOptions(PetscOptions options = nullptr);

/// The resolved configuration as YAML (every value, defaults included), for the output folder;
/// readable again as a case file. The solver's options in effect (PressureSolver::settings())
/// go to its ppe section, followed by every other ppe option given; a comment names the ones
/// the solver had not read.
std::string toYaml(const CaseConfig &config, const SolverSettings &solver = {});

} // namespace mps
