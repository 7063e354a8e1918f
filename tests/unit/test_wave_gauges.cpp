// Wave-elevation gauges on analytic configurations: a still lattice block of known height, a
// raised particle inside and outside a gauge's column, and a dry column.
#include "probes/wave_gauges.hpp"

#include "lattice_fixture.hpp"

#include <catch2/catch.hpp>

using namespace mps;
using namespace mps::test;

namespace {
std::vector<Gauge> threeGauges() { return {{"middle", 0.2, 0.1}, {"wall", 0.0, 0.1}, {"corner", 0.4, 0.2}}; }
} // namespace

TEST_CASE("a still block reads its height at every gauge, walls and corners included", "[gauges]") {
  const Communicator comm;
  for (double depth : {0.1, 0.095}) { // 0.095 holds 9 whole layers of l0 = 0.01: the block is 0.09 high
    const CaseConfig c = smallTank(0.01, depth);
    const ParticleSet particles = tankParticles(c);
    const WaveGauges gauges(threeGauges(), c.spacing, 1.5);
    const double height = std::floor(depth / c.spacing + 1e-9) * c.spacing;
    for (double eta : gauges.sample(particles, comm)) CHECK(eta == Approx(height).margin(1e-12));
  }
}

TEST_CASE("a gauge sees the highest fluid particle within 1.5 l0 of its axis, and nothing beyond", "[gauges]") {
  const Communicator comm;
  const CaseConfig c = smallTank(0.01, 0.1);
  ParticleSet particles = tankParticles(c);
  const WaveGauges gauges({{"near", 0.2, 0.1}, {"far", 0.1, 0.1}}, c.spacing, 1.5);
  // raise the top particle at (0.205, 0.105): 0.7 l0 from "near", 10 l0 from "far"
  for (std::size_t i = 0; i < particles.ownedCount(); ++i) {
    Vec3 &x = particles.position()[i];
    if (particles.isFluid(i) && std::fabs(x.x - 0.205) < 1e-9 && std::fabs(x.y - 0.105) < 1e-9 &&
        std::fabs(x.z - 0.095) < 1e-9)
      x.z = 0.125;
  }
  const std::vector<double> eta = gauges.sample(particles, comm);
  CHECK(eta[0] == Approx(0.13));
  CHECK(eta[1] == Approx(0.1));
  // a gauge on the axis of the next column, 1 l0 from the raised particle: output.gauge_radius 1.5
  // sees it, 0.5 sees only its own column
  const std::vector<Gauge> beside{{"beside", 0.195, 0.105}};
  CHECK(WaveGauges(beside, c.spacing, 1.5).sample(particles, comm)[0] == Approx(0.13));
  CHECK(WaveGauges(beside, c.spacing, 0.5).sample(particles, comm)[0] == Approx(0.1));
}

TEST_CASE("a gauge over a dry bottom reads 0", "[gauges]") {
  const Communicator comm;
  CaseConfig c = smallTank(0.01, 0.1);
  c.fluid_hi.x = 0.2; // water in the left half only
  const ParticleSet particles = tankParticles(c);
  const WaveGauges gauges({{"wet", 0.1, 0.1}, {"dry", 0.3, 0.1}}, c.spacing, 1.5);
  const std::vector<double> eta = gauges.sample(particles, comm);
  CHECK(eta[0] == Approx(0.1));
  CHECK(eta[1] == 0.0);
}
