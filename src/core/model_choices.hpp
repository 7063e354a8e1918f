#pragma once
// Model choices shared by the case configuration and the modules that implement them.
#include <cmath>
#include <string>
#include <vector>

namespace mps {

/// Which pair pressure the gradient model, eq. (5), sums: the paper's conservative P_j + P_i,
/// Koshizuka et al.'s (1998) P_j - min(P) over the neighbourhood, which is always repulsive, or
/// P_j - P_i with Khayyer & Gotoh's (2011) corrective matrix, exact for a linear field, or the
/// corrective matrix with Koshizuka's P_j - min(P), repulsive like eq. (5) (CorrectedMinimum).
enum class GradientForm { Conservative, Minimum, Corrected, CorrectedMinimum };

/// The pair weight of CorrectedMinimum's repulsive part, (P_i - min P) C_i sum_j w(r) r_ij / r^2:
///  - Kernel: eq. (3)'s W, Khayyer & Gotoh's form. Its pair force w / r makes a still cubic
///    lattice unstable to shear (docs/validation.md, "Still water's slow instability").
///  - Wendland: w = a r^2 (1 - r/re)^3, the pair force r (1 - r/re)^3 of a Wendland C2 kernel's
///    gradient, under which the lattice is stable (a is set so that the lattice sums of w and of
///    eq. (3)'s W at the gradient's radius agree).
enum class RepulsionShape { Kernel, Wendland };

/// Where the free surface's P = 0 of eq. (8) holds (ARCHITECTURE.md, "The free-surface condition"):
///  - Particles: on the surface particles themselves, whose PPE neighbours beyond the surface are
///    missing from the rows (the paper's). In still water the first step then reads rho g (d - z)
///    +3.6 % at 4.01 l0 and -6.5 % at 2.1 l0 (docs/validation.md).
///  - Completed: P = 0 on the surface particles, each row completed with the neighbours it lacks
///    at the quasi-static pressure P_i + rho f . r (as the dummies are): a hydrostatic field is
///    exact on every row, the water line at the surface particles' centres.
///  - HalfLayer: Completed, with the water line half a spacing beyond the surface particles'
///    centres, where a particle's volume ends: a surface particle carries
///    P = max(0, -rho f . n l0 / 2), n its outward normal.
///  With either completion a wall particle at the water line is completed too, not held at a
///  Dirichlet value (wallSurfaceFlag in mps/free_surface.hpp).
enum class SurfaceCondition { Particles, Completed, HalfLayer };
/// How eq. (8)'s velocity-divergence term is computed (MpsOperators):
///  - Mps: the MPS divergence model D/n0 sum_j (u_j - u_i).r_ij / r^2 W (the paper's).
///  - DensityRate: -(Dn/Dt) / n0 with Dn/Dt = sum_j W'(r) (u_j - u_i).r_ij / r, the time
///    derivative of eq. (4): Khayyer & Gotoh's (2009) higher-order source.
enum class SourceDivergence { Mps, DensityRate };

/// Over what time eq. (8) removes the divergence that the last step left in u^n (TimeStepper's
/// source rate a = u^n / T + (u* - u^n) / dt):
///  - TimeScale (the default): T = max(tau, dt), tau eq. (8)'s density time scale:
///    a share dt / T of it a step, the same per second whatever dt the steps take. With dt = tau
///    it is Step. A fixed dt of 5e-4 s then gives SPHERIC's impacts 2-4 within 10 % of the
///    Courant-limited run's (docs/validation.md, "`mps.divergence_relaxation time_scale` is the
///    default"; ARCHITECTURE.md, "The source of eq. 8").
///  - Step: T = the dt of the step that left it, so all of it goes in one step, and a run at a
///    quarter of the step removes the particle noise it holds four times as often: its SPHERIC
///    impacts come early and spread out.
/// In still water the standing divergence is T gamma e / ((1 - gamma) tau^2), e = (n - n0) / n0,
/// whose share of the source cancels the density term's. Under TimeScale it stays put for any dt
/// up to tau. Under Step it follows dt: after a change the first step is right and the second is
/// off by the density term times (dt_before / dt_after - 1).
enum class DivergenceRelaxation { Step, TimeScale };

/// T of DivergenceRelaxation, in seconds.
constexpr double oldDivergenceTime(DivergenceRelaxation relaxation, double previous_dt, double dt, double tau) {
  return relaxation == DivergenceRelaxation::Step ? previous_dt : (tau > dt ? tau : dt);
}

/// Completed and HalfLayer complete the rows of eq. (6) beyond the free surface.
constexpr bool completesRows(SurfaceCondition c) { return c != SurfaceCondition::Particles; }

/// The neighbour lists' skin beyond the support radii, in l0: collisions move particles by
/// dt |du|, a few hundredths of l0; a list is rebuilt only after a larger move. It lengthens
/// the rows by (1 + 0.05/4.01)^3 - 1 = 3.8 % (Laplacian) and 7.3 % (gradient). A particle may
/// move 0.5 (particles.skin - kNeighborListSkin) l0 in a step before the halo misses a neighbour.
constexpr double kNeighborListSkin = 0.05;

/// The time a long gravity wave takes to cross one spacing, l0 / sqrt(g d) (d the fluid depth):
/// the unit of the discretisation's time scales below, so that a tank scaled at equal Froude
/// number and equal l0 / d (Froude similarity) gets the same dimensionless model.
inline double spacingCrossingTime(double spacing, double gravity, double depth) {
  return spacing / std::sqrt(gravity * depth);
}

/// The default tau of eq. (8)'s density term (mps.density_time_scale 0), in l0 / sqrt(g d): the
/// time.dt that the validation cases of the sloshing tanks were given (0.125 of it in the sway,
/// free-decay and Case A-D tanks; 0.12-0.16 in the others), kept as a fixed time so that
/// another time.dt changes the discretisation only, not the model.
constexpr double kDensityTimeFactor = 0.125;

/// A Courant-limited run (time.courant > 0) keeps dt at or below this many l0 / sqrt(g d); a fixed
/// time.dt above it is warned of. Still water with the default scheme stays calm up to 0.73-1.07
/// l0 / sqrt(g d) at depths 0.0625-0.25 m and l0 = 0.025 and 0.0125 m (benchmarks/dt_limit.py,
/// docs/stability.md): the limit follows l0 / sqrt(g d) within 30 % over a fourfold depth, where
/// it moves by 46 % in seconds. 0.26 is a margin of 2.8 or more under it, and l0 / (6 m/s) in the
/// 0.25 m deep tanks, the limit these had before.
constexpr double kCalmStepFactor = 0.26;
/// kCalmStepFactor l0 / sqrt(g d), in seconds.
inline double calmStepLimit(double spacing, double gravity, double depth) {
  return kCalmStepFactor * spacingCrossingTime(spacing, gravity, depth);
}

/// How much of the collision model's exchange (Lee et al. 2011) a step applies:
///  - Step: all of it, each step (Lee et al.'s): a run at a quarter of the step exchanges four
///    times as often, and its dissipation follows dt (free decay at time.dt 2e-3, 1e-3 and 5e-4 s:
///    0.79, 2.2 and 8.7 million events).
///  - TimeScale: the share min(1, dt / tau), tau eq. (8)'s density time scale: a pairwise damping
///    of approaching close pairs at the rate 1 / tau, the same per second whatever dt the steps
///    take (as an artificial viscosity is; Monaghan 1992, Annu. Rev. Astron. Astrophys. 30, eq. 4.1).
///    With dt >= tau it is Step.
enum class CollisionRelaxation { Step, TimeScale };

/// The share of a collision's exchange that a step of dt applies.
constexpr double collisionShare(CollisionRelaxation relaxation, double dt, double tau) {
  return relaxation == CollisionRelaxation::Step || dt >= tau ? 1.0 : dt / tau;
}

/// The frame the field output's XDMF shows the particles in (output.frame): the earth frame
/// (X = c + T + R (r - c), the tank drawn where it is) or the tank's own. The HDF5 files hold the
/// tank-frame positions and velocities either way; the earth frame adds them moved by the pose.
enum class OutputFrame { Earth, Tank };

/// How the cells are assigned to ranks (parallel/cell_partition.hpp).
enum class Partitioner { Metis, Slabs };

/// When the ranks are re-partitioned (parallel/load_balancer.hpp); the defaults are the parallel.*
/// keys' in config/case_key.cpp.
struct BalanceSettings {
  Partitioner partitioner = Partitioner::Metis;
  double threshold = 0.0; ///< repartition when max/mean work exceeds this; 0: never
  long interval = 1;      ///< steps at least between two partitions
};

/// A PETSc option of the pressure solver without its "ppe_" prefix ("ksp_rtol") and its value:
/// given in the case (ppe.*) or in effect in the solver (PressureSolver::settings()).
struct SolverOption {
  std::string name;
  std::string value;
};

/// mpslosh's own choice options of the pressure solver (-ppe_mat_type, -ppe_amg_stencil), the
/// default first: PressureSolver registers them with PETSc, the case reader checks a given value.
inline constexpr const char *kPpeMatrixTypes[] = {"aij", "hypre"};
inline constexpr const char *kPpeAmgStencils[] = {"narrow", "wide"};

/// The pressure solver's options after set-up (PressureSolver::settings()), for case_resolved.yaml.
struct SolverSettings {
  std::vector<SolverOption> in_effect;
  /// ppe options given that the solver had not read when it was set up (PetscOptionsLeftGet):
  /// misspelled, meant for another solver type, or read only at a solve (ksp_view).
  std::vector<std::string> unread;
};

} // namespace mps
