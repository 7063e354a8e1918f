// The PPE matrix (eq. 8 with eq. 6) on one rank: symmetric, positive diagonal, and with the
// dummies' hydrostatic share on the right-hand side it gives hydrostatic pressure in still water.
#include "lattice_fixture.hpp"
#include "mps/free_surface.hpp"
#include "mps/mps_operators.hpp"
#include "ppe/pressure_solver.hpp"

#include <catch2/catch.hpp>

using namespace mps;

namespace {
/// The small tank at the paper's Laplacian radius (the wall 5 layers deep).
CaseConfig paperRadiusTank() {
  CaseConfig c = test::smallTank(0.01, 0.1);
  c.mps.re_laplacian = 4.01;
  return c;
}

struct StillTank {
  CaseConfig config = paperRadiusTank();
  ParticleSet particles = test::tankParticles(config);
  MpsOperators ops{config.spacing, 2.1 * config.spacing, 4.01 * config.spacing};
  NeighborList list;

  /// `complete_rows`: the flags of mps.surface_condition completed or half_layer (wallSurfaceFlag)
  explicit StillTank(bool complete_rows = false) {
    buildNeighborList(particles.position(), particles.ownedCount(), 4.01 * config.spacing, 2.1 * config.spacing,
                      nullptr, list);
    test::classifyAll(particles, ops, list, config.tank_size, complete_rows);
  }
};

/// The PPE's right-hand side of still water at rest: the known share of eq. (6) alone
/// (MpsOperators::knownLaplacian) for the quasi-static gradient `hydrostatic`, no source.
std::vector<double> knownShareRhs(const StillTank &tank, const Vec3 &hydrostatic, bool complete_rows) {
  std::vector<double> rhs(tank.particles.ownedCount(), 0.0);
  for (std::size_t i = 0; i < rhs.size(); ++i)
    if (tank.particles.solvesPressure(i) && !tank.particles.surface()[i])
      rhs[i] = -tank.ops.knownLaplacian(tank.particles.position(), tank.particles.pressure(), tank.particles.kind(),
                                        tank.particles.surface(), tank.list.wide, i, hydrostatic, complete_rows);
  return rhs;
}
/// Adds a 2 x 2 x 2 clump of fluid particles with its lowest corner at `corner`, rebuilds the
/// lists and the free surface, and flags the clump interior. Returns the clump's first index.
std::size_t addInteriorClump(StillTank &tank, const Vec3 &corner) {
  const double l0 = tank.config.spacing;
  const std::size_t first = tank.particles.ownedCount();
  GlobalId id = static_cast<GlobalId>(first);
  for (int k = 0; k < 2; ++k)
    for (int j = 0; j < 2; ++j)
      for (int i = 0; i < 2; ++i)
        tank.particles.addOwned(corner + Vec3{i * l0, j * l0, k * l0}, ParticleKind::Fluid, id++);
  buildNeighborList(tank.particles.position(), tank.particles.ownedCount(), 4.01 * l0, 2.1 * l0, nullptr, tank.list);
  test::classifyAll(tank.particles, tank.ops, tank.list, tank.config.tank_size);
  for (std::size_t c = first; c < tank.particles.ownedCount(); ++c) tank.particles.surface()[c] = 0;
  return first;
}

/// The solver's matrix is symmetric (hypre's format has no symmetry check: through AIJ).
bool isSymmetric(const PressureSolver &solver) {
  Mat aij;
  REQUIRE(MatConvert(solver.matrix(), MATAIJ, MAT_INITIAL_MATRIX, &aij) == 0);
  PetscBool symmetric = PETSC_FALSE;
  REQUIRE(MatIsSymmetric(aij, 1e-10, &symmetric) == 0);
  MatDestroy(&aij);
  return symmetric == PETSC_TRUE;
}
} // namespace

TEST_CASE("the PPE matrix is symmetric with a positive diagonal", "[ppe]") {
  StillTank tank;
  const Communicator comm(PETSC_COMM_WORLD);
  PressureSolver solver(comm, tank.ops);
  const std::int64_t rows = solver.numberRows(tank.particles, tank.list);
  CHECK(rows == static_cast<std::int64_t>(tank.particles.countOwned(ParticleKind::Fluid) +
                                          tank.particles.countOwned(ParticleKind::Wall)));
  solver.assemble(tank.particles, tank.list);
  CHECK(isSymmetric(solver));
  Mat aij;
  REQUIRE(MatConvert(solver.matrix(), MATAIJ, MAT_INITIAL_MATRIX, &aij) == 0);
  Vec diagonal;
  REQUIRE(MatCreateVecs(aij, &diagonal, nullptr) == 0);
  REQUIRE(MatGetDiagonal(aij, diagonal) == 0);
  PetscReal smallest = 0;
  REQUIRE(VecMin(diagonal, nullptr, &smallest) == 0);
  CHECK(smallest > 0);
  VecDestroy(&diagonal);
  MatDestroy(&aij);
}

TEST_CASE("still water: the PPE gives hydrostatic pressure below the surface layer", "[ppe]") {
  StillTank tank;
  const Communicator comm(PETSC_COMM_WORLD);
  PressureSolver solver(comm, tank.ops);
  solver.numberRows(tank.particles, tank.list);
  const double rho = 1000, g = 9.81, l0 = tank.config.spacing;
  const Vec3 hydrostatic{0, 0, -rho * g}; // rho f for gravity alone
  const std::vector<double> rhs = knownShareRhs(tank, hydrostatic, false);
  solver.solve(tank.particles, tank.list, rhs);
  // P = 0 is imposed on the top layer, l0/2 below the water line d. The MPS Laplacian
  // (re = 4.01 l0) is truncated below that layer, which shifts the whole profile by a fraction
  // of one particle's head (+0.3 to +0.6 rho g l0 here, as if the water line were that much higher); the
  // slope, rho g, is exact. Checks: |P - rho g (d - z)| < 0.7 rho g l0 below the surface layer, and
  // the offset the same within 0.15 rho g l0 over the lower half of the water (measured: 0.62; 0.37-0.45).
  const double depth = 0.1;
  double worst = 0, low_min = 1e300, low_max = -1e300;
  for (std::size_t i = 0; i < tank.particles.ownedCount(); ++i) {
    const Vec3 &x = tank.particles.position()[i];
    if (!tank.particles.isFluid(i) || tank.particles.surface()[i]) continue;
    const double offset = (tank.particles.pressure()[i] - rho * g * (depth - x.z)) / (rho * g * l0);
    worst = std::max(worst, std::abs(offset));
    if (x.z < 0.5 * depth) low_min = std::min(low_min, offset), low_max = std::max(low_max, offset);
  }
  INFO("largest deviation from rho g (d - z), in units of rho g l0: " << worst << "; lower half: " << low_min
                                                                       << " to " << low_max);
  CHECK(worst < 0.7);
  CHECK(low_max - low_min < 0.15);
}

TEST_CASE("a cluster of interior rows that reaches no surface particle is held at P = 0", "[ppe]") {
  // still water, and a 2 x 2 x 2 clump of fluid particles flagged interior 0.5 m above it, out
  // of everything's reach: its rows couple only to one another with a diagonal equal to the sum
  // of their couplings, a singular block (P fixed up to a constant) whose right-hand side here
  // does not sum to zero, so that CG could not converge on it
  StillTank tank;
  const double l0 = tank.config.spacing, rho = 1000, g = 9.81;
  const std::size_t water = addInteriorClump(tank, {0.2, 0.1, 0.8});

  const Communicator comm(PETSC_COMM_WORLD);
  PressureSolver solver(comm, tank.ops);
  solver.numberRows(tank.particles, tank.list);
  std::vector<double> rhs = knownShareRhs(tank, {0, 0, -rho * g}, false);
  for (std::size_t c = water; c < rhs.size(); ++c) rhs[c] = 1e5 * static_cast<double>(c - water + 1);
  const PressureSolveReport report = solver.solve(tank.particles, tank.list, rhs);
  CHECK(report.floating_rows == 8);
  for (std::size_t c = water; c < tank.particles.ownedCount(); ++c) CHECK(tank.particles.pressure()[c] == 0.0);

  // the water's solution is the one without the clump
  StillTank alone;
  PressureSolver alone_solver(comm, alone.ops);
  alone_solver.numberRows(alone.particles, alone.list);
  const PressureSolveReport alone_report =
      alone_solver.solve(alone.particles, alone.list, knownShareRhs(alone, {0, 0, -rho * g}, false));
  CHECK(alone_report.floating_rows == 0);
  double largest = 0;
  for (std::size_t i = 0; i < water; ++i)
    largest = std::max(largest, std::abs(tank.particles.pressure()[i] - alone.particles.pressure()[i]));
  INFO("largest difference from the water alone: " << largest << " Pa");
  CHECK(largest < 1e-6 * rho * g * l0);
}

namespace {
/// Still water's PPE with no source: the right-hand side is the known share of eq. (6) alone
/// (MpsOperators::knownLaplacian), so that the solution shows where the boundary conditions put
/// the pressure. Returns the largest |P - rho g (d - z)| over the fluid particles below the
/// surface layer, in units of rho g l0, and where it is; `interior` the same over those farther
/// than the Laplacian's reach from the side walls.
struct HydrostaticError {
  double worst = 0, interior = 0;
  Vec3 where, interior_where;
  double wall = 0; ///< the same over the wall particles that are PPE unknowns (wet, not flagged)
  std::size_t walls = 0;
};
HydrostaticError hydrostaticError(StillTank &tank, bool complete_rows) {
  const Communicator comm(PETSC_COMM_WORLD);
  PressureSolver solver(comm, tank.ops);
  solver.setCompleteRows(complete_rows);
  solver.numberRows(tank.particles, tank.list);
  const double rho = 1000, g = 9.81, l0 = tank.config.spacing, depth = 0.1;
  const Vec3 hydrostatic{0, 0, -rho * g};
  const std::vector<double> rhs = knownShareRhs(tank, hydrostatic, complete_rows);
  solver.solve(tank.particles, tank.list, rhs);
  HydrostaticError e;
  const double reach = 4.01 * l0;
  const Vec3 &size = tank.config.tank_size;
  for (std::size_t i = 0; i < tank.particles.ownedCount(); ++i) {
    if (!tank.particles.solvesPressure(i) || tank.particles.surface()[i]) continue;
    const Vec3 &x = tank.particles.position()[i];
    const double error = std::abs(tank.particles.pressure()[i] - rho * g * (depth - x.z)) / (rho * g * l0);
    if (!tank.particles.isFluid(i)) {
      e.wall = std::max(e.wall, error), ++e.walls;
      continue;
    }
    if (error > e.worst) e.worst = error, e.where = x;
    if (x.x > reach && x.x < size.x - reach && x.y > reach && x.y < size.y - reach && error > e.interior) e.interior = error, e.interior_where = x;
  }
  return e;
}

/// Gives every surface particle the half layer's Dirichlet pressure, as TimeStepper does:
/// fluid from its own normal; flagged wall particles are dry (completed rows) and read 0.
void setHalfLayerPressure(StillTank &tank, const Vec3 &hydrostatic) {
  auto &p = tank.particles.pressure();
  const auto &x = tank.particles.position();
  const auto &kind = tank.particles.kind();
  const auto &surface = tank.particles.surface();
  for (std::size_t i = 0; i < tank.particles.ownedCount(); ++i)
    if (surface[i])
      p[i] = kind[i] == ParticleKind::Fluid
                 ? halfLayerPressure(hydrostatic, surfaceNormal(tank.ops, x, kind, tank.list.narrow(), i,
                                                                tank.config.tank_size),
                                     tank.config.spacing)
                 : 0.0;
}
} // namespace

TEST_CASE("a cluster that reaches the water through weak couplings only is held at P = 0, the matrix symmetric",
          "[ppe]") {
  // still water, and a 2 x 2 x 2 clump flagged interior straight above the surface layer's
  // particle s nearest the middle of the tank (away from the dry walls), 4.005 l0 from it
  // (re = 4.01 l0): its one coupling to the water, W(4.005 l0) = 0.00125, is 4e-4 of its
  // couplings at l0 inside the clump (3.01). Its right-hand side then set the clump's pressure to
  // about 1/0.00125 times what it needs (-36 kPa at 4.0 l0 here). With s a surface particle the clump
  // was anchored by it; with s flagged interior it was reached through it. Either way it is held
  // at P = 0 now, and s's coupling to it moves to s's diagonal.
  for (const bool s_is_surface : {true, false}) {
    StillTank tank;
    const double l0 = tank.config.spacing, rho = 1000, g = 9.81;
    const std::size_t water = tank.particles.ownedCount();
    const Vec3 middle{0.5 * tank.config.tank_size.x, 0.5 * tank.config.tank_size.y, 0.1};
    std::size_t s = 0;
    for (std::size_t i = 0; i < water; ++i)
      if (tank.particles.isFluid(i) && norm(tank.particles.position()[i] - middle) < norm(tank.particles.position()[s] - middle))
        s = i;
    addInteriorClump(tank, tank.particles.position()[s] + Vec3{0, 0, 4.005 * l0});
    tank.particles.surface()[s] = s_is_surface ? 1 : 0;

    const Communicator comm(PETSC_COMM_WORLD);
    PressureSolver solver(comm, tank.ops);
    solver.numberRows(tank.particles, tank.list);
    std::vector<double> rhs = knownShareRhs(tank, {0, 0, -rho * g}, false);
    for (std::size_t c = water; c < rhs.size(); ++c) rhs[c] = 1e3 * static_cast<double>(c - water + 1);
    const PressureSolveReport report = solver.solve(tank.particles, tank.list, rhs);
    INFO("s a surface particle: " << s_is_surface);
    CHECK(report.floating_rows == 8);
    for (std::size_t c = water; c < tank.particles.ownedCount(); ++c) CHECK(tank.particles.pressure()[c] == 0.0);
    CHECK(isSymmetric(solver));
  }
}

TEST_CASE("the mixed source of eq. 8, and its density term on compression only", "[ppe]") {
  const double rho = 1000, gamma = 0.01, tau = 1e-3, n0 = 20.0;
  const MixedSource both{rho, gamma, tau, n0, false}, compression{rho, gamma, tau, n0, true};
  // (1 - gamma) rho div a - gamma rho / tau^2 (n - n0) / n0
  CHECK(both(2.0, n0) == Approx(0.99 * 1000 * 2.0));
  CHECK(both(0.0, 1.01 * n0) == Approx(-0.01 * 1000 / 1e-6 * 0.01));
  CHECK(both(0.0, 0.97 * n0) == Approx(0.01 * 1000 / 1e-6 * 0.03));
  CHECK(compression(0.0, 1.01 * n0) == Approx(both(0.0, 1.01 * n0)));
  CHECK(compression(0.0, 0.97 * n0) == 0.0); // a deficit is no source
  CHECK(compression(3.0, 0.97 * n0) == Approx(both(3.0, n0)));
}

namespace {
/// The largest |source| of eq. 8 over a run of steps of a particle's scalar model of still water
/// with a standing density excess e: the source s = MixedSource(d / T, n) is what the pressure
/// adds to hydrostatics, and the correction leaves the divergence d - dt s / rho. It starts from
/// the steady state at the first dt (s = 0).
double largestStillWaterSource(DivergenceRelaxation relaxation, const std::vector<double> &steps, double tau) {
  const double rho = 1000, gamma = 0.01, n0 = 20.0, n = 1.002 * n0, e = (n - n0) / n0;
  const MixedSource source{rho, gamma, tau, n0, false};
  double previous = steps[0];
  double d = gamma * e * oldDivergenceTime(relaxation, previous, previous, tau) / ((1 - gamma) * tau * tau);
  double largest = 0.0;
  for (double dt : steps) {
    const double s = source(d / oldDivergenceTime(relaxation, previous, dt, tau), n);
    largest = std::max(largest, std::abs(s));
    d -= dt * s / rho;
    previous = dt;
  }
  return largest / (rho * gamma * e / (tau * tau)); // in units of the density term
}
} // namespace

TEST_CASE("the divergence left in u^n leaves eq. 8 over one step or over tau; over tau still water stays "
          "hydrostatic through any change of dt up to tau", "[ppe]") {
  const double tau = 2e-3;
  CHECK(oldDivergenceTime(DivergenceRelaxation::Step, 1.4e-3, 5e-4, tau) == 1.4e-3);
  CHECK(oldDivergenceTime(DivergenceRelaxation::TimeScale, 1.4e-3, 5e-4, tau) == tau);
  CHECK(oldDivergenceTime(DivergenceRelaxation::TimeScale, 1.4e-3, 3e-3, tau) == 3e-3); // never more than all of it
  const std::vector<double> steps{2e-3, 2e-3, 1.4e-3, 5e-4, 5e-4, 1e-3, 2e-3};
  const double over_tau = largestStillWaterSource(DivergenceRelaxation::TimeScale, steps, tau);
  // one step: the first step after a change is right (T = the dt that left the divergence), the
  // second is off by the density term times (dt_before / dt_after - 1): 3 at 2e-3 -> 5e-4
  const double one_step = largestStillWaterSource(DivergenceRelaxation::Step, {2e-3, 2e-3, 5e-4, 5e-4}, tau);
  const double first_only = largestStillWaterSource(DivergenceRelaxation::Step, {2e-3, 2e-3, 5e-4}, tau);
  INFO("largest |source| in units of the density term: over tau " << over_tau << ", one step " << one_step
                                                                   << ", one step, the first step after a change " << first_only);
  CHECK(over_tau < 1e-9);
  CHECK(first_only < 1e-9);
  CHECK(one_step == Approx(3.0).epsilon(0.05));
  // the other side: a perturbation of u^n's divergence is removed at the rate (1 - gamma) / T, all
  // of it in a step with Step, the share dt / tau with TimeScale (as much per second for any dt)
  const double rho = 1000, gamma = 0.01, n0 = 20.0, dt = 5e-4;
  const MixedSource source{rho, gamma, tau, n0, false};
  CHECK(dt * source(1.0 / oldDivergenceTime(DivergenceRelaxation::Step, dt, dt, tau), n0) / rho == Approx(1 - gamma));
  CHECK(dt * source(1.0 / oldDivergenceTime(DivergenceRelaxation::TimeScale, dt, dt, tau), n0) / rho ==
        Approx((1 - gamma) * dt / tau));
}

TEST_CASE("half layer: a surface particle carries the head of the half spacing above it", "[ppe]") {
  const Vec3 hydrostatic{0, 0, -1000 * 9.81};
  const double l0 = 0.02;
  CHECK(halfLayerPressure(hydrostatic, Vec3{0, 0, 1}, l0) == Approx(1000 * 9.81 * 0.01));
  CHECK(halfLayerPressure(hydrostatic, Vec3{0.6, 0, 0.8}, l0) == Approx(0.8 * 1000 * 9.81 * 0.01));
  CHECK(halfLayerPressure(hydrostatic, Vec3{1, 0, 0}, l0) == 0.0);  // a vertical face: no head
  CHECK(halfLayerPressure(hydrostatic, Vec3{0, 0, -1}, l0) == 0.0); // under a sheet: no suction
}

TEST_CASE("still water: completed rows and the half layer make the PPE exact for hydrostatics", "[ppe]") {
  // the paper's condition (P = 0 on the surface layer, rows truncated beyond it) is off by a
  // fraction of rho g l0 (the test above); completing the rows puts the water line at the
  // surface particles' centres (P = rho g (d - l0/2 - z): off by half a head, everywhere), the
  // half layer puts it at d
  const double rho = 1000, g = 9.81;
  const Vec3 hydrostatic{0, 0, -rho * g};
  StillTank truncated;
  const HydrostaticError paper = hydrostaticError(truncated, false);
  StillTank completed(true);
  const HydrostaticError centres = hydrostaticError(completed, true);
  StillTank half_layer(true);
  setHalfLayerPressure(half_layer, hydrostatic);
  const HydrostaticError water_line = hydrostaticError(half_layer, true);
  INFO("largest |P - rho g (d - z)| / (rho g l0), away from the side walls and anywhere: truncated rows "
       << paper.interior << ", " << paper.worst << "; completed " << centres.interior << ", " << centres.worst
       << "; half layer " << water_line.interior << ", " << water_line.worst << " at (" << water_line.where.x << ", "
       << water_line.where.y << ", " << water_line.where.z << "); away from the walls at z = " << water_line.interior_where.z);
  CHECK(paper.interior > 0.3);
  CHECK(centres.interior == Approx(0.5).margin(0.02));
  // measured: 6e-7 rho g l0 (the solver's tolerance). Before the wall particles at the water line
  // were completed (wallSurfaceFlag) they held their image's half-layer pressure as a Dirichlet
  // value: 0.034 away from the side walls, 0.11 in a vertical edge of the tank
  CHECK(water_line.interior < 1e-4);
  CHECK(water_line.worst < 1e-4);
  // the wall takes part in the solve: its wet particles (PPE unknowns) carry the hydrostatic
  // wall pressure too, which the sensor-like probes read (issue 12)
  INFO("wall unknowns " << water_line.walls << ", largest |P - rho g (d - z)| / (rho g l0) among them "
                        << water_line.wall << "; with truncated rows " << paper.wall);
  CHECK(water_line.walls > 100);
  CHECK(water_line.wall < 1e-4);
}

TEST_CASE("BoomerAMG built on the narrow stencil solves the same wide system", "[ppe]") {
  // -ppe_amg_stencil narrow changes the preconditioner only: the pressures agree to the solver's
  // tolerance with those of AMG on the matrix itself
  StillTank tank;
  const Communicator comm(PETSC_COMM_WORLD);
  const Vec3 hydrostatic{0, 0, -1000 * 9.81};
  const std::vector<double> rhs = knownShareRhs(tank, hydrostatic, false);
  auto solveWith = [&](const char *stencil) {
    REQUIRE(PetscOptionsSetValue(nullptr, "-ppe_amg_stencil", stencil) == 0);
    REQUIRE(PetscOptionsSetValue(nullptr, "-ppe_ksp_rtol", "1e-10") == 0);
    PressureSolver solver(comm, tank.ops);
    solver.numberRows(tank.particles, tank.list);
    const PressureSolveReport report = solver.solve(tank.particles, tank.list, rhs);
    REQUIRE(PetscOptionsClearValue(nullptr, "-ppe_amg_stencil") == 0);
    REQUIRE(PetscOptionsClearValue(nullptr, "-ppe_ksp_rtol") == 0);
    std::vector<double> p = tank.particles.pressure();
    std::fill(tank.particles.pressure().begin(), tank.particles.pressure().end(), 0.0); // same initial guess
    return std::make_pair(p, report.iterations);
  };
  const auto [wide, wide_iterations] = solveWith("wide");
  const auto [narrow, narrow_iterations] = solveWith("narrow");
  double largest = 0, difference = 0;
  for (std::size_t i = 0; i < wide.size(); ++i) {
    largest = std::max(largest, std::abs(wide[i]));
    difference = std::max(difference, std::abs(wide[i] - narrow[i]));
  }
  INFO("iterations: wide " << wide_iterations << ", narrow " << narrow_iterations << "; largest |P| " << largest
                           << " Pa, largest difference " << difference << " Pa");
  CHECK(largest > 100);                // the test solves something
  CHECK(difference < 1e-6 * largest);  // one solution
  CHECK(narrow_iterations > wide_iterations); // a different preconditioner really ran
}
