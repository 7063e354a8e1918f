// Particle shifting (mps/particle_shifting.hpp, Lind et al. 2012) on a still block of water in a
// tank with walls: a uniform lattice stays in place, a displaced particle is pushed back, no
// free-surface particle moves along its normal, and the velocity is carried along exactly for a
// linear field.
#include "lattice_fixture.hpp"
#include "mps/free_surface.hpp"
#include "mps/mps_operators.hpp"
#include "mps/particle_shifting.hpp"

#include <catch2/catch.hpp>

using namespace mps;

namespace {
/// 0.1 m of still water in a 0.4 x 0.2 x 0.3 m tank at l0 = 0.01 m, classified as in a step.
struct ShiftedBlock {
  CaseConfig config = test::smallTank(0.01, 0.1);
  ParticleSet particles = test::tankParticles(config);
  double l0 = config.spacing;
  MpsOperators ops{l0, 2.1 * l0, 4.01 * l0};
  NeighborList list;
  ShiftingModel model{2.0, 0.1 * l0};
  double speed = 1.0, dt = 1e-3; // m/s, s: the shift's scale A l0 |u| dt = 2e-5 m^2

  void classify() {
    buildNeighborList(particles.position(), particles.ownedCount(), 4.01 * l0, 2.1 * l0, nullptr, list);
    test::classifyAll(particles, ops, list, config.tank_size);
  }
  Vec3 shift(std::size_t i) const {
    const auto &x = particles.position();
    const bool surface = nearFreeSurface(particles.kind(), particles.surface(), list.narrow(), i);
    const Vec3 normal = surface ? surfaceNormal(ops, x, particles.kind(), list.narrow(), i, config.tank_size) : Vec3{};
    const Vec3 gradient = concentrationGradient(ops, x, particles.kind(), list.narrow(), i, config.tank_size);
    return shiftDisplacement(model, l0, gradient, speed, dt, surface, normal);
  }
  /// The fluid particle nearest to p.
  std::size_t nearest(const Vec3 &p) const {
    std::size_t best = 0;
    double d = 1e300;
    for (std::size_t i = 0; i < particles.ownedCount(); ++i)
      if (particles.isFluid(i) && norm(particles.position()[i] - p) < d) d = norm(particles.position()[i] - p), best = i;
    return best;
  }
};
} // namespace

TEST_CASE("shifting leaves the uniform lattice in place below the surface layers, walls and corners included",
          "[shifting]") {
  ShiftedBlock block;
  block.classify();
  const double deep = 0.1 - 2.5 * block.l0; // 2 l0 and more below the top layer: full support
  std::size_t checked = 0;
  double largest = 0.0;
  for (std::size_t i = 0; i < block.particles.ownedCount(); ++i) {
    if (!block.particles.isFluid(i) || block.particles.position()[i].z > deep) continue;
    largest = std::max(largest, norm(block.shift(i)));
    ++checked;
  }
  CHECK(checked == 40u * 20u * 8u);
  CHECK(largest < 1e-15);
}

TEST_CASE("a displaced particle is shifted back towards its lattice site", "[shifting]") {
  ShiftedBlock block;
  const std::size_t i = block.nearest({0.205, 0.105, 0.045});
  const Vec3 displacement{0.2 * block.l0, 0.1 * block.l0, -0.15 * block.l0};
  block.particles.position()[i] += displacement;
  block.classify();
  const Vec3 shift = block.shift(i);
  INFO("shift " << shift.x << ", " << shift.y << ", " << shift.z);
  CHECK(dot(shift, displacement) < -0.5 * norm(shift) * norm(displacement)); // back, within 60 degrees
  CHECK(norm(shift) < 0.1 * block.l0 + 1e-15);
}

TEST_CASE("a free-surface particle is shifted along the surface only", "[shifting]") {
  ShiftedBlock block;
  const double top = 0.1 - 0.5 * block.l0;
  const std::size_t i = block.nearest({0.205, 0.105, top});
  block.particles.position()[i].x += 0.3 * block.l0; // crowds its neighbour on the +x side
  block.classify();
  REQUIRE(block.particles.surface()[i]);
  const auto &x = block.particles.position();
  const Vec3 normal = surfaceNormal(block.ops, x, block.particles.kind(), block.list.narrow(), i, block.config.tank_size);
  const Vec3 gradient = concentrationGradient(block.ops, x, block.particles.kind(), block.list.narrow(), i,
                                              block.config.tank_size);
  const Vec3 shift = block.shift(i);
  INFO("normal " << normal.x << ", " << normal.y << ", " << normal.z << "; shift " << shift.x << ", " << shift.z);
  CHECK(std::abs(dot(gradient, normal)) > 0.1 * norm(gradient)); // the unconstrained shift would cross the surface
  CHECK(std::abs(dot(shift, normal)) < 1e-12 * norm(shift));
  CHECK(shift.x < 0.0); // back, away from the crowded side
}

TEST_CASE("the layer under the surface is not pushed up into it", "[shifting]") {
  ShiftedBlock block;
  block.classify();
  const double under = 0.1 - 1.5 * block.l0;
  const std::size_t i = block.nearest({0.205, 0.105, under});
  REQUIRE_FALSE(block.particles.surface()[i]);
  const Vec3 gradient = concentrationGradient(block.ops, block.particles.position(), block.particles.kind(),
                                              block.list.narrow(), i, block.config.tank_size);
  INFO("grad C " << gradient.x << ", " << gradient.y << ", " << gradient.z);
  CHECK(gradient.z < -0.1); // 1/m: no particles above the surface, so C seems to fall upwards
  CHECK(nearFreeSurface(block.particles.kind(), block.particles.surface(), block.list.narrow(), i));
  CHECK(std::abs(block.shift(i).z) < 1e-15); // ... but the shift does not lift it
}

TEST_CASE("the shift carries a linear velocity field along exactly in the interior", "[shifting]") {
  ShiftedBlock block;
  block.classify();
  const Mat3 g{{0.3, -0.1, 0.2, 0.05, -0.4, 0.1, 0.2, 0.0, 0.1}}; // du_a/dx_b, 1/s
  std::vector<Vec3> u(block.particles.size());
  for (std::size_t j = 0; j < u.size(); ++j) u[j] = block.particles.isFluid(j) ? g * block.particles.position()[j] : Vec3{};
  const std::size_t i = block.nearest({0.205, 0.105, 0.045});
  const Vec3 shift{0.03 * block.l0, -0.02 * block.l0, 0.05 * block.l0};
  const Vec3 change = shiftedVelocityChange(block.ops, block.particles.position(), u, block.particles.kind(),
                                            block.list.narrow(), i, shift);
  const Vec3 expected = g * shift;
  CHECK(norm(change - expected) < 1e-12 * norm(expected));
}
