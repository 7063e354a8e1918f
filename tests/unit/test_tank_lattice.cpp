// TankLattice: how a tank and a fluid block that are no whole multiple of l0 fit the lattice,
// checked against the particles the lattice actually makes.
#include "motion/tank_lattice.hpp"

#include "lattice_fixture.hpp"

#include <catch2/catch.hpp>

#include <algorithm>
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
  // Along x and y the misfit is shared: the first and the last fluid layer each sit
  // 0.5 + misfit/2 l0 from their wall plane. Along z the fluid stands on the floor.
  for (int d = 0; d < 2; ++d) {
    const std::set<long long> v = fluidCoordinates(c, d);
    REQUIRE(v.size() == (d == 0 ? 38u : 26u));
    const double side = d == 0 ? 0.9 : 0.62;
    CHECK(*v.begin() * 1e-9 / 0.02325 == Approx(0.5 + 0.5 * lattice.sideMisfit(d)).epsilon(1e-6));
    CHECK((side - *v.rbegin() * 1e-9) / 0.02325 == Approx(0.5 + 0.5 * lattice.sideMisfit(d)).epsilon(1e-6));
  }
  CHECK(*fluidCoordinates(c, 2).begin() * 1e-9 == Approx(0.5 * 0.02325).epsilon(1e-6));
  const std::vector<std::string> notes = lattice.fitNotes();
  REQUIRE(notes.size() == 3);
  CHECK(notes[0].find("tank length 0.9 m is 38.71 l0") != std::string::npos);
  CHECK(notes[0].find("each wall layer along x is 1.35 l0 from the nearest interior point") != std::string::npos);
  CHECK(notes[0].find("l0 = 0.0230769 or 0.0236842 m fits") != std::string::npos);
  CHECK(notes[1].find("tank width 0.62 m") != std::string::npos);
  // the fluid block spans x and y: 26 columns in 26.67 l0, 2.5 % less water, 0.093 m x 2.5 % lower
  CHECK(notes[1].find("2.5 % less water than the side holds: the still level settles about 0.00233 m lower") !=
        std::string::npos);
  CHECK(notes[2].find("beyond z = 0.508 m is 1.85 l0 from the last interior point") != std::string::npos);
}

TEST_CASE("the wall is deep enough for the widest support radius: 1 + floor(re) layers", "[lattice]") {
  CaseConfig c = test::smallTank(0.01, 0.1);
  c.mps.re_laplacian = 4.01;
  CHECK(TankLattice(c).layers() == 5); // the paper's re_laplacian 4.01 l0
  int deepest = 0;
  TankLattice(c).forEachParticle([&](const Vec3 &p, ParticleKind, GlobalId) {
    deepest = std::max(deepest, static_cast<int>(std::lround(-p.z / 0.01 - 0.5)));
  });
  CHECK(deepest == 4); // the floor's layers sit at z = -(k + 1/2) l0, k = 0 .. 4
  c.mps.re_laplacian = 2.1;
  CHECK(TankLattice(c).layers() == 3);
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

TEST_CASE("count() gives the particles forEachParticle makes, by kind", "[lattice]") {
  for (const CaseConfig &c : {test::smallTank(0.01, 0.1), tankOf({0.403, 0.207, 0.31}, 0.117, 0.01)}) {
    LatticeCounts made;
    TankLattice(c).forEachParticle([&](const Vec3 &, ParticleKind kind, GlobalId) {
      (kind == ParticleKind::Fluid ? made.fluid : kind == ParticleKind::Wall ? made.wall : made.dummy) += 1;
    });
    const LatticeCounts counted = TankLattice(c).count();
    CHECK(counted.fluid == made.fluid);
    CHECK(counted.wall == made.wall);
    CHECK(counted.dummy == made.dummy);
    CHECK(made.fluid > 0);
  }
}
