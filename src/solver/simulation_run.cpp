#include "solver/simulation_run.hpp"

#include "config/case_key.hpp"
#include "core/error.hpp"
#include "core/petsc_check.hpp"
#include "probes/pressure_probes.hpp"
#include "output/checkpoint_file.hpp"
#include "output/field_writer.hpp"
#include "output/xdmf_writer.hpp"
#include "probes/probe_recorder.hpp"
#include "probes/wave_gauges.hpp"
#include "solver/memory_estimate.hpp"
#include "solver/time_stepper.hpp"

#include <mpi.h>
#include <nlohmann/json.hpp>

#include <sys/resource.h>

#include <cerrno>
#include <csignal>
#include <cstring>
#include <cmath>
#include <memory>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <sstream>

namespace mps {

namespace {

/// A run from t = 0 into a folder that holds an earlier run's fields and checkpoints removes
/// them first: a later -restart of this folder must find this run's checkpoints only.
/// Returns how many files it removed.
int removeEarlierRun(const std::string &dir) {
  namespace fs = std::filesystem;
  std::error_code ec;
  int removed = 0;
  for (const char *sub : {"checkpoints", "fields"})
    for (const auto &entry : fs::directory_iterator(fs::path(dir) / sub, ec)) {
      const std::string name = entry.path().filename().string();
      const bool ours = entry.path().extension() == ".h5" || name.find(".h5.partial") != std::string::npos;
      if (ours && (name.rfind("checkpoint_", 0) == 0 || name.rfind("step_", 0) == 0 || name.rfind("walls_", 0) == 0))
        removed += fs::remove(entry.path(), ec) ? 1 : 0;
    }
  for (const char *file : {"fields.xmf", "fields_index.csv"}) removed += fs::remove(fs::path(dir) / file, ec) ? 1 : 0;
  return removed;
}

/// What summary.json of an earlier run in the folder says stands in the way of a run from
/// t = 0 into it (empty: nothing, or no summary.json).
std::string earlierRunProblem(const std::string &dir) {
  std::ifstream in(dir + "/summary.json");
  if (!in) return "";
  // a summary that is no JSON (cut short by a full disk) still marks the folder as a run's
  const nlohmann::json s = nlohmann::json::parse(in, nullptr, false);
  std::string at;
  if (s.is_object() && s.contains("simulated_time") && s["simulated_time"].is_number())
    at = " at t = " + std::to_string(s["simulated_time"].get<double>()) + " s";
  if (s.is_object() && s.contains("completed") && s["completed"] == false)
    return "output folder '" + dir + "' holds a run stopped" + at + " (summary.json); continue it with -restart " +
           dir + ", or give -force to start afresh";
  return "output folder '" + dir + "' holds a finished run" + at + " (summary.json); give -force to replace it, " +
         "or another -output_dir";
}

/// Runs `work`, which only rank 0 does (its files), and rethrows an mps::Error it throws on
/// every rank, so that a failure there stops all ranks together.
template <class Work> void rootCollective(const Communicator &comm, Work work) {
  std::string failed;
  try {
    work();
  } catch (const Error &e) {
    failed = e.what();
  }
  if (comm.any(!failed.empty())) throw Error(failed);
}

/// Writes `text` to `path` through a temporary file renamed over it; "" or what failed.
std::string writeWhole(const std::string &path, const std::string &text) {
  const std::string temporary = path + ".tmp";
  std::FILE *file = std::fopen(temporary.c_str(), "w");
  if (!file) return "cannot write " + path + ": " + std::strerror(errno);
  const bool written = std::fwrite(text.data(), 1, text.size(), file) == text.size() && std::fflush(file) == 0;
  const int error = errno;
  const bool closed = std::fclose(file) == 0;
  if (!written || !closed) {
    std::remove(temporary.c_str());
    return "cannot write " + path + ": " + std::strerror(written ? errno : error);
  }
  if (std::rename(temporary.c_str(), path.c_str()) != 0) return "cannot rename " + temporary + ": " + std::strerror(errno);
  return "";
}

/// Checks and prepares the output folder before anything is computed: a run from t = 0 is
/// refused in a folder that holds an earlier run (summary.json) unless -force is given; the
/// folder must be creatable and writable (case_resolved.yaml is written into it, with the ppe
/// options as given; writeResolvedCase adds the solver's settings once it exists); only then is
/// an earlier run's field and checkpoint files removed (t = 0 only). A -restart continues in
/// any folder, its own included.
void prepareOutputFolder(const CaseConfig &config, const Communicator &comm) {
  std::string problem;
  const std::string &dir = config.output_dir;
  if (comm.isRoot()) {
    if (config.restart.empty() && !config.force) problem = earlierRunProblem(dir);
    std::error_code ec;
    if (problem.empty()) std::filesystem::create_directories(dir, ec);
    if (ec) problem = "cannot create output folder '" + dir + "': " + ec.message();
    if (problem.empty()) {
      const std::string failed = writeWhole(dir + "/case_resolved.yaml", toYaml(config));
      if (!failed.empty()) problem = "output folder '" + dir + "' is not writable: " + failed;
    }
    if (problem.empty() && config.restart.empty()) {
      const int removed = removeEarlierRun(dir);
      if (removed > 0)
        std::printf("mpslosh: removed %d field and checkpoint files of an earlier run in %s\n", removed, dir.c_str());
    }
  }
  if (comm.any(!problem.empty())) throw ConfigError(problem);
}

/// case_resolved.yaml with the pressure solver's options in effect (rank 0 writes, all throw).
void writeResolvedCase(const CaseConfig &config, const SolverSettings &solver_settings, const Communicator &comm) {
  std::string failed;
  if (comm.isRoot()) failed = writeWhole(config.output_dir + "/case_resolved.yaml", toYaml(config, solver_settings));
  if (comm.any(!failed.empty())) throw Error(failed);
}

std::string clock(double seconds) {
  const long s = std::lround(std::max(0.0, seconds));
  char buffer[32];
  std::snprintf(buffer, sizeof buffer, "%ld:%02ld:%02ld", s / 3600, (s / 60) % 60, s % 60);
  return buffer;
}

/// The sampling due at time t for an interval (0: every step). A `next` left more than an
/// interval behind t (a restart that asks for another interval than the checkpoint's run had, or
/// none before) moves on to the first multiple of the interval ahead: one sample, not one every
/// step until it has caught up.
bool isDue(double t, double every, double dt, double &next) {
  if (every <= 0) return true;
  const double now = t + 0.5 * dt;
  if (now < next) return false;
  next += every;
  if (next <= now) next = (std::floor(now / every) + 1.0) * every;
  return true;
}

struct RunTotals {
  std::int64_t fluid = 0, wall = 0, dummy = 0;
  double wall_time = 0.0;
  double ghosts_mean = 0.0;
  double imbalance_mean = 0.0; ///< max over mean of the per-rank work, averaged over the steps
  bool completed = false;      ///< reached time.end (false: stopped by a signal)
  EnergyBudget energy;         ///< output.energy_budget: the run's terms, the energy at its end
  double energy_initial = 0.0; ///< J, E at the first step's start
  long step_retries = 0;       ///< steps taken again with half their dt
};

/// energy.csv's columns after time: the energy, its change since the start, the terms summed
/// since the start (solver/energy_budget.hpp) and what they leave unbooked (a rotating tank's
/// turning of gravity; rounding otherwise).
std::vector<SeriesColumn> energyColumns() {
  std::vector<SeriesColumn> c{{"kinetic_J", "%.9g"}, {"potential_J", "%.12g"}, {"total_J", "%.12g"}, {"change_J", "%.9g"}};
  for (std::size_t t = 0; t < kEnergyTermCount; ++t)
    c.push_back({std::string(energyTermName(static_cast<EnergyTerm>(t))) + "_J", "%.9g"});
  c.push_back({"pressure_clamp_J", "%.9g"});
  c.push_back({"unbooked_J", "%.9g"});
  return c;
}

std::vector<double> energyRow(const EnergyBudget &run, double initial) {
  const double change = run.total() - initial;
  std::vector<double> row{run.kinetic, run.potential, run.total(), change};
  double booked = 0.0;
  for (double term : run.change) {
    row.push_back(term);
    booked += term;
  }
  row.push_back(run.pressure_clamp);
  row.push_back(change - booked);
  return row;
}

/// Peak resident memory of this process in MB (Linux reports ru_maxrss in kB).
double peakRssMb() {
  rusage usage{};
  getrusage(RUSAGE_SELF, &usage);
  return usage.ru_maxrss / 1024.0;
}

/// The signal that asked the run to stop (SIGTERM, SIGUSR1), 0 if none. A signal handler can
/// only set a flag of static storage: this is mpslosh's one piece of global state.
volatile std::sig_atomic_t g_stop_signal = 0;
extern "C" void onStopSignal(int signal) { g_stop_signal = signal; }

FieldSelection selectFields(const std::vector<std::string> &names) {
  FieldSelection f{false, false, false, false, false, false};
  for (const std::string &n : names) {
    f.velocity = f.velocity || n == "velocity";
    f.pressure = f.pressure || n == "pressure";
    f.number_density = f.number_density || n == "number_density";
    f.kind = f.kind || n == "kind";
    f.owner = f.owner || n == "owner";
    f.id = f.id || n == "id";
  }
  return f;
}

constexpr std::size_t kStageCount = static_cast<std::size_t>(Stage::Count);

/// Running totals of the loop that a checkpoint must carry so that a restarted run continues
/// its statistics and its sampling clocks, saved by name (/run/totals/<name>).
struct LoopState {
  RunStatistics stats;
  double ghost_sum = 0.0, imbalance_sum = 0.0, earlier_wall_time = 0.0;
  double next_probe = 0.0, next_output = 0.0, next_checkpoint = 0.0;
  std::vector<double> stage_seconds; ///< of the run before a restart
  EnergyBudget energy;               ///< output.energy_budget: the terms since t = 0
  double energy_initial = 0.0;       ///< J, E at the first step's start
  long step_retries = 0;             ///< steps taken again with half their dt

  /// The totals and the stage timers' seconds (as "stage_seconds_<Stage>"), by name.
  std::vector<NamedValue> pack(const std::vector<double> &timer_seconds) const {
    std::vector<NamedValue> v = {{"steps", static_cast<double>(stats.steps)},
                                 {"ksp_iterations_sum", stats.ksp_iterations_sum},
                                 {"ksp_iterations_max", static_cast<double>(stats.ksp_iterations_max)},
                                 {"max_velocity", stats.max_velocity},
                                 {"max_courant", stats.max_courant},
                                 {"min_density_ratio", stats.min_density_ratio},
                                 {"max_density_ratio", stats.max_density_ratio},
                                 {"wall_clamps", static_cast<double>(stats.wall_clamps)},
                                 {"ghost_sum", ghost_sum},
                                 {"imbalance_sum", imbalance_sum},
                                 {"earlier_wall_time", earlier_wall_time},
                                 {"next_probe", next_probe},
                                 {"next_output", next_output},
                                 {"next_checkpoint", next_checkpoint},
                                 {"min_dt", stats.min_dt},
                                 {"step_retries", static_cast<double>(step_retries)},
                                 {"collisions", static_cast<double>(stats.collisions)},
                                 {"floating_rows", static_cast<double>(stats.floating_rows)},
                                 {"first_mean_density_ratio", stats.first_mean_density_ratio},
                                 {"last_mean_density_ratio", stats.last_mean_density_ratio}};
    for (std::size_t s = 0; s < kStageCount; ++s)
      v.push_back({stageKey(s), s < timer_seconds.size() ? timer_seconds[s] : 0.0});
    v.push_back({"energy_initial", energy_initial});
    v.push_back({"energy_kinetic", energy.kinetic});
    v.push_back({"energy_potential", energy.potential});
    v.push_back({"energy_pressure_clamp", energy.pressure_clamp});
    for (std::size_t t = 0; t < kEnergyTermCount; ++t) v.push_back({energyKey(t), energy.change[t]});
    return v;
  }
  void unpack(const std::vector<NamedValue> &saved, const std::string &path) {
    const auto find = [&](const std::string &name) -> const NamedValue * {
      for (const NamedValue &v : saved)
        if (v.name == name) return &v;
      return nullptr;
    };
    const auto get = [&](const std::string &name) {
      if (const NamedValue *v = find(name)) return v->value;
      throw ConfigError("-restart: " + path + " has no run total '" + name + "' (/run/totals)");
    };
    stats.steps = static_cast<long>(get("steps"));
    stats.ksp_iterations_sum = get("ksp_iterations_sum");
    stats.ksp_iterations_max = static_cast<int>(get("ksp_iterations_max"));
    stats.max_velocity = get("max_velocity");
    stats.max_courant = get("max_courant");
    stats.min_density_ratio = get("min_density_ratio");
    stats.max_density_ratio = get("max_density_ratio");
    stats.wall_clamps = static_cast<std::int64_t>(get("wall_clamps"));
    ghost_sum = get("ghost_sum");
    imbalance_sum = get("imbalance_sum");
    earlier_wall_time = get("earlier_wall_time");
    next_probe = get("next_probe");
    next_output = get("next_output");
    next_checkpoint = get("next_checkpoint");
    stats.min_dt = get("min_dt");
    stage_seconds.clear();
    for (std::size_t s = 0; s < kStageCount; ++s) stage_seconds.push_back(get(stageKey(s)));
    // the energy totals came later: a checkpoint without them restarts the budget at 0
    const auto getOrZero = [&](const std::string &name) {
      const NamedValue *v = find(name);
      return v ? v->value : 0.0;
    };
    // came later too: 0 from a checkpoint without them
    step_retries = static_cast<long>(getOrZero("step_retries"));
    stats.collisions = static_cast<std::int64_t>(getOrZero("collisions"));
    stats.floating_rows = static_cast<std::int64_t>(getOrZero("floating_rows"));
    stats.first_mean_density_ratio = getOrZero("first_mean_density_ratio");
    stats.last_mean_density_ratio = getOrZero("last_mean_density_ratio");
    energy_initial = getOrZero("energy_initial");
    energy.kinetic = getOrZero("energy_kinetic");
    energy.potential = getOrZero("energy_potential");
    energy.pressure_clamp = getOrZero("energy_pressure_clamp");
    for (std::size_t t = 0; t < kEnergyTermCount; ++t) energy.change[t] = getOrZero(energyKey(t));
  }

private:
  static std::string energyKey(std::size_t t) {
    return std::string("energy_") + energyTermName(static_cast<EnergyTerm>(t));
  }
  static std::string stageKey(std::size_t s) {
    return std::string("stage_seconds_") + StageTimers::name(static_cast<Stage>(s));
  }
};

/// A step that fails is taken again with half its dt up to this many times before the run stops.
constexpr int kStepRetries = 3;

/// summary.json's layout: 1 with "format_version" (before it the file carried none).
constexpr int kSummaryFormat = 1;

/// summary.json's text (rank 0): a JSON object in a fixed key order, written by nlohmann/json (a
/// case name is escaped as JSON needs; a figure that is not finite is written as null).
std::string summaryText(const CaseConfig &config, const Communicator &comm, const TimeStepper &stepper,
                        const RunStatistics &stats, const RunTotals &totals, std::int64_t lost, double peak_rss,
                        const std::vector<double> &stage_seconds) {
  const double particle_steps = static_cast<double>(totals.fluid) * std::max<long>(1, stats.steps);
  nlohmann::ordered_json s;
  s["format_version"] = kSummaryFormat;
  s["case"] = config.case_name;
  s["ranks"] = comm.size();
  s["fluid_particles"] = totals.fluid;
  s["wall_particles"] = totals.wall + totals.dummy;
  s["wall_pressure_particles"] = totals.wall;
  s["dummy_particles"] = totals.dummy;
  s["dimensions"] = config.dimensions;
  s["spacing"] = config.spacing;
  s["dt"] = config.dt;
  s["dt_min"] = stats.steps > 0 ? stats.min_dt : config.dt;
  s["steps"] = stats.steps;
  s["completed"] = totals.completed;
  s["simulated_time"] = stepper.time();
  s["wall_time_s"] = totals.wall_time;
  s["us_per_particle_step"] = totals.wall_time / particle_steps * 1e6;
  s["ksp_iterations_mean"] = stats.kspIterationsMean();
  s["ksp_iterations_max"] = stats.ksp_iterations_max;
  s["particles_lost"] = lost;
  s["wall_clamps"] = stats.wall_clamps;
  s["collisions"] = stats.collisions;
  s["ppe_floating_rows"] = stats.floating_rows;
  s["max_velocity"] = stats.max_velocity;
  s["max_courant"] = stats.max_courant;
  s["min_number_density_ratio"] = stats.minDensityRatio(); // NaN (none) is written as null
  s["max_number_density_ratio"] = stats.max_density_ratio;
  s["mean_number_density_ratio_first_step"] = stats.first_mean_density_ratio;
  s["mean_number_density_ratio_last_step"] = stats.last_mean_density_ratio;
  s["ghost_particles_mean"] = totals.ghosts_mean;
  s["imbalance_max_over_mean"] = totals.imbalance_mean;
  s["repartitions"] = stepper.repartitions();
  s["neighbor_list_rebuilds"] = stepper.listRebuilds();
  s["step_retries"] = totals.step_retries;
  if (config.energy_budget) {
    const std::vector<SeriesColumn> names = energyColumns();
    const std::vector<double> row = energyRow(totals.energy, totals.energy_initial);
    nlohmann::ordered_json energy;
    energy["initial_J"] = totals.energy_initial;
    for (std::size_t c = 0; c < names.size(); ++c) energy[names[c].name] = row[c];
    s["energy_budget"] = energy;
  }
  s["peak_rss_mb_max_rank"] = peak_rss;
  nlohmann::ordered_json stages;
  for (int k = 0; k < static_cast<int>(Stage::Count); ++k) stages[StageTimers::name(static_cast<Stage>(k))] = stage_seconds[k];
  s["stage_seconds_max_rank"] = stages;
  return s.dump(2) + "\n";
}

/// Writes summary.json (collective: every rank throws if rank 0 cannot write it).
void writeSummary(const CaseConfig &config, const Communicator &comm, const TimeStepper &stepper,
                  const RunStatistics &stats, const RunTotals &totals) {
  const std::int64_t lost = stepper.particlesOutsideTank();
  const double peak_rss = comm.max(peakRssMb());
  std::vector<double> stage_seconds;
  for (int s = 0; s < static_cast<int>(Stage::Count); ++s)
    stage_seconds.push_back(comm.max(stepper.timers().seconds(static_cast<Stage>(s))));
  std::string failed;
  if (comm.isRoot()) failed = writeWhole(config.output_dir + "/summary.json", summaryText(config, comm, stepper, stats,
                                                                                          totals, lost, peak_rss,
                                                                                          stage_seconds));
  if (comm.any(!failed.empty())) throw Error(failed);
}

/// One run: the time loop and everything it writes. Every member function is collective.
class SimulationRun {
public:
  SimulationRun(const CaseConfig &config, const Communicator &comm)
      : m_config(config), m_comm(comm), m_started(MPI_Wtime()), m_stepper(config, comm),
        m_probes(config.probes, ProbeSettings{config.probe_mode, config.probe_footprint * config.spacing,
                                              config.probe_radius * config.spacing, config.tank_size}),
        m_gauges(config.gauges, config.spacing, config.gauge_radius),
        m_fields(selectFields(config.output_fields)) {
    m_totals.fluid = m_stepper.globalCount(ParticleKind::Fluid);
    m_totals.wall = m_stepper.globalCount(ParticleKind::Wall);
    m_totals.dummy = m_stepper.globalCount(ParticleKind::Dummy);
    writeResolvedCase(config, m_stepper.solverSettings(), comm);
    if (config.output_every > 0) {
      m_writer = std::make_unique<FieldWriter>(config.output_dir, m_fields, config.output_frame,
                                               m_stepper.operators().reference().n0_gradient, comm);
      if (comm.isRoot())
        m_index = std::make_unique<XdmfWriter>(config.output_dir, m_fields, config.tank_size, config.dimensions,
                                               config.output_frame);
    }
    if (!config.restart.empty()) restore();
    m_recorder = std::make_unique<ProbeRecorder>(config.output_dir + "/probes.csv", config.probes, config.gauges, comm,
                                                 config.restart.empty() ? -1.0 : m_stepper.time());
    if (config.energy_budget)
      m_energy_file = std::make_unique<SeriesFile>(config.output_dir + "/energy.csv", energyColumns(), comm,
                                                   config.restart.empty() ? -1.0 : m_stepper.time());
  }

  void run();

private:
  void restore();
  void announce() const;
  void afterStep(const StepFigures &figures);
  void bookEnergy(const EnergyBudget &step);
  void progress(const StepFigures &figures, double courant) const;
  void writeFields();
  void checkpoint(const char *why);
  /// After a step failed: the checkpoint of the step before it; returns the sentence that says
  /// where it is and how to go on.
  std::string saveLastGoodStep();

  const CaseConfig &m_config;
  Communicator m_comm;
  double m_started;
  TimeStepper m_stepper;
  PressureProbes m_probes;
  WaveGauges m_gauges;
  FieldSelection m_fields;
  std::unique_ptr<ProbeRecorder> m_recorder;
  std::unique_ptr<SeriesFile> m_energy_file; ///< output.energy_budget only
  std::unique_ptr<FieldWriter> m_writer;
  std::unique_ptr<XdmfWriter> m_index; ///< rank 0 only
  LoopState m_loop;
  RunTotals m_totals;
  double m_loop_started = 0.0;
  double m_first_time = 0.0;
  double m_last_checkpoint_wall = 0.0; ///< MPI_Wtime of the last checkpoint (or of the loop's start)
};

void SimulationRun::restore() {
  const std::string path = resolveCheckpoint(m_config.restart);
  ParticleSet particles;
  const CheckpointState state = readCheckpoint(path, particles, m_comm);
  // time.dt may change (a smaller one after a failed step); the lattice may not
  if (state.spacing != m_config.spacing)
    throw ConfigError("-restart: " + path + " was written with l0 = " + std::to_string(state.spacing) +
                      " m; this run has l0 = " + std::to_string(m_config.spacing) + " m (it must stay the same)");
  if (state.dimensions != m_config.dimensions)
    throw ConfigError("-restart: " + path + " was written by a run with tank.dimensions " +
                      std::to_string(state.dimensions) + "; this run has " + std::to_string(m_config.dimensions) +
                      " (it must stay the same)");
  if (state.clock.time > m_config.time_end * (1 + 1e-12))
    throw ConfigError("-restart: the checkpoint is at t = " + std::to_string(state.clock.time) +
                      " s, beyond time.end; give a later -time_end");
  m_loop.unpack(state.totals, path);
  m_stepper.timers().addEarlier(m_loop.stage_seconds);
  m_stepper.restore(std::move(particles), state);
  rootCollective(m_comm, [&] {
    if (m_index) m_index->restore(state.clock.step);
  });
  if (m_comm.isRoot()) {
    std::printf("mpslosh: restart from %s at step %ld, t = %g s (%s)\n", path.c_str(), state.clock.step, state.clock.time,
                state.same_layout ? "same ranks and cells" : "re-partitioned for this rank count");
    std::fflush(stdout);
  }
}

void SimulationRun::announce() const {
  if (!m_comm.isRoot()) return;
  std::printf("mpslosh: case %s on %d rank%s: %lld fluid, %lld wall, %lld dummy particles; l0 = %g m, dt = %g s, "
              "to t = %g s (about %ld steps%s)\n",
              m_config.case_name.c_str(), m_comm.size(), m_comm.size() > 1 ? "s" : "",
              static_cast<long long>(m_totals.fluid), static_cast<long long>(m_totals.wall),
              static_cast<long long>(m_totals.dummy), m_config.spacing, m_config.dt, m_config.time_end,
              m_config.stepCount(), m_config.courant > 0 ? "; dt shrinks where the Courant limit needs it" : "");
  for (const std::string &note : m_stepper.lattice().fitNotes()) std::printf("mpslosh: warning: %s\n", note.c_str());
  const double calm_dt = m_config.calmStep();
  if (m_config.dt > calm_dt)
    std::printf("mpslosh: %s: time.dt = %g s is above %g l0 / sqrt(g d) = %.3g s, a margin under the largest step "
                "at which still water stayed calm (0.73-1.07 l0 / sqrt(g d) with the default scheme, docs/stability.md)%s%.3g s\n",
                m_config.courant > 0 ? "note" : "warning", m_config.dt, kCalmStepFactor, calm_dt,
                m_config.courant > 0 ? ": the Courant-limited dt stays at or below "
                                     : "; expect steps that fail and are taken again at half their dt, or set time.dt <= ",
                calm_dt);
  std::fflush(stdout);
}

void SimulationRun::run() {
  announce();
  std::signal(SIGTERM, onStopSignal);
  std::signal(SIGUSR1, onStopSignal);
  if (m_writer && m_config.restart.empty()) { // the initial state, t = 0
    m_stepper.evaluateSurface();
    writeFields();
    m_loop.next_output = m_config.output_every;
  }
  if (m_config.restart.empty()) m_loop.next_checkpoint = m_config.checkpoint_every;
  m_loop_started = MPI_Wtime();
  m_first_time = m_stepper.time();
  bool stopped = false;
  const double wall_interval = 60.0 * m_config.checkpoint_wall_minutes;
  m_last_checkpoint_wall = MPI_Wtime();
  int retries = 0; // of the step being taken, each with half the dt of the try before
  while (!m_stepper.finished() && !stopped) {
    try {
      afterStep(m_stepper.advance());
      retries = 0;
    } catch (const UnstableFlowError &e) { // no retry: a smaller step would start from a blown-up state
      throw SimulationError(std::string(e.what()) + "; " + saveLastGoodStep());
    } catch (const SimulationError &e) { // every rank throws together (the checks are reduced)
      if (retries == kStepRetries)
        throw SimulationError(std::string(e.what()) + " (tried at its dt and at 1/2 to 1/" +
                              std::to_string(1 << kStepRetries) + " of it); " + saveLastGoodStep());
      ++retries;
      ++m_loop.step_retries;
      const double dt = m_stepper.retryWithHalfStep();
      if (m_comm.isRoot()) {
        std::printf("mpslosh: warning: %s; taking the step again with dt = %g s\n", e.what(), dt);
        std::fflush(stdout);
      }
    }
    // one reduction a step for both: 1 = a stop signal, 2 = the wall-clock interval is due (rank clocks differ)
    const bool wall_due = wall_interval > 0 && MPI_Wtime() - m_last_checkpoint_wall >= wall_interval;
    const std::int64_t due = m_comm.max(static_cast<std::int64_t>((g_stop_signal != 0 ? 1 : 0) | (wall_due ? 2 : 0)));
    if (due & 1) {
      checkpoint(g_stop_signal == SIGTERM ? "SIGTERM" : "SIGUSR1");
      stopped = true;
    } else if ((due & 2) && !m_stepper.finished()) {
      checkpoint("wall clock");
    }
  }
  if (!stopped) checkpoint("end of run");
  m_totals.completed = !stopped;
  m_totals.wall_time = m_loop.earlier_wall_time + MPI_Wtime() - m_started;
  const long run_steps = std::max<long>(1, m_loop.stats.steps);
  m_totals.ghosts_mean = m_loop.stats.steps > 0 ? m_loop.ghost_sum / run_steps : 0.0;
  m_totals.imbalance_mean = m_loop.stats.steps > 0 ? m_loop.imbalance_sum / run_steps : 1.0;
  m_totals.energy = m_loop.energy;
  m_totals.energy_initial = m_loop.energy_initial;
  m_totals.step_retries = m_loop.step_retries;
  writeSummary(m_config, m_comm, m_stepper, m_loop.stats, m_totals);
  if (m_comm.isRoot()) {
    std::printf("mpslosh: %s after %s; output in %s (probes.csv, summary.json%s, checkpoints/)\n",
                stopped ? "stopped by a signal" : "done", clock(m_totals.wall_time).c_str(), m_config.output_dir.c_str(),
                m_writer ? ", fields.xmf" : "");
    if (stopped) std::printf("mpslosh: continue with: mpslosh %s -restart %s\n", m_config.case_file.c_str(),
                             m_config.output_dir.c_str());
    std::fflush(stdout);
  }
}

void SimulationRun::afterStep(const StepFigures &figures) {
  const double courant = figures.max_velocity * figures.dt / m_config.spacing;
  m_loop.stats.add(figures, courant);
  m_loop.ghost_sum += m_comm.sum(m_stepper.ghostCount()) / m_comm.size();
  m_loop.imbalance_sum += figures.imbalance;
  if (m_energy_file) bookEnergy(figures.energy);
  if (figures.repartitioned && m_comm.isRoot()) {
    std::printf("step %7ld  t = %8.4f s  repartitioned: work max/mean was %.3f (repartition %d)\n", m_stepper.step(),
                m_stepper.time(), figures.imbalance, m_stepper.repartitions());
    std::fflush(stdout);
  }
  const double t = m_stepper.time(), dt = figures.dt;
  if (m_probes.count() + m_gauges.count() > 0 && isDue(t, m_config.probe_every, dt, m_loop.next_probe)) {
    ScopedStage stage(m_stepper.timers(), Stage::Probes);
    const ParticleSet &particles = m_stepper.particles();
    m_recorder->record(t, m_probes.count() > 0 ? m_probes.sample(particles, m_comm, m_stepper.quasiStaticGradient())
                                               : std::vector<double>{},
                       m_gauges.count() > 0 ? m_gauges.sample(particles, m_comm) : std::vector<double>{});
  }
  if (m_writer && isDue(t, m_config.output_every, dt, m_loop.next_output)) writeFields();
  if (m_config.checkpoint_every > 0 && isDue(t, m_config.checkpoint_every, dt, m_loop.next_checkpoint))
    checkpoint("interval");
  progress(figures, courant);
}

void SimulationRun::bookEnergy(const EnergyBudget &step) {
  if (m_loop.stats.steps == 1) { // the first step of the run from t = 0: E at its start
    double booked = 0.0;
    for (double term : step.change) booked += term;
    m_loop.energy_initial = step.total() - booked;
  }
  m_loop.energy.accumulate(step);
  m_energy_file->record(m_stepper.time(), energyRow(m_loop.energy, m_loop.energy_initial));
}

void SimulationRun::progress(const StepFigures &figures, double courant) const {
  const long steps = m_config.stepCount(), step = m_stepper.step(); // steps: at the fixed dt
  const long every = m_config.progress_every > 0 ? m_config.progress_every : std::max(1L, steps / 100);
  if (!m_comm.isRoot() || (step % every != 0 && !m_stepper.finished())) return;
  const double elapsed = MPI_Wtime() - m_loop_started, t = m_stepper.time();
  const double left = elapsed / std::max(1e-12, t - m_first_time) * (m_config.time_end - t);
  // the step count the run reaches if the present dt holds (the Courant limit may change it)
  const long expected = step + static_cast<long>(std::ceil(std::max(0.0, m_config.time_end - t) / figures.dt - 1e-9));
  std::printf("step %7ld/%ld  t = %8.4f s  dt = %.2e  CFL = %.3f  umax = %6.3f m/s  ksp = %3d (res %.2e)  "
              "wall %s  left %s\n",
              step, expected, t, figures.dt, courant, figures.max_velocity, figures.ksp_iterations, figures.ksp_residual,
              clock(elapsed).c_str(), clock(left).c_str());
  std::fflush(stdout);
}

void SimulationRun::writeFields() {
  ScopedStage stage(m_stepper.timers(), Stage::Output);
  const TankPose pose = m_stepper.pose();
  const FieldOutputRecord record = m_writer->write(m_stepper.particles(), pose, m_stepper.step(), m_stepper.wallLayout());
  rootCollective(m_comm, [&] {
    if (m_index) m_index->add(record, pose);
  });
}

std::string SimulationRun::saveLastGoodStep() {
  const CheckpointState &state = m_stepper.lastGoodState();
  LoopState saved = m_loop; // its totals end with the last good step: the failing one added none
  saved.earlier_wall_time += MPI_Wtime() - m_started;
  CheckpointState with_totals = state;
  with_totals.totals = saved.pack(m_stepper.timers().allSeconds());
  const std::string path = writeCheckpoint(m_config.output_dir, m_stepper.lastGoodParticles(), with_totals, m_comm);
  std::ostringstream s;
  s << "the last good step (" << state.clock.step << ", t = " << state.clock.time << " s) is in " << path
    << ": continue from it with -restart " << path << " (time.dt and time.courant may change on a restart)";
  return s.str();
}

void SimulationRun::checkpoint(const char *why) {
  ScopedStage stage(m_stepper.timers(), Stage::Checkpoint);
  const bool energy_lost = m_comm.any(m_energy_file && !m_energy_file->intact());
  if (m_comm.any(!m_recorder->intact()) || energy_lost)
    throw Error("cannot write " + m_config.output_dir + (energy_lost ? "/energy.csv" : "/probes.csv") +
                " (disk full?); no checkpoint written at step " +
                std::to_string(m_stepper.step()));
  CheckpointState state = m_stepper.checkpointState();
  LoopState saved = m_loop;
  saved.earlier_wall_time += MPI_Wtime() - m_started;
  state.totals = saved.pack(m_stepper.timers().allSeconds());
  const std::string path = writeCheckpoint(m_config.output_dir, m_stepper.particles(), state, m_comm);
  m_last_checkpoint_wall = MPI_Wtime();
  if (m_comm.isRoot()) {
    pruneCheckpoints(m_config.output_dir, m_config.checkpoint_keep);
    std::printf("mpslosh: checkpoint (%s) at step %ld, t = %g s: %s\n", why, m_stepper.step(), m_stepper.time(),
                path.c_str());
    std::fflush(stdout);
  }
}

/// -dry_run: the case set up as a run would be (lattice, partition, ghosts, neighbour rows, free
/// surface) without a step or a file; rank 0 prints one JSON object to standard output: the
/// particle counts under summary.json's names, per rank the owned particles by kind and the
/// ghosts, the lattice's box and the memory estimate.
void dryRun(const CaseConfig &config, const Communicator &comm) {
  TimeStepper stepper(config, comm);
  stepper.evaluateSurface();
  const ParticleSet &particles = stepper.particles();
  const std::int64_t mine[] = {static_cast<std::int64_t>(particles.countOwned(ParticleKind::Fluid)),
                               static_cast<std::int64_t>(particles.countOwned(ParticleKind::Wall)),
                               static_cast<std::int64_t>(particles.countOwned(ParticleKind::Dummy)),
                               static_cast<std::int64_t>(particles.ghostCount())};
  constexpr int kFigures = sizeof mine / sizeof mine[0];
  std::vector<std::int64_t> all(kFigures * static_cast<std::size_t>(comm.size()));
  MPI_Gather(mine, kFigures, MPI_INT64_T, all.data(), kFigures, MPI_INT64_T, 0, comm.raw());
  const MemoryEstimate memory = estimateMemory(config, comm);
  const std::int64_t fluid = stepper.globalCount(ParticleKind::Fluid), wall = stepper.globalCount(ParticleKind::Wall),
                     dummy = stepper.globalCount(ParticleKind::Dummy);
  if (!comm.isRoot()) return;
  nlohmann::ordered_json out;
  out["case"] = config.case_name;
  out["ranks"] = comm.size();
  out["dimensions"] = config.dimensions;
  out["spacing"] = config.spacing;
  out["fluid_particles"] = fluid;
  out["wall_particles"] = wall + dummy;
  out["wall_pressure_particles"] = wall;
  out["dummy_particles"] = dummy;
  const Vec3 lo = stepper.lattice().boundsLow(), hi = stepper.lattice().boundsHigh();
  out["lattice_box_m"] = {lo.x, lo.y, lo.z, hi.x, hi.y, hi.z};
  nlohmann::ordered_json per_rank = nlohmann::ordered_json::array();
  for (int r = 0; r < comm.size(); ++r) {
    const std::int64_t *v = all.data() + kFigures * r;
    per_rank.push_back({{"rank", r}, {"fluid", v[0]}, {"wall", v[1]}, {"dummy", v[2]}, {"ghosts", v[3]}});
  }
  out["per_rank"] = per_rank;
  out["memory_estimate_mb_per_rank"] = memory.needed_mb;
  out["memory_available_mb_per_rank"] = memory.available_mb;
  std::fputs((out.dump(2) + "\n").c_str(), stdout);
  std::fflush(stdout);
}

/// -help: every case key and, as the set-up reads them, the pressure solver's options, listed by
/// PETSc with their values and defaults; the case is set up (so that the listing is complete and
/// the case is checked), then the run ends without a step or a file.
void listOptions(const CaseConfig &config, const Communicator &comm) {
  throwOnPetscError(listCaseKeysForHelp(comm.raw()), "listing the case keys");
  TimeStepper stepper(config, comm);
  if (comm.isRoot()) std::printf("mpslosh: -help: the case was set up; no step taken, nothing written\n");
}

} // namespace

void runSimulation(const CaseConfig &config, const Communicator &comm) {
  if (config.help) return listOptions(config, comm);
  if (config.dry_run) return dryRun(config, comm);
  refuseIfTooLarge(config, comm);
  prepareOutputFolder(config, comm);
  SimulationRun run(config, comm);
  run.run();
}

} // namespace mps
