#pragma once
// RunStatistics: per-step health figures reduced over all ranks, and their run-long extremes,
// from which the progress line and summary.json are written.
#include "solver/energy_budget.hpp"

#include <cstdint>
#include <limits>

namespace mps {

/// One step's figures, identical on every rank after StepHealth reduction.
struct StepFigures {
  double max_velocity = 0.0;      ///< m/s, fluid
  double max_displacement = 0.0;  ///< m, fluid, this step
  double min_density_ratio = 0.0; ///< n*/n0 over fluid particles not on the free surface (NaN: none)
  double max_density_ratio = 0.0; ///< n*/n0 over fluid particles
  double mean_density_ratio = 0.0; ///< n*/n0 averaged over fluid particles not on the free surface (NaN: none)
  double collisions = 0.0;        ///< pairs the collision model acted on this step
  double bad_particle = -1.0;     ///< global id of a particle with a non-finite value, -1 if none
  double wall_clamps = 0.0;       ///< fluid particles put back inside the tank this step
  int ksp_iterations = 0;
  double floating_rows = 0.0; ///< PPE rows of clusters without a surface held at P = 0 this step
  double ksp_residual = 0.0;
  double imbalance = 1.0;    ///< max over mean of the work per rank at the step's start
  double dt = 0.0;           ///< s, the step's time step
  bool repartitioned = false; ///< the cells were re-partitioned at the step's start
  EnergyBudget energy;        ///< output.energy_budget only: the step's energy terms (J, all ranks)
};

struct RunStatistics {
  long steps = 0;
  double ksp_iterations_sum = 0.0;
  int ksp_iterations_max = 0;
  double max_velocity = 0.0;
  double max_courant = 0.0;
  double min_density_ratio = std::numeric_limits<double>::max();
  double max_density_ratio = 0.0;
  std::int64_t wall_clamps = 0;
  std::int64_t collisions = 0;
  std::int64_t floating_rows = 0; ///< PPE rows held at P = 0 as clusters without a surface, summed over steps
  double first_mean_density_ratio = 0.0; ///< of the first step: the fluid volume's drift is last / first
  double last_mean_density_ratio = 0.0;
  double min_dt = std::numeric_limits<double>::max();

  void add(const StepFigures &step, double courant);
  double kspIterationsMean() const { return steps > 0 ? ksp_iterations_sum / steps : 0.0; }
  /// The smallest n*/n0 off the free surface over the steps; NaN when no step had such fluid.
  double minDensityRatio() const {
    return min_density_ratio < std::numeric_limits<double>::max() ? min_density_ratio
                                                                   : std::numeric_limits<double>::quiet_NaN();
  }
};

} // namespace mps
