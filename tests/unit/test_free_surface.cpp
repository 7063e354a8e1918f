// Free-surface detection (eqs. 9-11) on a still block of water in a tank with walls.
#include "lattice_fixture.hpp"
#include "mps/free_surface.hpp"
#include "mps/mps_operators.hpp"

#include <catch2/catch.hpp>

using namespace mps;

namespace {
/// 0.1 m of still water in a 0.4 x 0.2 x 0.3 m tank at l0 = 0.01 m, classified as in a step.
struct StillBlock {
  CaseConfig config = test::smallTank(0.01, 0.1);
  ParticleSet particles = test::tankParticles(config);
  StillBlock() {
    const double l0 = config.spacing;
    const MpsOperators ops(l0, 2.1 * l0, 4.01 * l0);
    NeighborList list;
    buildNeighborList(particles.position(), particles.ownedCount(), 4.01 * l0, 2.1 * l0, nullptr, list);
    test::classifyAll(particles, ops, list, config.tank_size);
  }
};
} // namespace

TEST_CASE("a still block of fluid has its top layer, and only that, on the free surface", "[surface]") {
  const StillBlock block;
  const CaseConfig &config = block.config;
  const ParticleSet &particles = block.particles;
  const double l0 = config.spacing;
  const double top = 0.1 - 0.5 * l0;
  std::size_t top_layer = 0, top_surface = 0, other_surface = 0, fluid = 0;
  for (std::size_t i = 0; i < particles.ownedCount(); ++i) {
    if (!particles.isFluid(i)) continue;
    ++fluid;
    const bool surface = particles.surface()[i];
    const bool on_top = std::abs(particles.position()[i].z - top) < 1e-9;
    top_layer += on_top;
    top_surface += on_top && surface;
    other_surface += !on_top && surface;
  }
  CHECK(fluid == 40u * 20u * 10u);
  CHECK(top_layer == 40u * 20u);
  CHECK(top_surface == top_layer);
  CHECK(other_surface == 0u);
}

TEST_CASE("wall particles: wet below the water line, surface (P = 0) at and above it", "[surface]") {
  const StillBlock block;
  const ParticleSet &particles = block.particles;
  std::size_t wet_below = 0, dry_above = 0, walls_below = 0, walls_above = 0;
  for (std::size_t i = 0; i < particles.ownedCount(); ++i) {
    if (particles.kind()[i] != ParticleKind::Wall) continue;
    const double z = particles.position()[i].z;
    const bool surface = particles.surface()[i];
    if (z > 0 && z < 0.08) walls_below += 1, wet_below += !surface;
    if (z > 0.09) walls_above += 1, dry_above += surface;
  }
  REQUIRE(walls_below > 0);
  REQUIRE(walls_above > 0);
  CHECK(wet_below == walls_below);
  CHECK(dry_above == walls_above);
}
