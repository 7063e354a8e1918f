// 2D runs (tank.dimensions 2, the x-z plane): the operators of eqs. (4)-(10) with D = 2 and the
// square lattice's n0, lambda and |F|0 against hand sums; exactness on linear and quadratic
// fields; the lattice, the free surface and the tank's walls of the plane.
#include "lattice_fixture.hpp"
#include "motion/tank_lattice.hpp"
#include "mps/free_surface.hpp"
#include "mps/mps_operators.hpp"

#include <catch2/catch.hpp>

#include <cmath>
#include <set>

using namespace mps;

namespace {
constexpr double l0 = 0.01;
const double re_g = 2.1 * l0, re_l = 4.01 * l0;

/// A square lattice block of (2 half + 1)^2 points in the x-z plane with its neighbour lists.
struct PlaneBlock {
  std::size_t c = 0;
  std::vector<Vec3> x;
  NeighborList list;
  explicit PlaneBlock(int half, double wide = re_l, double narrow = re_g)
      : x(test::planeLatticeBlock(l0, half, c)), list(test::neighborsOf(x, wide, narrow)) {}
};

MpsOperators planeOperators(GradientForm form = GradientForm::Conservative, double re_laplacian = re_l) {
  return MpsOperators(l0, re_g, re_laplacian, form, 0.0, RepulsionShape::Kernel, 1.0, 2);
}

/// The 0.4 x 0.2 x 0.3 m tank of the fixtures as a 2D run.
CaseConfig planeTank(double spacing = 0.01, double depth = 0.1) {
  CaseConfig c = test::smallTank(spacing, depth);
  c.dimensions = 2;
  return c;
}
} // namespace

TEST_CASE("2D: n0, lambda and |F|0 of the square lattice against hand sums", "[plane][reference]") {
  const KernelWeight w{re_g};
  const double w1 = w(l0), w2 = w(std::sqrt(2.0) * l0), w4 = w(2 * l0);
  // within 2.1 l0: 4 neighbours at l0, 4 at sqrt(2) l0, 4 at 2 l0 (sqrt(5) l0 lies beyond)
  const double n0 = 4 * w1 + 4 * w2 + 4 * w4;
  const ReferenceDensity ref = ReferenceDensity::fromLattice(l0, re_g, re_g, 2);
  CHECK(ref.n0_gradient == Approx(n0).epsilon(1e-12));
  CHECK(ref.n0_laplacian == Approx(n0).epsilon(1e-12));
  // eq. (7): lambda = sum W r^2 / sum W
  CHECK(ref.lambda == Approx((4 * w1 * 1 + 4 * w2 * 2 + 4 * w4 * 4) * l0 * l0 / n0).epsilon(1e-12));
  // eq. (10) on a flat top surface: the half plane z <= 0; only z survives: neighbours (0,-1),
  // (+-1,-1), (0,-2) with (W/r) times their depth
  const double f = w1 + 2 * w2 / std::sqrt(2.0) + w4;
  CHECK(ref.asymmetry_surface == Approx(2.0 / n0 * f).epsilon(1e-12));
  // the 3D lattice's n0 is another number: the plane is no slice of it
  CHECK(ReferenceDensity::fromLattice(l0, re_g, re_g).n0_gradient > 2 * n0);
  // latticeSum agrees
  CHECK(latticeSum(l0, re_g, w, 2) == Approx(n0).epsilon(1e-12));
}

TEST_CASE("2D: the Laplacian of quadratic fields is exact in the interior", "[plane][laplacian]") {
  for (double re : {re_g, re_l}) {
    const PlaneBlock block(6, re, re_g);
    const MpsOperators ops = planeOperators(GradientForm::Conservative, re);
    const auto &x = block.x;
    std::vector<double> phi(x.size());
    for (std::size_t i = 0; i < x.size(); ++i)
      phi[i] = 7.0 + x[i].x * x[i].x + 2 * x[i].z * x[i].z + 3 * x[i].x * x[i].z + 5 * x[i].z;
    CHECK(ops.laplacian(x, phi, block.list.wide, block.c) == Approx(6.0).epsilon(1e-9));
    std::vector<Vec3> u(x.size());
    for (std::size_t i = 0; i < x.size(); ++i) u[i] = {x[i].x * x[i].x, 0.0, 2.0 - 3 * x[i].z * x[i].z};
    const Vec3 lap = ops.laplacian(x, u, block.list.wide, block.c);
    CHECK(lap.x == Approx(2.0).epsilon(1e-9));
    CHECK(lap.y == 0.0);
    CHECK(lap.z == Approx(-6.0).epsilon(1e-9));
  }
}

TEST_CASE("2D: the gradient of a linear field is exact in the interior, every form", "[plane][gradient]") {
  const PlaneBlock block(4);
  const auto &x = block.x;
  std::vector<double> p(x.size());
  for (std::size_t i = 0; i < x.size(); ++i) p[i] = 1000.0 + 3000 * x[i].x + 500 * x[i].z;
  const std::vector<ParticleKind> kind(x.size(), ParticleKind::Fluid);
  for (GradientForm form : {GradientForm::Conservative, GradientForm::Minimum, GradientForm::Corrected,
                            GradientForm::CorrectedMinimum}) {
    const Vec3 g = planeOperators(form).pressureGradient(x, p, kind, block.list.narrow(), block.c, Vec3{});
    CHECK(g.x == Approx(3000.0).epsilon(1e-9));
    CHECK(g.y == 0.0);
    CHECK(g.z == Approx(500.0).epsilon(1e-9));
  }
  // D = 3 on the plane's lattice (a 3D operator on a 2D run) would be off by 3/2 and n0's ratio
  const Vec3 wrong = MpsOperators(l0, re_g, re_l).pressureGradient(x, p, kind, block.list.narrow(), block.c, Vec3{});
  CHECK(std::abs(wrong.x - 3000.0) > 300.0);
}

TEST_CASE("2D: on a disordered plane only the corrected gradient is exact for a linear field", "[plane][gradient]") {
  std::size_t c = 0;
  std::vector<Vec3> x = test::planeLatticeBlock(l0, 4, c);
  for (std::size_t i = 0; i < x.size(); ++i) x[i] += (0.2 * l0) * Vec3{std::sin(12.9898 * i), 0.0, std::sin(37.719 * i + 0.5)};
  const NeighborList list = test::neighborsOf(x, re_l, re_g);
  std::vector<double> p(x.size());
  for (std::size_t i = 0; i < x.size(); ++i) p[i] = 1000.0 + 3000 * x[i].x + 500 * x[i].z;
  const std::vector<ParticleKind> kind(x.size(), ParticleKind::Fluid);
  const Vec3 exact{3000.0, 0.0, 500.0};
  double corrected_error = 0, paper_error = 0;
  for (std::size_t i = 0; i < x.size(); ++i) {
    if (norm(x[i] - x[c]) > 1.5 * l0) continue;
    const Vec3 corrected = planeOperators(GradientForm::Corrected).pressureGradient(x, p, kind, list.narrow(), i, Vec3{});
    const Vec3 paper = planeOperators(GradientForm::Conservative).pressureGradient(x, p, kind, list.narrow(), i, Vec3{});
    CHECK(corrected.y == 0.0);
    corrected_error = std::max(corrected_error, norm(corrected - exact) / norm(exact));
    paper_error = std::max(paper_error, norm(paper - exact) / norm(exact));
  }
  INFO("largest relative error: corrected " << corrected_error << ", eq. (5) " << paper_error);
  CHECK(corrected_error < 1e-10);
  CHECK(paper_error > 0.05);
}

TEST_CASE("2D: divergence and number-density rate of a linear velocity field are its trace", "[plane][divergence]") {
  const PlaneBlock block(4);
  const auto &x = block.x;
  const MpsOperators ops = planeOperators();
  std::vector<Vec3> u(x.size());
  for (std::size_t i = 0; i < x.size(); ++i) u[i] = {2 * x[i].x + 4 * x[i].z, 0.0, 1.5 * x[i].z - x[i].x};
  CHECK(ops.divergence(x, u, block.list.narrow(), block.c) == Approx(3.5).epsilon(1e-9));
  CHECK(ops.densityRateDivergence(x, u, block.list.narrow(), block.c) == Approx(3.5).epsilon(1e-9));
  // kappa over the plane's shells by hand
  const KernelWeight w{re_g};
  double moment = 0.0;
  for (auto [count, r] : {std::pair{4, l0}, {4, std::sqrt(2.0) * l0}, {4, 2 * l0}}) moment += count * -w.derivative(r) * r;
  CHECK(ops.densityRateScale() == Approx(moment / (2.0 * ops.reference().n0_gradient)).epsilon(1e-12));
}

TEST_CASE("2D: an interior point has n0 and no asymmetry; a top-row point has |F|0", "[plane][density]") {
  const PlaneBlock block(4);
  const MpsOperators ops = planeOperators();
  CHECK(ops.numberDensity(block.x, block.list.narrow(), block.c) == Approx(ops.reference().n0_gradient).epsilon(1e-12));
  CHECK(norm(ops.asymmetry(block.x, block.list.narrow(), block.c)) < 1e-9);
  // the top row's middle point (i = 0, k = 4) sees a half plane
  std::size_t top = 0;
  for (std::size_t i = 0; i < block.x.size(); ++i)
    if (std::abs(block.x[i].x) < 1e-12 && std::abs(block.x[i].z - 4 * l0) < 1e-12) top = i;
  CHECK(norm(ops.asymmetry(block.x, block.list.narrow(), top)) ==
        Approx(ops.reference().asymmetry_surface).epsilon(1e-12));
}

TEST_CASE("2D: the lattice lays out the x-z plane at mid-breadth with walls along x and z only", "[plane][lattice]") {
  const CaseConfig c = planeTank(0.01, 0.1);
  const TankLattice lattice(c);
  LatticeCounts made;
  std::set<long long> ys;
  std::set<GlobalId> ids;
  lattice.forEachParticle([&](const Vec3 &p, ParticleKind kind, GlobalId id) {
    (kind == ParticleKind::Fluid ? made.fluid : kind == ParticleKind::Wall ? made.wall : made.dummy) += 1;
    ys.insert(std::llround(p.y * 1e12));
    ids.insert(id);
  });
  // 40 x 30 interior points, 10 rows of water; 3 wall layers at 2.1 l0 (1 + floor(2.1))
  CHECK(made.fluid == 40 * 10);
  CHECK(made.wall == 42 * 32 - 40 * 30);
  CHECK(made.dummy == 46 * 36 - 42 * 32);
  CHECK(ys == std::set<long long>{std::llround(0.1 * 1e12)});
  CHECK(ids.size() == static_cast<std::size_t>(made.total()));
  const LatticeCounts counted = lattice.count();
  CHECK(counted.fluid == made.fluid);
  CHECK(counted.wall == made.wall);
  CHECK(counted.dummy == made.dummy);
  CHECK(lattice.boundsLow().y == lattice.boundsHigh().y);
  // a width of no whole number of l0 is no misfit in 2D: no note about it
  CaseConfig odd = c;
  odd.tank_size.y = 0.2037;
  odd.fluid_hi.y = 0.2037;
  for (const std::string &note : TankLattice(odd).fitNotes()) CHECK(note.find("width") == std::string::npos);
}

TEST_CASE("2D: still water's free surface is its top row, and no wall plane along y is mirrored", "[plane][surface]") {
  const CaseConfig c = planeTank(0.01, 0.1);
  ParticleSet particles = test::tankParticles(c);
  const MpsOperators ops(c.spacing, c.mps.re_gradient * c.spacing, c.mps.re_laplacian * c.spacing, c.mps.gradient_form,
                         c.mps.repulsion_radius * c.spacing, c.mps.repulsion_shape, c.mps.repulsion_strength, 2);
  NeighborList list;
  buildNeighborList(particles.position(), particles.ownedCount(), ops.laplacianWeight().re, ops.gradientWeight().re,
                    nullptr, list);
  test::classifyAll(particles, ops, list, c.tank_size);
  int surface = 0, interior_surface = 0, fluid = 0;
  for (std::size_t i = 0; i < particles.ownedCount(); ++i) {
    if (!particles.isFluid(i)) continue;
    ++fluid;
    const bool top = particles.position()[i].z > c.fluid_hi.z - c.spacing;
    if (particles.surface()[i]) (top ? surface : interior_surface) += 1;
  }
  CHECK(fluid == 400);
  CHECK(surface == 40);       // the whole top row, corners included
  CHECK(interior_surface == 0); // none below it, none along the x walls or the floor
}
