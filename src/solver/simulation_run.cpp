#include "solver/simulation_run.hpp"

#include "core/error.hpp"
#include "probes/pressure_probes.hpp"
#include "output/checkpoint_file.hpp"
#include "output/field_writer.hpp"
#include "output/xdmf_writer.hpp"
#include "probes/probe_recorder.hpp"
#include "probes/wave_gauges.hpp"
#include "solver/time_stepper.hpp"

#include <mpi.h>

#include <sys/resource.h>

#include <csignal>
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

void createOutputFolder(const CaseConfig &config, const Communicator &comm) {
  std::string problem;
  if (comm.isRoot()) {
    std::error_code ec;
    if (config.restart.empty()) {
      const int removed = removeEarlierRun(config.output_dir);
      if (removed > 0)
        std::printf("mpslosh: removed %d field and checkpoint files of an earlier run in %s\n", removed,
                    config.output_dir.c_str());
    }
    std::filesystem::create_directories(config.output_dir, ec);
    if (ec) problem = ec.message();
    std::ofstream resolved(config.output_dir + "/case_resolved.yaml");
    if (problem.empty() && !resolved) problem = "cannot write case_resolved.yaml";
    resolved << toYaml(config);
  }
  if (comm.any(!problem.empty())) throw ConfigError("cannot create output folder '" + config.output_dir + "'" +
                                                    (problem.empty() ? "" : ": " + problem));
}

std::string clock(double seconds) {
  const long s = std::lround(std::max(0.0, seconds));
  char buffer[32];
  std::snprintf(buffer, sizeof buffer, "%ld:%02ld:%02ld", s / 3600, (s / 60) % 60, s % 60);
  return buffer;
}

/// The sampling due at time t for an interval (0: every step).
bool isDue(double t, double every, double dt, double &next) {
  if (every <= 0) return true;
  if (t + 0.5 * dt < next) return false;
  next += every;
  return true;
}

struct RunTotals {
  std::int64_t fluid = 0, wall = 0, dummy = 0;
  double wall_time = 0.0;
  double ghosts_mean = 0.0;
  double imbalance_mean = 0.0; ///< max over mean of the per-rank work, averaged over the steps
  bool completed = false;      ///< reached time.end (false: stopped by a signal)
};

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
/// its statistics and its sampling clocks.
struct LoopState {
  RunStatistics stats;
  double ghost_sum = 0.0, imbalance_sum = 0.0, earlier_wall_time = 0.0;
  double next_probe = 0.0, next_output = 0.0, next_checkpoint = 0.0;

  /// The totals and the stage timers' seconds, as one vector.
  std::vector<double> pack(const std::vector<double> &timer_seconds) const {
    std::vector<double> v = numbers();
    v.insert(v.end(), timer_seconds.begin(), timer_seconds.end());
    return v;
  }
  std::vector<double> numbers() const {
    return {static_cast<double>(stats.steps), stats.ksp_iterations_sum, static_cast<double>(stats.ksp_iterations_max),
            stats.max_velocity, stats.max_courant, stats.min_density_ratio, stats.max_density_ratio,
            static_cast<double>(stats.wall_clamps), ghost_sum, imbalance_sum, earlier_wall_time, next_probe,
            next_output, next_checkpoint, stats.min_dt};
  }
  std::vector<double> stage_seconds; ///< of the run before a restart
  void unpack(const std::vector<double> &v) {
    if (v.size() != 15 + kStageCount)
      throw ConfigError("-restart: the checkpoint's run totals are not those of this version");
    stats.steps = static_cast<long>(v[0]);
    stats.ksp_iterations_sum = v[1];
    stats.ksp_iterations_max = static_cast<int>(v[2]);
    stats.max_velocity = v[3];
    stats.max_courant = v[4];
    stats.min_density_ratio = v[5];
    stats.max_density_ratio = v[6];
    stats.wall_clamps = static_cast<std::int64_t>(v[7]);
    ghost_sum = v[8];
    imbalance_sum = v[9];
    earlier_wall_time = v[10];
    next_probe = v[11];
    next_output = v[12];
    next_checkpoint = v[13];
    stats.min_dt = v[14];
    stage_seconds.assign(v.begin() + 15, v.end());
  }
};

void writeSummary(const CaseConfig &config, const Communicator &comm, const TimeStepper &stepper,
                  const RunStatistics &stats, const RunTotals &totals) {
  const double particle_steps = static_cast<double>(totals.fluid) * std::max<long>(1, stats.steps);
  const std::int64_t lost = stepper.particlesOutsideTank();
  const double peak_rss = comm.max(peakRssMb());
  std::vector<double> stage_seconds;
  for (int s = 0; s < static_cast<int>(Stage::Count); ++s)
    stage_seconds.push_back(comm.max(stepper.timers().seconds(static_cast<Stage>(s))));
  if (!comm.isRoot()) return;
  std::ofstream out(config.output_dir + "/summary.json");
  out.precision(10);
  out << "{\n"
      << "  \"case\": \"" << config.case_name << "\",\n"
      << "  \"ranks\": " << comm.size() << ",\n"
      << "  \"fluid_particles\": " << totals.fluid << ",\n"
      << "  \"wall_particles\": " << totals.wall + totals.dummy << ",\n"
      << "  \"wall_pressure_particles\": " << totals.wall << ",\n"
      << "  \"dummy_particles\": " << totals.dummy << ",\n"
      << "  \"spacing\": " << config.spacing << ",\n"
      << "  \"dt\": " << config.dt << ",\n"
      << "  \"dt_min\": " << (stats.steps > 0 ? stats.min_dt : config.dt) << ",\n"
      << "  \"steps\": " << stats.steps << ",\n"
      << "  \"completed\": " << (totals.completed ? "true" : "false") << ",\n"
      << "  \"simulated_time\": " << stepper.time() << ",\n"
      << "  \"wall_time_s\": " << totals.wall_time << ",\n"
      << "  \"us_per_particle_step\": " << totals.wall_time / particle_steps * 1e6 << ",\n"
      << "  \"ksp_iterations_mean\": " << stats.kspIterationsMean() << ",\n"
      << "  \"ksp_iterations_max\": " << stats.ksp_iterations_max << ",\n"
      << "  \"particles_lost\": " << lost << ",\n"
      << "  \"wall_clamps\": " << stats.wall_clamps << ",\n"
      << "  \"max_velocity\": " << stats.max_velocity << ",\n"
      << "  \"max_courant\": " << stats.max_courant << ",\n"
      << "  \"min_number_density_ratio\": " << stats.min_density_ratio << ",\n"
      << "  \"max_number_density_ratio\": " << stats.max_density_ratio << ",\n"
      << "  \"ghost_particles_mean\": " << totals.ghosts_mean << ",\n"
      << "  \"imbalance_max_over_mean\": " << totals.imbalance_mean << ",\n"
      << "  \"repartitions\": " << stepper.repartitions() << ",\n"
      << "  \"peak_rss_mb_max_rank\": " << peak_rss << ",\n"
      << "  \"stage_seconds_max_rank\": {";
  for (int s = 0; s < static_cast<int>(Stage::Count); ++s)
    out << (s ? ", " : "") << "\"" << StageTimers::name(static_cast<Stage>(s)) << "\": " << stage_seconds[s];
  out << "}\n}\n";
}

/// One run: the time loop and everything it writes. Every member function is collective.
class SimulationRun {
public:
  SimulationRun(const CaseConfig &config, const Communicator &comm)
      : m_config(config), m_comm(comm), m_started(MPI_Wtime()), m_stepper(config, comm),
        m_probes(config.probes, ProbeSettings{config.probe_mode, config.probe_footprint * config.spacing,
                                              config.probe_radius * config.spacing, config.tank_size}),
        m_gauges(config.gauges, config.spacing),
        m_fields(selectFields(config.output_fields)) {
    m_totals.fluid = m_stepper.globalCount(ParticleKind::Fluid);
    m_totals.wall = m_stepper.globalCount(ParticleKind::Wall);
    m_totals.dummy = m_stepper.globalCount(ParticleKind::Dummy);
    if (config.output_every > 0) {
      m_writer = std::make_unique<FieldWriter>(config.output_dir, m_fields, m_stepper.operators().reference().n0_gradient,
                                               comm);
      if (comm.isRoot()) m_index = std::make_unique<XdmfWriter>(config.output_dir, m_fields, config.tank_size);
    }
    if (!config.restart.empty()) restore();
    m_recorder = std::make_unique<ProbeRecorder>(config.output_dir + "/probes.csv", config.probes, config.gauges, comm,
                                                 config.restart.empty() ? -1.0 : m_stepper.time());
  }

  void run();

private:
  void restore();
  void announce() const;
  void afterStep(const StepFigures &figures);
  void progress(const StepFigures &figures, double courant) const;
  void writeFields();
  void checkpoint(const char *why);

  const CaseConfig &m_config;
  Communicator m_comm;
  double m_started;
  TimeStepper m_stepper;
  PressureProbes m_probes;
  WaveGauges m_gauges;
  FieldSelection m_fields;
  std::unique_ptr<ProbeRecorder> m_recorder;
  std::unique_ptr<FieldWriter> m_writer;
  std::unique_ptr<XdmfWriter> m_index; ///< rank 0 only
  LoopState m_loop;
  RunTotals m_totals;
  double m_loop_started = 0.0;
  double m_first_time = 0.0;
};

void SimulationRun::restore() {
  const std::string path = resolveCheckpoint(m_config.restart);
  ParticleSet particles;
  const CheckpointState state = readCheckpoint(path, particles, m_comm);
  if (state.spacing != m_config.spacing || state.dt != m_config.dt)
    throw ConfigError("-restart: " + path + " was written with l0 = " + std::to_string(state.spacing) +
                      " m, dt = " + std::to_string(state.dt) + " s; this run has l0 = " +
                      std::to_string(m_config.spacing) + " m, dt = " + std::to_string(m_config.dt) +
                      " s (both must stay the same)");
  if (state.time > m_config.time_end * (1 + 1e-12))
    throw ConfigError("-restart: the checkpoint is at t = " + std::to_string(state.time) +
                      " s, beyond time.end; give a later -time_end");
  m_loop.unpack(state.totals);
  m_stepper.timers().addEarlier(m_loop.stage_seconds);
  m_stepper.restore(std::move(particles), state);
  if (m_index) m_index->restore(state.step);
  if (m_comm.isRoot()) {
    std::printf("mpslosh: restart from %s at step %ld, t = %g s (%s)\n", path.c_str(), state.step, state.time,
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
  while (!m_stepper.finished() && !stopped) {
    afterStep(m_stepper.advance());
    if (m_comm.any(g_stop_signal != 0)) {
      checkpoint(g_stop_signal == SIGTERM ? "SIGTERM" : "SIGUSR1");
      stopped = true;
    }
  }
  if (!stopped) checkpoint("end of run");
  m_totals.completed = !stopped;
  m_totals.wall_time = m_loop.earlier_wall_time + MPI_Wtime() - m_started;
  const long run_steps = std::max<long>(1, m_loop.stats.steps);
  m_totals.ghosts_mean = m_loop.stats.steps > 0 ? m_loop.ghost_sum / run_steps : 0.0;
  m_totals.imbalance_mean = m_loop.stats.steps > 0 ? m_loop.imbalance_sum / run_steps : 1.0;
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
  if (m_index) m_index->add(record, pose);
}

void SimulationRun::checkpoint(const char *why) {
  ScopedStage stage(m_stepper.timers(), Stage::Checkpoint);
  CheckpointState state = m_stepper.checkpointState();
  LoopState saved = m_loop;
  saved.earlier_wall_time += MPI_Wtime() - m_started;
  state.totals = saved.pack(m_stepper.timers().allSeconds());
  const std::string path = writeCheckpoint(m_config.output_dir, m_stepper.particles(), state, m_comm);
  if (m_comm.isRoot()) {
    pruneCheckpoints(m_config.output_dir, m_config.checkpoint_keep);
    std::printf("mpslosh: checkpoint (%s) at step %ld, t = %g s: %s\n", why, m_stepper.step(), m_stepper.time(),
                path.c_str());
    std::fflush(stdout);
  }
}

} // namespace

void runSimulation(const CaseConfig &config, const Communicator &comm) {
  createOutputFolder(config, comm);
  SimulationRun run(config, comm);
  run.run();
}

} // namespace mps
