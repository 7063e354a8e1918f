#pragma once
// TimeStepper: owns this rank's particles and advances them by one MPS step, written as the
// algorithm reads in Yang, Tang & Wan, sections 2.5-2.6 (see advance()):
//
//   1. migrate       particles that left this rank's cells change owner (after a repartition
//                    when the work per rank has drifted apart)
//   2. halo          ghosts of the neighbour ranks' particles near this rank's cells
//   3. predict       u* = u^n + dt f, r* = r^n + dt u*; the step's one neighbour list at r*;
//                    u* += dt nu lap u^n on it (eq. 2, explicit part); then the collision
//                    model keeps particles from overlapping (Lee et al. 2011)
//   4. free surface  n* at r*, asymmetry F; P = 0 on surface particles    (eqs. 4, 9-11)
//   5. pressure      PPE with the mixed source, one distributed solve       (eq. 8)
//   6. correct       u^{n+1} = u* - dt/rho grad P, r^{n+1} = r* + dt (u^{n+1} - u*)   (eq. 5)
//   7. shift         with mps.shifting, r += dr from the concentration gradient, u carried along
//                    (Lind et al. 2012; mps/particle_shifting.hpp)
//   8. walls         a fluid particle that crossed a tank wall is put back on it
//
// Everything is solved in the tank frame; TankMotion supplies the inertial body force f.
#include "config/case_config.hpp"
#include "core/communicator.hpp"
#include "motion/tank_lattice.hpp"
#include "motion/tank_motion.hpp"
#include "mps/free_surface.hpp"
#include "mps/mps_operators.hpp"
#include "mps/particle_shifting.hpp"
#include "neighbor/neighbor_list.hpp"
#include "output/checkpoint_file.hpp"
#include "output/field_writer.hpp"
#include "parallel/cell_decomposition.hpp"
#include "parallel/halo_plan.hpp"
#include "parallel/load_balancer.hpp"
#include "parallel/migration_plan.hpp"
#include "particles/cell_grid.hpp"
#include "particles/particle_set.hpp"
#include "ppe/pressure_solver.hpp"
#include "probes/pressure_probes.hpp"
#include "solver/run_statistics.hpp"
#include "solver/stage_timers.hpp"
#include "solver/time_step_controller.hpp"

#include <memory>

namespace mps {


class TimeStepper {
public:
  TimeStepper(const CaseConfig &config, const Communicator &comm);

  /// Advances by one time step and returns the step's reduced figures.
  /// Throws SimulationError (on every rank) for a NaN, a too-large step or a failed solve.
  StepFigures advance();

  double time() const { return m_clock.time(); }
  bool finished() const { return m_clock.finished(); }
  long step() const { return m_clock.step(); }
  /// Steps that built the neighbour list a second time (after large collision moves).
  long listRebuilds() const { return m_list_rebuilds; }
  const ParticleSet &particles() const { return m_particles; }
  const MpsOperators &operators() const { return m_operators; }
  /// The pressure solver's options in effect (for case_resolved.yaml).
  SolverSettings solverSettings() const { return m_pressure.settings(); }
  const StageTimers &timers() const { return m_timers; }
  StageTimers &timers() { return m_timers; } ///< the run loop times its output stages here too
  const TankMotion &motion() const { return m_motion; }
  const TankLattice &lattice() const { return m_lattice; }
  std::int64_t globalCount(ParticleKind kind) const;
  /// Fluid particles outside the tank (after the wall safety net: 0 unless the run broke).
  std::int64_t particlesOutsideTank() const;
  /// Mean ghost count per rank in the last step.
  double ghostCount() const { return static_cast<double>(m_particles.ghostCount()); }
  /// max over mean of the work per rank at the start of the last step.
  double imbalance() const { return m_imbalance; }
  /// Number density and free-surface flags at the current positions (step 4 alone), so that
  /// an output before the first step shows them too. advance() recomputes them anyway.
  void evaluateSurface();
  /// rho f at a point at rest in the tank at the current time: the pressure gradient of the fluid
  /// at rest, along which the probes carry a wall particle's pressure to the probe point.
  QuasiStaticGradient quasiStaticGradient() const;
  /// The tank's pose at the current time, for the field output.
  TankPose pose() const;
  /// Changes whenever the wall particles' order on the ranks changes (repartition, restart).
  int wallLayout() const { return m_balancer.partitions() + m_restores; }

  /// The state a checkpoint needs besides the particles (the run loop adds its totals).
  CheckpointState checkpointState() const;
  /// The particles and the checkpoint state at the start of the step being taken (after the
  /// last step that completed): what a run that fails inside a step saves.
  const ParticleSet &lastGoodParticles() const { return m_last_good_particles; }
  const CheckpointState &lastGoodState() const { return m_last_good_state; }
  /// After a step failed (SimulationError): back to the state at its start, to take it again
  /// with half its dt, which then holds for TimeStepController::kRetryHoldSteps steps before the slow rise takes it
  /// back up (a time.dt that is too large would otherwise fail again within a few steps).
  /// Returns the new dt.
  double retryWithHalfStep();
  /// Continues from a checkpoint: takes its particles (read by readCheckpoint), time, step and,
  /// on the writer's rank count, its owner map; otherwise partitions anew and migrates.
  void restore(ParticleSet particles, const CheckpointState &state);
  int repartitions() const { return m_balancer.repartitions(); }

private:
  void createParticles();
  void migrateParticles();
  /// Sorts the owned particles into the cell order of the neighbour search's grid (every step:
  /// a radix sort by cell and one pass over the persistent fields).
  void reorderParticles();
  /// The balance's work (particleWork) of the owned particles, in total and per cell.
  double ownedWork() const;
  std::vector<double> ownedCellWork() const;
  /// Whether owned particle i is a wall near the water (ParticleSet::nearWater, which migrates
  /// with it and is in the checkpoint, so a restart weighs as the run did): it had rows in the
  /// last neighbour list, or, before the first, it lies within the wide radius of the case's
  /// initial fluid block (nearFluidBlock, set in createParticles).
  bool wallNearWater(std::size_t i) const;
  bool nearFluidBlock(const Vec3 &p) const;
  void exchangeGhosts();
  void findNeighbors();
  void predict(const TankKinematics &kinematics);
  void addViscousTerm();
  void refreshGhostPrediction();
  /// Applies the collision model; returns the largest move it gave a particle (all ranks).
  double resolveCollisions();
  void checkHaloReach() const;
  /// The neighbour lists reach this far beyond re (m).
  double listSkin() const;
  /// The largest move from r^n for which the halo built at r^n still holds every pair at r*.
  double haloReachLimit() const;
  std::string runawayMessage(long step, double time, double moved) const;
  void detectFreeSurface();
  PressureSolveReport solvePressure();
  void updateDummyGradient();
  void updateSourceRate();
  /// The Dirichlet pressure of the surface particles (mps.surface_condition), owned and ghost.
  void setSurfacePressure();
  void correct();
  /// Step 7: particle shifting of the fluid (mps.shifting > 0), on the step's neighbour list.
  void shiftParticles();
  double enforceWalls();
  /// output.energy_budget: the correction's velocity change had the pressure not been clamped.
  void keepUnclampedCorrection();
  double particleMass() const; ///< rho l0^3; rho l0^2 (per metre of breadth) in 2D
  EnergyBudget reduceEnergy() const; ///< the step's terms and the energy at its end, over all ranks
  /// The step's figures over all ranks; `wall_clamps` and `floating_rows` (PPE rows pinned) are this rank's.
  StepFigures reduceFigures(double wall_clamps, double floating_rows) const;
  void rememberStepStart();
  /// A fluid speed above this times sqrt(g L) (L the largest tank side) stops the run: no
  /// sloshing flow comes near it (a free fall the tank's height reaches sqrt(2 g H)), a blow-up does.
  static constexpr double kBlowUpSpeedFactor = 20.0;
  /// Throws UnstableFlowError when the step left a fluid speed above kBlowUpSpeedFactor sqrt(g L).
  void checkBlowUp(double max_velocity) const;
  /// The largest particle shift of one step, in l0.
  static constexpr double kMaxShift = 0.1;
  /// "gid at (x, y, z) with velocity (...)" of the fluid particle that moved `displacement`.
  std::string describeFastest(double displacement) const;

  const CaseConfig &m_config;
  Communicator m_comm;
  TankLattice m_lattice;
  TankMotion m_motion;
  MpsOperators m_operators;
  FreeSurfaceCriterion m_surface;
  CollisionModel m_collision;
  ShiftingModel m_shifting;
  CellDecomposition m_decomposition;
  LoadBalancer m_balancer;
  HaloPlan m_halo;
  MigrationPlan m_migration;
  CellGrid m_cell_grid; ///< cells of half the lists' wide radius: particle order and neighbour bins
  ParticleSet m_particles;
  NeighborList m_neighbors;
  PressureSolver m_pressure;
  StageTimers m_timers;

  std::vector<Vec3> m_start_position; ///< r^n of owned particles, for the displacement check
  std::vector<Vec3> m_start_velocity; ///< u^n of owned particles, for the source of eq. (8)
  std::vector<Vec3> m_source_rate;    ///< owned and ghost: the rate whose divergence eq. (8) removes
  std::vector<Vec3> m_viscous_change;
  std::vector<RowRule> m_row_rules; ///< owned and ghost: which particles get neighbour rows
  std::vector<double> m_rhs;
  std::vector<Vec3> m_collision_change;
  std::vector<Vec3> m_pressure_gradient; ///< eq. (5) per owned particle, kept to reuse its storage
  std::vector<Vec3> m_dummy_gradient; ///< rho f per owned particle: pressure gradient extrapolated into dummies
  TankKinematics m_kinematics;        ///< of the step being taken
  TimeStepController m_clock; ///< time, step and dt (its limits, rise, retry hold, landing on time.end)
  std::int64_t m_collisions = 0; ///< pairs the collision model acted on this step, all ranks
  double m_imbalance = 1.0;
  bool m_repartitioned = false;
  int m_restores = 0;
  ParticleSet m_last_good_particles; ///< the owned particles at the step's start (storage reused)
  CheckpointState m_last_good_state;
  bool m_energy_budget = false;         ///< output.energy_budget
  std::vector<Vec3> m_clamp_velocity_change, m_clamp_position_change; ///< owned: enforceWalls (energy budget)
  std::vector<Vec3> m_shift, m_shift_velocity_change; ///< owned: this step's particle shifts and their du
  std::vector<Vec3> m_unclamped_change; ///< owned: -dt grad P / rho before the clamp (energy budget)
  std::vector<double> m_unclamped_pressure; ///< owned and ghost, before the clamp (energy budget only)
  long m_list_rebuilds = 0; ///< steps whose collisions moved a particle more than half the list skin
};

} // namespace mps
