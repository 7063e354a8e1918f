// Pressure probes on analytic wall pressures: a wall sensor reads the hydrostatic pressure at its
// point from the wall particles behind it, ignores surface and dry ones, and the sphere mode keeps
// the earlier volume average.
#include "probes/pressure_probes.hpp"

#include "lattice_fixture.hpp"

#include <catch2/catch.hpp>

using namespace mps;
using namespace mps::test;

namespace {
constexpr double kRho = 1000, kG = 9.81;

/// The small tank's particles with the hydrostatic pressure rho g (d - z) on every particle, walls
/// included, and every flag "wetted" (not surface).
ParticleSet hydrostaticTank(const CaseConfig &c, double depth) {
  ParticleSet particles = tankParticles(c);
  for (std::size_t i = 0; i < particles.ownedCount(); ++i)
    particles.pressure()[i] = kRho * kG * (depth - particles.position()[i].z);
  return particles;
}

Vec3 gravityGradient(const Vec3 &) { return {0, 0, -kRho * kG}; }

ProbeSettings wallSettings(const CaseConfig &c) { return {ProbeMode::Wall, 1.0 * c.spacing, 2.1 * c.spacing, c.tank_size}; }
} // namespace

TEST_CASE("a wall probe reads the hydrostatic pressure at its point on every wall", "[probes]") {
  const Communicator comm;
  const CaseConfig c = smallTank(0.01, 0.1); // 0.4 x 0.2 x 0.3 m
  const ParticleSet particles = hydrostaticTank(c, 0.1);
  // points off the lattice on the four side walls and the floor
  const std::vector<Probe> probes = {{"x0", {0.0, 0.1033, 0.0371}},
                                     {"x1", {0.4, 0.0512, 0.0627}},
                                     {"y0", {0.2211, 0.0, 0.0150}},
                                     {"y1", {0.3, 0.2, 0.0804}},
                                     {"floor", {0.1234, 0.0777, 0.0}}};
  const PressureProbes reader(probes, wallSettings(c));
  const std::vector<double> p = reader.sample(particles, comm, gravityGradient);
  REQUIRE(p.size() == probes.size());
  for (std::size_t k = 0; k < probes.size(); ++k) {
    INFO("probe " << probes[k].name);
    CHECK(p[k] == Approx(kRho * kG * (0.1 - probes[k].position.z)).epsilon(1e-12));
  }
  // without the carry to the probe point the reading is that of the wall particles' centres:
  // the floor probe then reads rho g (d + l0/2), which the check above rules out
  const std::vector<double> flat = reader.sample(particles, comm, [](const Vec3 &) { return Vec3{}; });
  CHECK(flat[4] == Approx(kRho * kG * (0.1 + 0.005)).epsilon(1e-12));
}

TEST_CASE("a wall probe ignores surface and dry wall particles, and reads 0 when all are", "[probes]") {
  const Communicator comm;
  const CaseConfig c = smallTank(0.01, 0.1);
  ParticleSet particles = hydrostaticTank(c, 0.1);
  const Probe probe{"P", {0.0, 0.1, 0.05}}; // on x = 0, between the wall rows z = 0.045 and 0.055
  // the row above (z = 0.055) is made surface with P = 0: the probe must read the row below
  for (std::size_t i = 0; i < particles.ownedCount(); ++i)
    if (particles.kind()[i] == ParticleKind::Wall && std::abs(particles.position()[i].z - 0.055) < 1e-9) {
      particles.surface()[i] = 1;
      particles.pressure()[i] = 0;
    }
  const PressureProbes reader({probe}, wallSettings(c));
  CHECK(reader.sample(particles, comm, gravityGradient)[0] == Approx(kRho * kG * 0.05).epsilon(1e-12));
  for (std::size_t i = 0; i < particles.ownedCount(); ++i)
    if (particles.kind()[i] == ParticleKind::Wall) particles.surface()[i] = 1;
  CHECK(reader.sample(particles, comm, gravityGradient)[0] == 0.0);
}

TEST_CASE("a sphere probe is the kernel-weighted mean of the particles around it, surface ones as 0", "[probes]") {
  const Communicator comm;
  const CaseConfig c = smallTank(0.01, 0.1);
  ParticleSet particles = hydrostaticTank(c, 0.1);
  for (std::size_t i = 0; i < particles.ownedCount(); ++i) particles.pressure()[i] = 100.0;
  const PressureProbes reader({{"P", {0.0, 0.1, 0.05}}}, {ProbeMode::Sphere, 0.01, 0.021, c.tank_size});
  CHECK(reader.sample(particles, comm, gravityGradient)[0] == Approx(100.0).epsilon(1e-12));
  for (std::size_t i = 0; i < particles.ownedCount(); ++i)
    if (particles.position()[i].x < 0) particles.pressure()[i] = 0; // the wall layer behind the probe
  const double mixed = reader.sample(particles, comm, gravityGradient)[0];
  CHECK(mixed > 0.0);
  CHECK(mixed < 100.0);
}
