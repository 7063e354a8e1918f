// TankLattice: how a tank and a fluid block that are no whole multiple of l0 fit the lattice,
// checked against the particles the lattice actually makes.
#include "motion/tank_lattice.hpp"

#include "lattice_fixture.hpp"

#include <catch2/catch.hpp>

#include <cmath>
#include <set>
#include <string>

using namespace mps;

namespace {
CaseConfig tankOf(Vec3 side, double depth, double spacing) {
  CaseConfig c = test::smallTank(spacing, depth);
  c.tank_size = side;
  c.fluid_hi = {side.x, side.y, depth};
  return c;
}

/// Distinct coordinates of the fluid particles along axis, rounded to 1e-9 m.
std::set<long long> fluidCoordinates(const CaseConfig &c, int axis) {
  std::set<long long> values;
  TankLattice(c).forEachParticle([&](const Vec3 &p, ParticleKind kind, GlobalId) {
    if (kind == ParticleKind::Fluid) values.insert(std::llround(p[axis] * 1e9));
  });
  return values;
}
} // namespace

TEST_CASE("a tank of whole multiples of l0 fits: no misfit, no shortfall, no notes", "[lattice]") {
  const CaseConfig c = test::smallTank(0.01, 0.1); // 0.4 x 0.2 x 0.3 m, 10 layers of water
  const TankLattice lattice(c);
  for (int d = 0; d < 3; ++d) {
    CHECK(std::fabs(lattice.sideMisfit(d)) < 1e-9);
    CHECK(std::fabs(lattice.fluidShortfall(d)) < 1e-9);
  }
  CHECK(lattice.fitNotes().empty());
  CHECK(fluidCoordinates(c, 2).size() == 10);
}

TEST_CASE("sides that are no whole multiple of l0 give their misfit and a note each", "[lattice]") {
  // roll_delorme_coarse's first spacing: 0.9 / 0.02325 = 38.71, 0.62 / 0.02325 = 26.67,
  // 0.508 / 0.02325 = 21.85; the depth 0.093 m is 4 layers exactly.
  const CaseConfig c = tankOf({0.9, 0.62, 0.508}, 0.093, 0.02325);
  const TankLattice lattice(c);
  CHECK(lattice.sideMisfit(0) == Approx(0.9 / 0.02325 - 38).margin(1e-9));
  CHECK(lattice.sideMisfit(1) == Approx(0.62 / 0.02325 - 26).margin(1e-9));
  CHECK(lattice.sideMisfit(2) == Approx(0.508 / 0.02325 - 21).margin(1e-9));
  CHECK(std::fabs(lattice.fluidShortfall(2)) < 1e-6);
  // The last fluid layer along x sits 0.5 + misfit l0 from the wall plane at x = 0.9 m.
  const std::set<long long> x = fluidCoordinates(c, 0);
  REQUIRE(x.size() == 38);
  CHECK((0.9 - *x.rbegin() * 1e-9) / 0.02325 == Approx(0.5 + lattice.sideMisfit(0)).epsilon(1e-6));
  const std::vector<std::string> notes = lattice.fitNotes();
  REQUIRE(notes.size() == 3);
  CHECK(notes[0].find("tank length 0.9 m is 38.71 l0") != std::string::npos);
  CHECK(notes[0].find("1.71 l0 from the last interior point") != std::string::npos);
  CHECK(notes[0].find("l0 = 0.0230769 or 0.0236842 m fits") != std::string::npos);
  CHECK(notes[1].find("tank width 0.62 m") != std::string::npos);
}

TEST_CASE("a depth that is no whole number of layers is filled short, and says how much", "[lattice]") {
  // roll_delorme at the paper's l0 = 0.005 m: 0.093 m is 18.6 layers; 18 are filled, 0.090 m.
  const CaseConfig c = tankOf({0.1, 0.05, 0.2}, 0.093, 0.005);
  const TankLattice lattice(c);
  CHECK(lattice.fluidShortfall(2) == Approx(0.6).margin(1e-6));
  CHECK(fluidCoordinates(c, 2).size() == 18);
  const std::vector<std::string> notes = lattice.fitNotes();
  REQUIRE(notes.size() == 1);
  CHECK(notes[0].find("fluid extent along z of 0.093 m holds 18 particle layers, 0.09 m: 3.2 % less") !=
        std::string::npos);
}
