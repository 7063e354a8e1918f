#include "solver/time_stepper.hpp"

#include "core/dimensions.hpp"
#include "core/error.hpp"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <limits>
#include <sstream>

namespace mps {

namespace {

std::string at(long step, double time) {
  std::ostringstream s;
  s << "step " << step << ", t = " << time << " s";
  return s.str();
}

} // namespace

TimeStepper::TimeStepper(const CaseConfig &config, const Communicator &comm)
    : m_config(config), m_comm(comm), m_lattice(config), m_motion(config.motion, config.gravity),
      m_operators(config.spacing, config.mps.re_gradient * config.spacing, config.mps.re_laplacian * config.spacing,
                  config.mps.gradient_form, config.mps.repulsion_radius * config.spacing,
                  config.mps.repulsion_shape, config.mps.repulsion_strength, config.dimensions),
      m_surface{config.mps.surface_low, config.mps.surface_high, config.mps.surface_asymmetry},
      m_collision{config.mps.collision_distance * config.spacing, config.mps.collision_restitution},
      m_shifting{config.mps.shifting, kMaxShift * config.spacing},
      m_decomposition(m_lattice.boundsLow(), m_lattice.boundsHigh(),
                      (config.mps.re_laplacian + config.skin) * config.spacing, comm.rank(), comm.size()),
      m_balancer(m_decomposition, m_comm, config.balance), m_halo(m_decomposition, m_comm), m_migration(m_decomposition, m_comm),
      m_cell_grid(m_lattice.boundsLow(), m_lattice.boundsHigh(),
                  (config.mps.re_laplacian + kNeighborListSkin) * config.spacing / kNeighborBinsPerRadius),
      m_pressure(m_comm, m_operators), m_clock(TimeStepLimits::fromCase(config)) {
  m_energy_budget = config.energy_budget;
  m_pressure.setCompleteRows(completesRows(config.mps.surface_condition));
  createParticles();
}

void TimeStepper::createParticles() {
  // every rank walks the whole lattice; each counts the work of every size-th particle
  std::vector<double> work(m_decomposition.cellCount(), 0.0);
  const GlobalId ranks = static_cast<GlobalId>(m_comm.size()), rank = static_cast<GlobalId>(m_comm.rank());
  m_lattice.forEachParticle([&](const Vec3 &p, ParticleKind kind, GlobalId id) {
    if (id % ranks == rank) work[m_decomposition.cellOf(p)] += particleWork(kind, nearFluidBlock(p));
  });
  m_balancer.partition(work, 0);
  m_lattice.forEachParticle([&](const Vec3 &p, ParticleKind kind, GlobalId id) {
    if (m_decomposition.ownerOf(p) != m_comm.rank()) return;
    m_particles.addOwned(p, kind, id);
    m_particles.nearWater().back() = kind == ParticleKind::Wall && nearFluidBlock(p) ? 1 : 0; // until the first list
  });
  m_particles.reorderOwned(m_cell_grid.permutation(m_particles.position(), m_particles.ownedCount()));
}

void TimeStepper::reorderParticles() {
  m_particles.reorderOwned(m_cell_grid.permutation(m_particles.position(), m_particles.ownedCount()));
}

bool TimeStepper::nearFluidBlock(const Vec3 &p) const {
  return nearBox(p, m_config.fluid_lo, m_config.fluid_hi, m_operators.laplacianWeight().re + listSkin());
}

bool TimeStepper::wallNearWater(std::size_t i) const { return m_particles.nearWater()[i] != 0; }

std::int64_t TimeStepper::globalCount(ParticleKind kind) const {
  return m_comm.sum(static_cast<std::int64_t>(m_particles.countOwned(kind)));
}

std::int64_t TimeStepper::particlesOutsideTank() const {
  std::int64_t outside = 0;
  const auto &x = m_particles.position();
  for (std::size_t i = 0; i < m_particles.ownedCount(); ++i) {
    if (!m_particles.isFluid(i)) continue;
    bool inside = true;
    for (int d = 0; d < 3; ++d) inside = inside && x[i][d] >= 0.0 && x[i][d] <= m_config.tank_size[d];
    outside += inside ? 0 : 1;
  }
  return m_comm.sum(outside);
}

StepFigures TimeStepper::advance() {
  rememberStepStart();
  m_kinematics = m_motion.at(m_clock.time());
  {
    ScopedStage stage(m_timers, Stage::Migrate);
    migrateParticles();
    reorderParticles();
  }
  {
    ScopedStage stage(m_timers, Stage::Halo);
    exchangeGhosts();
  }
  {
    ScopedStage stage(m_timers, Stage::Predict);
    predict(m_kinematics);
  }
  {
    ScopedStage stage(m_timers, Stage::Halo);
    refreshGhostPrediction();
  }
  {
    ScopedStage stage(m_timers, Stage::Neighbors);
    findNeighbors(); // the step's one neighbour list, at r*
  }
  if (m_config.viscosity > 0) {
    ScopedStage stage(m_timers, Stage::Predict);
    addViscousTerm();
    refreshGhostPrediction();
  }
  double collision_shift = 0.0;
  m_collisions = 0;
  {
    ScopedStage stage(m_timers, Stage::Predict);
    collision_shift = resolveCollisions();
    checkHaloReach();
  }
  if (collision_shift > 0.5 * listSkin()) { // a pair may have come within re: the list is stale
    ScopedStage stage(m_timers, Stage::Neighbors);
    findNeighbors();
    ++m_list_rebuilds;
  }
  {
    ScopedStage stage(m_timers, Stage::FreeSurface);
    detectFreeSurface();
  }
  PressureSolveReport solve;
  {
    ScopedStage stage(m_timers, Stage::Pressure);
    try {
      solve = solvePressure();
    } catch (const SimulationError &e) {
      throw SimulationError(at(m_clock.step() + 1, m_clock.time() + m_clock.dt()) + ": " + e.what());
    }
  }
  double clamps = 0;
  {
    ScopedStage stage(m_timers, Stage::Correct);
    correct();
    shiftParticles();
    clamps = enforceWalls();
  }
  m_clock.completeStep();

  StepFigures figures = reduceFigures(clamps, static_cast<double>(solve.floating_rows));
  figures.dt = m_clock.dt();
  figures.ksp_iterations = solve.iterations;
  figures.ksp_residual = solve.residual_norm;
  figures.imbalance = m_imbalance;
  figures.repartitioned = m_repartitioned;
  if (figures.bad_particle >= 0)
    throw SimulationError(at(m_clock.step(), m_clock.time()) + ": particle " + std::to_string(static_cast<GlobalId>(figures.bad_particle)) +
                          " has a non-finite position or velocity");
  const double limit = haloReachLimit();
  if (figures.max_displacement > limit)
    throw SimulationError(runawayMessage(m_clock.step(), m_clock.time(), figures.max_displacement));
  checkBlowUp(figures.max_velocity);
  m_clock.chooseNext(figures.max_velocity);
  return figures;
}

void TimeStepper::rememberStepStart() {
  // the state a checkpoint at the end of the last step would have written (owned particles;
  // the ghosts are rebuilt each step), copied into the storage of the last copy
  m_last_good_particles.copyOwnedFrom(m_particles);
  m_last_good_state = checkpointState();
}

double TimeStepper::retryWithHalfStep() {
  const CheckpointState &start = m_last_good_state;
  m_particles.copyOwnedFrom(m_last_good_particles);
  m_clock.retryFrom(start.clock);
  // the failed step may have repartitioned: the restored particles belong to the owner map
  // they were saved under, and the next migration may reach neighbour ranks only
  m_balancer.adopt(start.cell_owner, start.partitions, start.last_partition_step);
  return m_clock.dt();
}

void TimeStepper::checkBlowUp(double max_velocity) const {
  // a Courant limit that chases a blow-up would take millions of steps to reach time.end: stop
  // at a speed no sloshing flow reaches (ARCHITECTURE.md, "Errors")
  const double largest_side = std::max({m_config.tank_size.x, m_config.tank_size.y, m_config.tank_size.z});
  const double blow_up_speed = kBlowUpSpeedFactor * std::sqrt(m_config.gravity * largest_side);
  if (max_velocity > blow_up_speed)
    throw UnstableFlowError(at(m_clock.step(), m_clock.time()) + ": the fastest fluid particle moves at " + std::to_string(max_velocity) +
                            " m/s, more than " + std::to_string(kBlowUpSpeedFactor) + " sqrt(g L) = " +
                            std::to_string(blow_up_speed) + " m/s (L the largest tank side): the flow has become "
                            "unstable; reduce time.dt or time.courant, or use the default mps.gradient");
}

void TimeStepper::migrateParticles() {
  m_particles.resizeGhosts(0);
  m_imbalance = m_balancer.measureImbalance(ownedWork());
  MigrationPlan::Reach reach = MigrationPlan::Reach::Neighbors;
  m_repartitioned = m_balancer.isDue(m_imbalance, m_clock.step());
  if (m_repartitioned) {
    m_balancer.partition(ownedCellWork(), m_clock.step());
    reach = MigrationPlan::Reach::AnyRank;
  }
  m_migration.build(m_particles.position(), m_particles.ownedCount(), reach);
  if (m_comm.sum(static_cast<std::int64_t>(m_migration.leavingCount())) == 0) return;
  m_particles.forEachPersistentField([&](auto &field) { m_migration.apply(field); });
  m_particles.setOwnedCount(m_migration.ownedAfter());
}

void TimeStepper::evaluateSurface() {
  exchangeGhosts();
  findNeighbors();
  detectFreeSurface();
}

QuasiStaticGradient TimeStepper::quasiStaticGradient() const {
  const TankKinematics k = m_motion.at(m_clock.time());
  return [this, k](const Vec3 &r) { return m_config.density * m_motion.bodyForce(k, r, Vec3{}); };
}

TankPose TimeStepper::pose() const {
  const TankKinematics k = m_motion.at(m_clock.time());
  return TankPose{m_clock.time(), k.rotation, k.translation, m_motion.center(), k.euler_angles};
}

CheckpointState TimeStepper::checkpointState() const {
  CheckpointState state;
  state.clock = m_clock.state();
  state.partitions = m_balancer.partitions();
  state.last_partition_step = m_balancer.lastPartitionStep();
  state.cell_owner = m_decomposition.owners();
  state.spacing = m_config.spacing;
  state.dimensions = m_config.dimensions;
  state.dt = m_config.dt;
  return state;
}

void TimeStepper::restore(ParticleSet particles, const CheckpointState &state) {
  m_particles = std::move(particles);
  m_clock.restore(state.clock);
  ++m_restores;
  if (state.same_layout && state.cell_owner.size() == m_decomposition.cellCount()) {
    m_balancer.adopt(state.cell_owner, state.partitions, state.last_partition_step);
    return; // every rank holds exactly the particles it wrote
  }
  m_balancer.partition(ownedCellWork(), m_clock.step());
  m_migration.build(m_particles.position(), m_particles.ownedCount(), MigrationPlan::Reach::AnyRank);
  m_particles.forEachPersistentField([&](auto &field) { m_migration.apply(field); });
  m_particles.setOwnedCount(m_migration.ownedAfter());
  m_particles.reorderOwned(m_cell_grid.permutation(m_particles.position(), m_particles.ownedCount()));
  // the history goes on: this partition counts as one more repartition
  m_balancer.adopt(m_decomposition.owners(), state.partitions + 1, m_clock.step());
}

double TimeStepper::ownedWork() const {
  double work = 0.0;
  for (std::size_t i = 0; i < m_particles.ownedCount(); ++i) work += particleWork(m_particles.kind()[i], wallNearWater(i));
  return work;
}

std::vector<double> TimeStepper::ownedCellWork() const {
  std::vector<double> work(m_decomposition.cellCount(), 0.0);
  for (std::size_t i = 0; i < m_particles.ownedCount(); ++i)
    work[m_decomposition.cellOf(m_particles.position()[i])] += particleWork(m_particles.kind()[i], wallNearWater(i));
  return work;
}

void TimeStepper::exchangeGhosts() {
  m_halo.build(m_particles.position(), m_particles.ownedCount());
  m_particles.resizeGhosts(m_halo.ghostCount());
  m_halo.gather(m_particles.position());
  m_halo.gather(m_particles.velocity());
  m_halo.gather(m_particles.kind());
  m_halo.gather(m_particles.globalId());
}

double TimeStepper::listSkin() const { return kNeighborListSkin * m_config.spacing; }

void TimeStepper::findNeighbors() {
  // lists reach a skin beyond both radii, so that the collisions' small moves leave them
  // complete (every operator weighs a pair by W(r), which is 0 from re on); rows for fluid,
  // for walls near fluid only (a dry wall is P = 0 and no PPE unknown), none for dummies
  const auto &kind = m_particles.kind();
  m_row_rules.resize(kind.size());
  for (std::size_t i = 0; i < kind.size(); ++i)
    m_row_rules[i] = kind[i] == ParticleKind::Fluid  ? RowRule::Always
                     : kind[i] == ParticleKind::Wall ? RowRule::NearAlways
                                                     : RowRule::Never;
  buildNeighborList(m_particles.position(), m_particles.ownedCount(), m_operators.laplacianWeight().re + listSkin(),
                    m_operators.gradientWeight().re + listSkin(), m_row_rules, m_cell_grid, m_neighbors);
  auto &near_water = m_particles.nearWater(); // the balance's weight at the next step (wallNearWater)
  for (std::size_t i = 0; i < m_particles.ownedCount(); ++i)
    near_water[i] = kind[i] == ParticleKind::Wall && m_neighbors.hasRow(i) ? 1 : 0;
}

void TimeStepper::predict(const TankKinematics &kinematics) {
  // eq. (2), explicit part without viscosity: u* = u^n + dt f, r* = r^n + dt u*
  auto &x = m_particles.position();
  auto &u = m_particles.velocity();
  const std::size_t owned = m_particles.ownedCount();
  m_start_position.assign(x.begin(), x.begin() + static_cast<long>(owned));
  m_start_velocity.assign(u.begin(), u.end()); // owned and ghosts: u^n for the viscous term
  for (std::size_t i = 0; i < owned; ++i) {
    if (!m_particles.isFluid(i)) continue;
    u[i] += m_clock.dt() * m_motion.bodyForce(kinematics, x[i], u[i]);
    x[i] += m_clock.dt() * u[i];
  }
}

void TimeStepper::addViscousTerm() {
  // eq. (2)'s viscous part, u* += dt nu lap u^n (eq. 6), evaluated on the list at r*: the
  // weights move by dt |u| / l0 of a term of about 1e-3 g at nu = 1e-6, and the step keeps one
  // neighbour list (ARCHITECTURE.md, "One neighbour list per step")
  auto &x = m_particles.position();
  auto &u = m_particles.velocity();
  const std::size_t owned = m_particles.ownedCount();
  const double nu = m_config.viscosity;
  m_viscous_change.assign(owned, Vec3{});
  for (std::size_t i = 0; i < owned; ++i)
    if (m_particles.isFluid(i))
      m_viscous_change[i] = (m_clock.dt() * nu) * m_operators.laplacian(x, m_start_velocity, m_neighbors.wide, i);
  for (std::size_t i = 0; i < owned; ++i) {
    u[i] += m_viscous_change[i];
    x[i] += m_clock.dt() * m_viscous_change[i];
  }
}

void TimeStepper::refreshGhostPrediction() {
  m_halo.gather(m_particles.position());
  m_halo.gather(m_particles.velocity());
}

double TimeStepper::resolveCollisions() {
  auto &x = m_particles.position();
  auto &u = m_particles.velocity();
  const std::size_t owned = m_particles.ownedCount();
  m_collision_change.assign(owned, Vec3{});
  long collisions = 0;
  for (std::size_t i = 0; i < owned; ++i)
    if (m_particles.isFluid(i))
      collisions += m_operators.collisionChange(x, u, m_particles.kind(), m_neighbors.narrow(), i, m_collision,
                                                m_collision_change[i]);
  m_collisions = m_comm.sum(static_cast<std::int64_t>(collisions));
  if (m_collisions == 0) return 0.0;
  const double share = collisionShare(m_config.mps.collision_relaxation, m_clock.dt(), m_config.densityTimeScale());
  double shift = 0.0;
  for (std::size_t i = 0; i < owned; ++i) {
    m_collision_change[i] *= share;
    u[i] += m_collision_change[i];
    x[i] += m_clock.dt() * m_collision_change[i];
    shift = std::max(shift, m_clock.dt() * norm(m_collision_change[i]));
  }
  m_halo.gather(x);
  m_halo.gather(u);
  return m_comm.max(shift);
}

void TimeStepper::checkHaloReach() const {
  // the halo was built at r^n: it holds every neighbour at r* (within re and the list's skin)
  // only while no particle has moved more than half of the halo's skin less the list's
  const auto &x = m_particles.position();
  double moved = 0.0;
  for (std::size_t i = 0; i < m_particles.ownedCount(); ++i)
    if (m_particles.isFluid(i)) moved = std::max(moved, norm(x[i] - m_start_position[i]));
  moved = m_comm.max(moved);
  if (!(moved <= haloReachLimit()))
    throw SimulationError(runawayMessage(m_clock.step() + 1, m_clock.time() + m_clock.dt(), moved));
}

double TimeStepper::haloReachLimit() const { return 0.5 * (m_config.skin * m_config.spacing - listSkin()); }

std::string TimeStepper::runawayMessage(long step, double time, double moved) const {
  return at(step, time) + ": fluid particle " + describeFastest(moved) + " moved " +
         std::to_string(moved / m_config.spacing) + " l0 in one step, more than the halo allows (" +
         std::to_string(haloReachLimit() / m_config.spacing) + " l0); reduce time.dt or time.courant, or raise particles.skin";
}

void TimeStepper::detectFreeSurface() {
  const auto &x = m_particles.position();
  const auto &kind = m_particles.kind();
  auto &n = m_particles.numberDensity();
  auto &surface = m_particles.surface();
  const std::size_t owned = m_particles.ownedCount();
  std::fill(surface.begin(), surface.end(), 0);
  for (std::size_t i = 0; i < owned; ++i) // fluid first: the walls mirror their states
    if (m_particles.isFluid(i)) {
      const SurfaceState s = classifyFluid(m_operators, m_surface, x, kind, m_neighbors.narrow(), i, m_config.tank_size);
      n[i] = s.number_density;
      surface[i] = s.surface;
    }
  m_halo.gather(surface);
  for (std::size_t i = 0; i < owned; ++i)
    if (kind[i] == ParticleKind::Wall) {
      const SurfaceState s = classifyWall(m_operators, x, kind, surface, m_neighbors.narrow(), m_neighbors.wide, i,
                                            m_config.tank_size);
      n[i] = s.number_density;
      surface[i] = wallSurfaceFlag(s, completesRows(m_config.mps.surface_condition));
    }
  m_halo.gather(surface);
}

PressureSolveReport TimeStepper::solvePressure() {
  const auto &x = m_particles.position();
  const auto &n = m_particles.numberDensity();
  const double n0 = m_operators.reference().n0_gradient;
  const MixedSource source{m_config.density, m_config.mps.gamma, m_config.densityTimeScale(), n0,
                           m_config.mps.density_compression_only};
  m_pressure.numberRows(m_particles, m_neighbors);
  m_halo.gather(m_particles.ppeRow());
  m_rhs.assign(m_particles.ownedCount(), 0.0);
  updateDummyGradient();
  updateSourceRate();
  setSurfacePressure();
  const bool complete_rows = completesRows(m_config.mps.surface_condition);
  const auto &p = m_particles.pressure();
  for (std::size_t i = 0; i < m_particles.ownedCount(); ++i) {
    if (!m_particles.solvesPressure(i) || m_particles.surface()[i]) continue;
    // the mixed source of eq. (8) (MixedSource) of the rate a = u^n / T + (u* - u^n) / dt
    // (a = f at walls and dummies), less the known share of eq. (6): dummies (the Neumann extrapolation), surface neighbours
    // (the Dirichlet pressure) and, with mps.surface_condition completed or half_layer, the
    // neighbours the row lacks beyond the free surface
    const double rate_divergence =
        m_config.mps.source_divergence == SourceDivergence::DensityRate
            ? m_operators.densityRateDivergence(x, m_source_rate, m_neighbors.narrow(), i)
            : m_operators.divergence(x, m_source_rate, m_neighbors.narrow(), i);
    m_rhs[i] = source(rate_divergence, n[i]) -
               m_operators.knownLaplacian(x, p, m_particles.kind(), m_particles.surface(), m_neighbors.wide, i,
                                          m_dummy_gradient[i], complete_rows);
  }
  const PressureSolveReport report = m_pressure.solve(m_particles, m_neighbors, m_rhs);
  if (m_config.mps.clamp_negative_pressure) {
    auto &pressure = m_particles.pressure();
    if (m_energy_budget)
      m_unclamped_pressure.assign(pressure.begin(), pressure.begin() + static_cast<long>(m_particles.ownedCount()));
    for (std::size_t i = 0; i < m_particles.ownedCount(); ++i) pressure[i] = std::max(0.0, pressure[i]);
  }
  m_halo.gather(m_particles.pressure());
  if (m_energy_budget && m_config.mps.clamp_negative_pressure) {
    m_unclamped_pressure.resize(m_particles.size());
    m_halo.gather(m_unclamped_pressure);
  }
  return report;
}

void TimeStepper::setSurfacePressure() {
  // the Dirichlet pressure of every surface particle, owned and ghost, before the solve
  // (mps.surface_condition; core/model_choices.hpp): 0, or the half layer's -rho f . n l0/2
  auto &p = m_particles.pressure();
  const auto &surface = m_particles.surface();
  if (m_config.mps.surface_condition != SurfaceCondition::HalfLayer) {
    for (std::size_t i = 0; i < m_particles.size(); ++i)
      if (surface[i]) p[i] = 0.0;
    return;
  }
  // with the half layer every wall particle flagged is dry (wallSurfaceFlag): 0, out of the rows
  const auto &x = m_particles.position();
  const auto &kind = m_particles.kind();
  for (std::size_t i = 0; i < m_particles.ownedCount(); ++i)
    if (surface[i])
      p[i] = m_particles.isFluid(i) ? halfLayerPressure(m_dummy_gradient[i],
                                                        surfaceNormal(m_operators, x, kind, m_neighbors.narrow(), i,
                                                                      m_config.tank_size),
                                                        m_config.spacing)
                                    : 0.0;
  m_halo.gather(p);
}

void TimeStepper::updateSourceRate() {
  // The velocity whose divergence eq. (8) removes, divided by the time it acts over:
  //  - fluid: u^n / T + (u* - u^n) / dt. The divergence that the last step left in u^n (the
  //    gamma share of eq. 8 that it did not project out) is divided by T: the dt that made it
  //    (mps.divergence_relaxation step), so a standing divergence proportional to dt gives the
  //    same pressure after a change of dt; or max(tau, dt) (time_scale), so that a step removes
  //    the share dt / T of it and the noise it holds is projected as often whatever dt is.
  //  - walls and dummies: the body force f at rest, the rate their particles would have if they
  //    were predicted like fluid (u* = dt f). The wall's Neumann condition dP/dn = rho u*.n / dt
  //    is imposed by the dummies' extrapolation P_d = P_i + rho f . r_id (knownLaplacian); with
  //    u = 0 at the wall the divergence would add the sink rho f . n a second time.
  const auto &x = m_particles.position();
  const auto &u = m_particles.velocity();
  const std::size_t owned = m_particles.ownedCount();
  const double old_divergence_time =
      oldDivergenceTime(m_config.mps.divergence_relaxation, m_clock.previousDt(), m_clock.dt(), m_config.densityTimeScale());
  m_source_rate.resize(m_particles.size());
  for (std::size_t i = 0; i < owned; ++i) {
    if (m_particles.isFluid(i))
      m_source_rate[i] =
          (1.0 / old_divergence_time) * m_start_velocity[i] + (1.0 / m_clock.dt()) * (u[i] - m_start_velocity[i]);
    else
      m_source_rate[i] = m_motion.bodyForce(m_kinematics, x[i], Vec3{});
  }
  m_halo.gather(m_source_rate);
}

void TimeStepper::updateDummyGradient() {
  const auto &x = m_particles.position();
  const auto &u = m_particles.velocity();
  m_dummy_gradient.assign(m_particles.ownedCount(), Vec3{});
  for (std::size_t i = 0; i < m_particles.ownedCount(); ++i)
    if (m_particles.solvesPressure(i))
      m_dummy_gradient[i] = m_config.density * m_motion.bodyForce(m_kinematics, x[i], u[i]);
}

void TimeStepper::correct() {
  if (m_energy_budget && m_config.mps.clamp_negative_pressure) keepUnclampedCorrection();
  auto &x = m_particles.position();
  auto &u = m_particles.velocity();
  const double dt = m_clock.dt(), rho = m_config.density;
  std::vector<Vec3> &gradient = m_pressure_gradient;
  gradient.assign(m_particles.ownedCount(), Vec3{});
  for (std::size_t i = 0; i < m_particles.ownedCount(); ++i)
    if (m_particles.isFluid(i))
      gradient[i] = m_operators.pressureGradient(x, m_particles.pressure(), m_particles.kind(), m_neighbors.narrow(), i,
                                                 m_dummy_gradient[i]);
  for (std::size_t i = 0; i < m_particles.ownedCount(); ++i) {
    if (!m_particles.isFluid(i)) continue;
    const Vec3 du = (-dt / rho) * gradient[i]; // u^{n+1} - u* from eq. (2) with eq. (5)
    u[i] += du;
    x[i] += dt * du;
  }
}

void TimeStepper::shiftParticles() {
  const std::size_t owned = m_particles.ownedCount();
  const bool shifting = m_shifting.coefficient > 0;
  if (!shifting && !m_energy_budget) return;
  m_shift.assign(owned, Vec3{}); // zero without shifting: the energy budget reads them
  m_shift_velocity_change.assign(owned, Vec3{});
  if (!shifting) return;
  auto &x = m_particles.position();
  auto &u = m_particles.velocity();
  m_halo.gather(x); // the ghosts at their corrected positions and velocities
  m_halo.gather(u);
  const auto &kind = m_particles.kind();
  for (std::size_t i = 0; i < owned; ++i) {
    if (!m_particles.isFluid(i)) continue;
    const bool surface = nearFreeSurface(kind, m_particles.surface(), m_neighbors.narrow(), i);
    const Vec3 normal = surface ? surfaceNormal(m_operators, x, kind, m_neighbors.narrow(), i, m_config.tank_size) : Vec3{};
    const Vec3 gradient = concentrationGradient(m_operators, x, kind, m_neighbors.narrow(), i, m_config.tank_size);
    m_shift[i] = shiftDisplacement(m_shifting, m_config.spacing, gradient, norm(u[i]), m_clock.dt(), surface, normal);
    m_shift_velocity_change[i] = shiftedVelocityChange(m_operators, x, u, kind, m_neighbors.narrow(), i, m_shift[i]);
  }
  for (std::size_t i = 0; i < owned; ++i) { // after every gradient: they read the unshifted positions
    x[i] += m_shift[i];
    u[i] += m_shift_velocity_change[i];
  }
}

double TimeStepper::enforceWalls() {
  auto &x = m_particles.position();
  auto &u = m_particles.velocity();
  double clamps = 0;
  if (m_energy_budget) { // the clamps' changes, for the budget
    m_clamp_velocity_change.assign(m_particles.ownedCount(), Vec3{});
    m_clamp_position_change.assign(m_particles.ownedCount(), Vec3{});
  }
  for (std::size_t i = 0; i < m_particles.ownedCount(); ++i) {
    if (!m_particles.isFluid(i)) continue;
    const Vec3 x_before = x[i], u_before = u[i];
    bool clamped = false;
    for (int d = 0; d < 3; ++d) {
      if (!resolvesAxis(m_config.dimensions, d)) continue; // a 2D run's y: no walls
      if (x[i][d] < 0.0) {
        x[i][d] = 0.0;
        u[i][d] = std::max(0.0, u[i][d]);
        clamped = true;
      } else if (x[i][d] > m_config.tank_size[d]) {
        x[i][d] = m_config.tank_size[d];
        u[i][d] = std::min(0.0, u[i][d]);
        clamped = true;
      }
    }
    clamps += clamped ? 1 : 0;
    if (clamped && m_energy_budget) {
      m_clamp_velocity_change[i] = u[i] - u_before;
      m_clamp_position_change[i] = x[i] - x_before;
    }
  }
  return clamps;
}

/// kg; per metre of breadth in 2D (rho l0^2), so the energies are too.
double TimeStepper::particleMass() const { return m_config.density * std::pow(m_config.spacing, m_config.dimensions); }

void TimeStepper::keepUnclampedCorrection() {
  // eq. (5) and eq. (2) with the pressure before the clamp: the clamp's share of the budget
  const auto &x = m_particles.position();
  m_unclamped_change.assign(m_particles.ownedCount(), Vec3{});
  for (std::size_t i = 0; i < m_particles.ownedCount(); ++i)
    if (m_particles.isFluid(i))
      m_unclamped_change[i] = (-m_clock.dt() / m_config.density) * m_operators.pressureGradient(x, m_unclamped_pressure,
                                                                                          m_particles.kind(),
                                                                                          m_neighbors.narrow(), i,
                                                                                          m_dummy_gradient[i]);
}

EnergyBudget TimeStepper::reduceEnergy() const {
  // solver/energy_budget.hpp. A part s of the step changes u by du_s and the kinetic energy by
  // m ubar . du_s, ubar = (u^n + u^{n+1}) / 2: the shares add up to the step's change exactly.
  // The potential energy changes by -m g_t . (x^{n+1} - x^n): gravity's work, booked to the body
  // force, but for the wall clamps' moves. The body force's du is what the others leave.
  const auto &x = m_particles.position();
  const auto &u = m_particles.velocity();
  const Vec3 &g = m_kinematics.gravity_tank;
  const bool viscous = m_viscous_change.size() >= m_particles.ownedCount() && m_config.viscosity > 0;
  const bool clamp_share = m_config.mps.clamp_negative_pressure && !m_unclamped_change.empty();
  std::vector<double> local(3 + kEnergyTermCount, 0.0); // kinetic, potential, clamp share, terms
  auto term = [&](EnergyTerm t) -> double & { return local[3 + static_cast<std::size_t>(t)]; };
  for (std::size_t i = 0; i < m_particles.ownedCount(); ++i) {
    if (!m_particles.isFluid(i)) continue;
    const Vec3 mean_velocity = 0.5 * (m_start_velocity[i] + u[i]);
    const Vec3 viscous_change = viscous ? m_viscous_change[i] : Vec3{};
    const Vec3 pressure_change = (-m_clock.dt() / m_config.density) * m_pressure_gradient[i];
    const Vec3 &collision_change = m_collision_change[i];
    const Vec3 &clamp_change = m_clamp_velocity_change[i];
    const Vec3 &shift_change = m_shift_velocity_change[i];
    const Vec3 &shift_move = m_shift[i];
    const Vec3 body_change = u[i] - m_start_velocity[i] - viscous_change - collision_change - pressure_change -
                             shift_change - clamp_change;
    local[0] += 0.5 * norm2(u[i]);
    local[1] -= dot(g, x[i]);
    if (clamp_share) local[2] += dot(mean_velocity, pressure_change - m_unclamped_change[i]);
    term(EnergyTerm::BodyForce) +=
        dot(mean_velocity, body_change) - dot(g, x[i] - m_start_position[i] - m_clamp_position_change[i] - shift_move);
    term(EnergyTerm::Viscosity) += dot(mean_velocity, viscous_change);
    term(EnergyTerm::Collisions) += dot(mean_velocity, collision_change);
    term(EnergyTerm::Pressure) += dot(mean_velocity, pressure_change);
    term(EnergyTerm::Shifting) += dot(mean_velocity, shift_change) - dot(g, shift_move);
    term(EnergyTerm::WallClamps) += dot(mean_velocity, clamp_change) - dot(g, m_clamp_position_change[i]);
  }
  const std::vector<double> global = m_comm.sum(local);
  const double m = particleMass();
  EnergyBudget e;
  e.kinetic = m * global[0];
  e.potential = m * global[1];
  e.pressure_clamp = m * global[2];
  for (std::size_t t = 0; t < kEnergyTermCount; ++t) e.change[t] = m * global[3 + t];
  return e;
}

std::string TimeStepper::describeFastest(double displacement) const {
  const auto &x = m_particles.position();
  std::vector<double> found{-1.0, -1e300, -1e300, -1e300, -1e300, -1e300, -1e300};
  for (std::size_t i = 0; i < m_particles.ownedCount(); ++i)
    if (m_particles.isFluid(i) && norm(x[i] - m_start_position[i]) == displacement) {
      const Vec3 &u = m_particles.velocity()[i];
      found = {static_cast<double>(m_particles.globalId()[i]), x[i].x, x[i].y, x[i].z, u.x, u.y, u.z};
      break;
    }
  found = m_comm.max(found);
  char text[200];
  std::snprintf(text, sizeof text, "%lld at (%.4f, %.4f, %.4f) m with velocity (%.3f, %.3f, %.3f) m/s",
                static_cast<long long>(found[0]), found[1], found[2], found[3], found[4], found[5], found[6]);
  return text;
}

StepFigures TimeStepper::reduceFigures(double wall_clamps, double floating_rows) const {
  const auto &x = m_particles.position();
  const auto &u = m_particles.velocity();
  const auto &n = m_particles.numberDensity();
  const double n0 = m_operators.reference().n0_gradient;
  // maxima over ranks: [max |u|, max displacement, -min ratio, max ratio, bad id]
  std::vector<double> local{0.0, 0.0, -1e300, 0.0, -1.0};
  // sums over ranks: [wall clamps, n*/n0 and count of fluid not on the surface, PPE rows pinned]
  std::vector<double> summed{wall_clamps, 0.0, 0.0, floating_rows};
  for (std::size_t i = 0; i < m_particles.ownedCount(); ++i) {
    if (!m_particles.isFluid(i)) continue;
    const double speed = norm(u[i]);
    const double moved = norm(x[i] - m_start_position[i]);
    if (!std::isfinite(speed) || !std::isfinite(moved)) {
      local[4] = std::max(local[4], static_cast<double>(m_particles.globalId()[i]));
      continue;
    }
    local[0] = std::max(local[0], speed);
    local[1] = std::max(local[1], moved);
    const double ratio = n[i] / n0;
    if (!m_particles.surface()[i]) {
      local[2] = std::max(local[2], -ratio);
      summed[1] += ratio;
      summed[2] += 1.0;
    }
    local[3] = std::max(local[3], ratio);
  }
  const std::vector<double> global = m_comm.max(local);
  const std::vector<double> sums = m_comm.sum(summed);
  const bool interior = sums[2] > 0; // fluid off the free surface on some rank
  StepFigures f;
  f.max_velocity = global[0];
  f.max_displacement = global[1];
  f.min_density_ratio = interior ? -global[2] : std::numeric_limits<double>::quiet_NaN(); // NaN: none
  f.max_density_ratio = global[3];
  f.bad_particle = global[4];
  f.wall_clamps = sums[0];
  f.mean_density_ratio = interior ? sums[1] / sums[2] : std::numeric_limits<double>::quiet_NaN();
  f.floating_rows = sums[3];
  f.collisions = static_cast<double>(m_collisions);
  if (m_energy_budget) f.energy = reduceEnergy();
  return f;
}

} // namespace mps
