#include "solver/run_statistics.hpp"

#include <algorithm>
#include <cmath>

namespace mps {

void RunStatistics::add(const StepFigures &step, double courant) {
  if (steps == 0) first_mean_density_ratio = step.mean_density_ratio;
  last_mean_density_ratio = step.mean_density_ratio;
  ++steps;
  ksp_iterations_sum += step.ksp_iterations;
  ksp_iterations_max = std::max(ksp_iterations_max, step.ksp_iterations);
  max_velocity = std::max(max_velocity, step.max_velocity);
  max_courant = std::max(max_courant, courant);
  if (!std::isnan(step.min_density_ratio)) min_density_ratio = std::min(min_density_ratio, step.min_density_ratio);
  max_density_ratio = std::max(max_density_ratio, step.max_density_ratio);
  wall_clamps += static_cast<std::int64_t>(step.wall_clamps);
  collisions += static_cast<std::int64_t>(step.collisions);
  floating_rows += static_cast<std::int64_t>(step.floating_rows);
  min_dt = std::min(min_dt, step.dt);
}

} // namespace mps
