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
  const std::int64_t rows = solver.numberRows(tank.particles);
  CHECK(rows == static_cast<std::int64_t>(tank.particles.countOwned(ParticleKind::Fluid) +
                                          tank.particles.countOwned(ParticleKind::Wall)));
  solver.assemble(tank.particles, tank.list.wide);
  PetscBool symmetric = PETSC_FALSE;
  REQUIRE(MatIsSymmetric(solver.matrix(), 1e-10, &symmetric) == 0);
  CHECK(symmetric == PETSC_TRUE);
  Vec diagonal;
  REQUIRE(MatCreateVecs(solver.matrix(), &diagonal, nullptr) == 0);
  REQUIRE(MatGetDiagonal(solver.matrix(), diagonal) == 0);
  PetscReal smallest = 0;
  REQUIRE(VecMin(diagonal, nullptr, &smallest) == 0);
  CHECK(smallest > 0);
  VecDestroy(&diagonal);
}

TEST_CASE("still water: the PPE gives hydrostatic pressure below the surface layer", "[ppe]") {
  StillTank tank;
  const Communicator comm(PETSC_COMM_WORLD);
  PressureSolver solver(comm, tank.ops);
  solver.numberRows(tank.particles);
  const double rho = 1000, g = 9.81, l0 = tank.config.spacing;
  const Vec3 hydrostatic{0, 0, -rho * g}; // rho f for gravity alone
  std::vector<double> rhs(tank.particles.ownedCount(), 0.0);
  for (std::size_t i = 0; i < rhs.size(); ++i)
    if (tank.particles.solvesPressure(i) && !tank.particles.surface()[i])
      rhs[i] = -tank.ops.dummyLaplacian(tank.particles.position(), tank.particles.kind(), tank.list.wide, i, hydrostatic);
  solver.solve(tank.particles, tank.list.wide, rhs);
  // P = 0 is imposed on the top layer, l0/2 below the water line. The MPS Laplacian (re = 4.01 l0)
  // is truncated below that layer, so the discrete solution departs from the linear profile there
  // by a fraction of one particle's head: the check is |P - rho g (z_top - z)| < rho g l0.
  const double top = 0.1 - 0.5 * l0;
  double worst = 0;
  for (std::size_t i = 0; i < tank.particles.ownedCount(); ++i) {
    const Vec3 &x = tank.particles.position()[i];
    if (!tank.particles.isFluid(i)) continue;
    worst = std::max(worst, std::abs(tank.particles.pressure()[i] - rho * g * (top - x.z)) / (rho * g * l0));
  }
  INFO("largest deviation from rho g (z_top - z), in units of rho g l0: " << worst);
  CHECK(worst < 1.0);
}
