// The PPE matrix (eq. 8 with eq. 6) on one rank: symmetric, positive diagonal, and with the
// dummies' hydrostatic share on the right-hand side it gives hydrostatic pressure in still water.
#include "lattice_fixture.hpp"
#include "mps/free_surface.hpp"
#include "mps/mps_operators.hpp"
#include "ppe/pressure_solver.hpp"

#include <catch2/catch.hpp>

using namespace mps;

namespace {
struct StillTank {
  CaseConfig config = test::smallTank(0.01, 0.1);
  ParticleSet particles = test::tankParticles(config);
  MpsOperators ops{config.spacing, 2.1 * config.spacing, 4.01 * config.spacing};
  NeighborList list;

  StillTank() {
    buildNeighborList(particles.position(), particles.ownedCount(), 4.01 * config.spacing, 2.1 * config.spacing,
                      nullptr, list);
    test::classifyAll(particles, ops, list, config.tank_size);
  }
};
} // namespace

TEST_CASE("the PPE matrix is symmetric with a positive diagonal", "[ppe]") {
  StillTank tank;
  const Communicator comm(PETSC_COMM_WORLD);
  PressureSolver solver(comm, tank.ops);
  const std::int64_t rows = solver.numberRows(tank.particles, tank.list);
  CHECK(rows == static_cast<std::int64_t>(tank.particles.countOwned(ParticleKind::Fluid) +
                                          tank.particles.countOwned(ParticleKind::Wall)));
  solver.assemble(tank.particles, tank.list);
  Mat aij; // the solver assembles hypre's format, which has no symmetry check
  REQUIRE(MatConvert(solver.matrix(), MATAIJ, MAT_INITIAL_MATRIX, &aij) == 0);
  PetscBool symmetric = PETSC_FALSE;
  REQUIRE(MatIsSymmetric(aij, 1e-10, &symmetric) == 0);
  CHECK(symmetric == PETSC_TRUE);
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
  std::vector<double> rhs(tank.particles.ownedCount(), 0.0);
  for (std::size_t i = 0; i < rhs.size(); ++i)
    if (tank.particles.solvesPressure(i) && !tank.particles.surface()[i])
      rhs[i] = -tank.ops.dummyLaplacian(tank.particles.position(), tank.particles.kind(), tank.list.wide, i, hydrostatic);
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

TEST_CASE("BoomerAMG built on the narrow stencil solves the same wide system", "[ppe]") {
  // -ppe_amg_stencil narrow changes the preconditioner only: the pressures agree to the solver's
  // tolerance with those of AMG on the matrix itself
  StillTank tank;
  const Communicator comm(PETSC_COMM_WORLD);
  const Vec3 hydrostatic{0, 0, -1000 * 9.81};
  std::vector<double> rhs(tank.particles.ownedCount(), 0.0);
  for (std::size_t i = 0; i < rhs.size(); ++i)
    if (tank.particles.solvesPressure(i) && !tank.particles.surface()[i])
      rhs[i] = -tank.ops.dummyLaplacian(tank.particles.position(), tank.particles.kind(), tank.list.wide, i, hydrostatic);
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
