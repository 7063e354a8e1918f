#include "solver/simulation_run.hpp"

#include "core/error.hpp"
#include "probes/pressure_probes.hpp"
#include "probes/probe_recorder.hpp"
#include "probes/wave_gauges.hpp"
#include "solver/time_stepper.hpp"

#include <mpi.h>

#include <sys/resource.h>

#include <cmath>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <sstream>

namespace mps {

namespace {

void createOutputFolder(const CaseConfig &config, const Communicator &comm) {
  std::string problem;
  if (comm.isRoot()) {
    std::error_code ec;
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
};

/// Peak resident memory of this process in MB (Linux reports ru_maxrss in kB).
double peakRssMb() {
  rusage usage{};
  getrusage(RUSAGE_SELF, &usage);
  return usage.ru_maxrss / 1024.0;
}

/// Work in the units of the partition weights: fluid 1, wall 0.5.
double work(double fluid, double wall) { return fluid + 0.5 * wall; }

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
      << "  \"steps\": " << stats.steps << ",\n"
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
      << "  \"peak_rss_mb_max_rank\": " << peak_rss << ",\n"
      << "  \"stage_seconds_max_rank\": {";
  for (int s = 0; s < static_cast<int>(Stage::Count); ++s)
    out << (s ? ", " : "") << "\"" << StageTimers::name(static_cast<Stage>(s)) << "\": " << stage_seconds[s];
  out << "}\n}\n";
}

} // namespace

void runSimulation(const CaseConfig &config, const Communicator &comm) {
  createOutputFolder(config, comm);
  const double started = MPI_Wtime();
  TimeStepper stepper(config, comm);
  RunTotals totals;
  totals.fluid = stepper.globalCount(ParticleKind::Fluid);
  totals.wall = stepper.globalCount(ParticleKind::Wall);
  totals.dummy = stepper.globalCount(ParticleKind::Dummy);
  const long steps = config.stepCount();
  const long progress_every = config.progress_every > 0 ? config.progress_every : std::max(1L, steps / 100);
  if (comm.isRoot()) {
    std::printf("mpslosh: case %s on %d rank%s: %lld fluid, %lld wall, %lld dummy particles; l0 = %g m, dt = %g s, "
                "%ld steps to t = %g s\n",
                config.case_name.c_str(), comm.size(), comm.size() > 1 ? "s" : "", static_cast<long long>(totals.fluid),
                static_cast<long long>(totals.wall), static_cast<long long>(totals.dummy), config.spacing, config.dt,
                steps, config.time_end);
    std::fflush(stdout);
  }

  const PressureProbes probes(config.probes, config.probe_radius * config.spacing);
  const WaveGauges gauges(config.gauges, config.spacing);
  ProbeRecorder recorder(config.output_dir + "/probes.csv", config.probes, config.gauges, comm);
  RunStatistics stats;
  double next_probe = 0.0, ghost_sum = 0.0, imbalance_sum = 0.0;
  // the global particle counts do not change, so the mean work per rank is known
  const double mean_work = work(totals.fluid, totals.wall) / comm.size();
  const double loop_started = MPI_Wtime();
  while (stepper.step() < steps) {
    const StepFigures figures = stepper.advance();
    const double courant = figures.max_velocity * config.dt / config.spacing;
    stats.add(figures, courant);
    ghost_sum += comm.sum(stepper.ghostCount()) / comm.size();
    const ParticleSet &owned = stepper.particles();
    imbalance_sum += comm.max(work(owned.countOwned(ParticleKind::Fluid), owned.countOwned(ParticleKind::Wall))) /
                     std::max(1e-300, mean_work);
    if (probes.count() + gauges.count() > 0 && isDue(stepper.time(), config.probe_every, config.dt, next_probe))
      recorder.record(stepper.time(),
                      probes.count() > 0 ? probes.sample(stepper.particles(), comm) : std::vector<double>{},
                      gauges.count() > 0 ? gauges.sample(stepper.particles(), comm) : std::vector<double>{});
    if (comm.isRoot() && (stepper.step() % progress_every == 0 || stepper.step() == steps)) {
      const double elapsed = MPI_Wtime() - loop_started;
      const double left = elapsed / stepper.step() * (steps - stepper.step());
      std::printf("step %7ld/%ld  t = %8.4f s  dt = %.2e  CFL = %.3f  umax = %6.3f m/s  ksp = %3d (res %.2e)  "
                  "wall %s  left %s\n",
                  stepper.step(), steps, stepper.time(), config.dt, courant, figures.max_velocity,
                  figures.ksp_iterations, figures.ksp_residual, clock(elapsed).c_str(), clock(left).c_str());
      std::fflush(stdout);
    }
  }
  totals.wall_time = MPI_Wtime() - started;
  totals.ghosts_mean = stats.steps > 0 ? ghost_sum / stats.steps : 0.0;
  totals.imbalance_mean = stats.steps > 0 ? imbalance_sum / stats.steps : 1.0;
  writeSummary(config, comm, stepper, stats, totals);
  if (comm.isRoot()) {
    std::printf("mpslosh: done in %s; output in %s (probes.csv, summary.json)\n", clock(totals.wall_time).c_str(),
                config.output_dir.c_str());
    std::fflush(stdout);
  }
}

} // namespace mps
