// MPS operators on a regular lattice against analytic values (Yang, Tang & Wan, eqs. 3-7, 10).
#include "lattice_fixture.hpp"
#include "mps/mps_operators.hpp"

#include <catch2/catch.hpp>

using namespace mps;

namespace {
constexpr double l0 = 0.01;
const double re_g = 2.1 * l0, re_l = 4.01 * l0;
/// A cubic lattice block of (2 half + 1)^3 points with its neighbour lists; c is the centre.
struct LatticeBlock {
  std::size_t c = 0;
  std::vector<Vec3> x;
  NeighborList list;
  MpsOperators ops{l0, re_g, re_l};
  explicit LatticeBlock(int half) : x(test::latticeBlock(l0, half, c)), list(test::neighborsOf(x, re_l, re_g)) {}
};

} // namespace

TEST_CASE("kernel weight follows eq. (3)", "[kernel]") {
  const KernelWeight w{re_g};
  CHECK(w(re_g) == 0.0);
  CHECK(w(1.5 * re_g) == 0.0);
  CHECK(w(0.0) == Approx(1.0 / 0.15 - 1.0));
  CHECK(w(0.5 * re_g) == Approx(1.0 / 0.575 - 1.0));
}

TEST_CASE("n0 and lambda of the cubic lattice", "[reference]") {
  const ReferenceDensity ref = ReferenceDensity::fromLattice(l0, re_g, re_l);
  // shells within 2.1 l0: 6 at l0, 12 at sqrt(2) l0, 8 at sqrt(3) l0, 6 at 2 l0
  const KernelWeight w{re_g};
  const double n0 = 6 * w(l0) + 12 * w(std::sqrt(2.0) * l0) + 8 * w(std::sqrt(3.0) * l0) + 6 * w(2 * l0);
  CHECK(ref.n0_gradient == Approx(n0).epsilon(1e-12));
  // lambda lies between the nearest and the farthest neighbour distance squared
  CHECK(ref.lambda > l0 * l0);
  CHECK(ref.lambda < re_l * re_l);
  // and is independent of the spacing in units of l0^2
  const ReferenceDensity coarse = ReferenceDensity::fromLattice(2 * l0, 2 * re_g, 2 * re_l);
  CHECK(coarse.lambda / (4 * l0 * l0) == Approx(ref.lambda / (l0 * l0)).epsilon(1e-12));
  CHECK(coarse.n0_laplacian == Approx(ref.n0_laplacian).epsilon(1e-12));
  CHECK(ref.asymmetry_surface > 0.0);
}

TEST_CASE("Laplacian of quadratic fields is exact in the interior", "[laplacian]") {
  const LatticeBlock block(6);
  const auto &x = block.x;
  const auto &list = block.list;
  const auto &ops = block.ops;
  const std::size_t c = block.c;
  std::vector<double> phi(x.size());
  for (std::size_t i = 0; i < x.size(); ++i)
    phi[i] = 7.0 + x[i].x * x[i].x + 2 * x[i].y * x[i].y - x[i].z * x[i].z + 3 * x[i].x * x[i].y + 5 * x[i].z;
  CHECK(ops.laplacian(x, phi, list.wide, c) == Approx(4.0).epsilon(1e-9));
  std::vector<Vec3> u(x.size());
  for (std::size_t i = 0; i < x.size(); ++i) u[i] = {x[i].x * x[i].x, x[i].y * x[i].z, 2.0 - x[i].z};
  const Vec3 lap = ops.laplacian(x, u, list.wide, c);
  CHECK(lap.x == Approx(2.0).epsilon(1e-9));
  CHECK(std::abs(lap.y) < 1e-9);
  CHECK(std::abs(lap.z) < 1e-9);
}

TEST_CASE("gradient of a linear field is exact in the interior, every form", "[gradient]") {
  const LatticeBlock block(4);
  const auto &x = block.x;
  const auto &list = block.list;
  const std::size_t c = block.c;
  std::vector<double> p(x.size());
  for (std::size_t i = 0; i < x.size(); ++i) p[i] = 1000.0 + 3000 * x[i].x - 2000 * x[i].y + 500 * x[i].z;
  const std::vector<ParticleKind> kind(x.size(), ParticleKind::Fluid);
  for (GradientForm form : {GradientForm::Conservative, GradientForm::Minimum, GradientForm::Corrected,
                            GradientForm::CorrectedMinimum}) {
    const MpsOperators ops(l0, re_g, re_l, form);
    const Vec3 g = ops.pressureGradient(x, p, kind, list.narrow(), c, Vec3{});
    CHECK(g.x == Approx(3000.0).epsilon(1e-9));
    CHECK(g.y == Approx(-2000.0).epsilon(1e-9));
    CHECK(g.z == Approx(500.0).epsilon(1e-9));
  }
}

TEST_CASE("divergence of a linear velocity field is its trace", "[divergence]") {
  const LatticeBlock block(4);
  const auto &x = block.x;
  const auto &list = block.list;
  const auto &ops = block.ops;
  const std::size_t c = block.c;
  std::vector<Vec3> u(x.size());
  for (std::size_t i = 0; i < x.size(); ++i)
    u[i] = {2 * x[i].x + x[i].y, -0.5 * x[i].y + 4 * x[i].z, 1.5 * x[i].z - x[i].x};
  CHECK(ops.divergence(x, u, list.narrow(), c) == Approx(3.0).epsilon(1e-9));
}

TEST_CASE("the number-density rate's divergence of a linear velocity field is its trace", "[divergence]") {
  const LatticeBlock block(4);
  const auto &x = block.x;
  const auto &ops = block.ops;
  std::vector<Vec3> u(x.size());
  for (std::size_t i = 0; i < x.size(); ++i)
    u[i] = {2 * x[i].x + x[i].y, -0.5 * x[i].y + 4 * x[i].z, 1.5 * x[i].z - x[i].x};
  CHECK(ops.densityRateDivergence(x, u, block.list.narrow(), block.c) == Approx(3.0).epsilon(1e-9));
  // kappa: the lattice's shells within 2.1 l0 (6, 12, 8, 6 at 1, sqrt 2, sqrt 3, 2 l0), by hand
  const KernelWeight w{re_g};
  double moment = 0.0;
  for (auto [count, r] : {std::pair{6, l0}, {12, std::sqrt(2.0) * l0}, {8, std::sqrt(3.0) * l0}, {6, 2 * l0}})
    moment += count * -w.derivative(r) * r;
  CHECK(ops.densityRateScale() == Approx(moment / (3.0 * ops.reference().n0_gradient)).epsilon(1e-12));
  CHECK(std::abs(ops.densityRateScale() - 1.0) < 0.05); // Dn/Dt = -n0 div u holds to 5 % unscaled
}

TEST_CASE("the kernel's derivative is that of eq. (3)", "[kernel]") {
  const KernelWeight w{re_g};
  for (double r : {0.3 * l0, l0, 1.7 * l0, 2.05 * l0}) {
    const double h = 1e-7 * l0;
    CHECK(w.derivative(r) == Approx((w(r + h) - w(r - h)) / (2 * h)).epsilon(1e-6));
  }
  CHECK(w.derivative(re_g) == 0.0);
}

TEST_CASE("number density of an interior lattice point is n0; asymmetry vanishes", "[density]") {
  const LatticeBlock block(4);
  const auto &x = block.x;
  const auto &list = block.list;
  const auto &ops = block.ops;
  const std::size_t c = block.c;
  CHECK(ops.numberDensity(x, list.narrow(), c) == Approx(ops.reference().n0_gradient).epsilon(1e-12));
  CHECK(norm(ops.asymmetry(x, list.narrow(), c)) < 1e-9);
}

TEST_CASE("collision model removes the approaching part of the relative velocity", "[collision]") {
  const std::vector<Vec3> x{{0, 0, 0}, {0.3 * l0, 0, 0}};
  std::vector<Vec3> u{{1.0, 0.2, 0}, {-1.0, 0, 0}};
  const std::vector<ParticleKind> kind(2, ParticleKind::Fluid);
  const auto list = test::neighborsOf(x, re_l, re_g);
  const MpsOperators ops(l0, re_g, re_l);
  const CollisionModel model{0.5 * l0, 0.2};
  Vec3 change;
  REQUIRE(ops.collisionChange(x, u, kind, list.narrow(), 0, model, change) == 1);
  // closing speed 2 m/s along x; each particle takes half of (1 + e) * 2
  CHECK(change.x == Approx(-1.2));
  CHECK(change.y == 0.0);
  u[1] = {2.0, 0, 0}; // separating: no change
  CHECK(ops.collisionChange(x, u, kind, list.narrow(), 0, model, change) == 0);
}

TEST_CASE("on a disordered particle set only the corrected gradient is exact for a linear field", "[gradient]") {
  // the lattice block with every point moved by up to 0.2 l0 (a fixed pseudo-random pattern):
  // Khayyer & Gotoh's corrective matrix recovers the gradient to round-off; eq. (5) with
  // P_i + P_j does not (an error of order zero), which shows the test can tell them apart
  std::size_t c = 0;
  std::vector<Vec3> x = test::latticeBlock(l0, 4, c);
  for (std::size_t i = 0; i < x.size(); ++i)
    x[i] += (0.2 * l0) * Vec3{std::sin(12.9898 * i), std::cos(78.233 * i), std::sin(37.719 * i + 0.5)};
  const NeighborList list = test::neighborsOf(x, re_l, re_g);
  std::vector<double> p(x.size());
  for (std::size_t i = 0; i < x.size(); ++i) p[i] = 1000.0 + 3000 * x[i].x - 2000 * x[i].y + 500 * x[i].z;
  const std::vector<ParticleKind> kind(x.size(), ParticleKind::Fluid);
  const Vec3 exact{3000.0, -2000.0, 500.0};
  double corrected_error = 0, paper_error = 0;
  for (std::size_t i = 0; i < x.size(); ++i) {
    if (norm(x[i] - x[c]) > 1.5 * l0) continue; // interior points: full neighbourhoods
    const Vec3 corrected =
        MpsOperators(l0, re_g, re_l, GradientForm::Corrected).pressureGradient(x, p, kind, list.narrow(), i, Vec3{});
    const Vec3 paper =
        MpsOperators(l0, re_g, re_l, GradientForm::Conservative).pressureGradient(x, p, kind, list.narrow(), i, Vec3{});
    corrected_error = std::max(corrected_error, norm(corrected - exact) / norm(exact));
    paper_error = std::max(paper_error, norm(paper - exact) / norm(exact));
  }
  INFO("largest relative error: corrected " << corrected_error << ", eq. (5) " << paper_error);
  CHECK(corrected_error < 1e-10);
  CHECK(paper_error > 0.05);
}

TEST_CASE("the corrected gradient is exact on the regular lattice too", "[gradient]") {
  const LatticeBlock block(4);
  std::vector<double> p(block.x.size());
  for (std::size_t i = 0; i < block.x.size(); ++i) p[i] = 200 * block.x[i].x + 700 * block.x[i].z;
  const std::vector<ParticleKind> kind(block.x.size(), ParticleKind::Fluid);
  const Vec3 g = MpsOperators(l0, re_g, re_l, GradientForm::Corrected)
                     .pressureGradient(block.x, p, kind, block.list.narrow(), block.c, Vec3{});
  CHECK(g.x == Approx(200.0).epsilon(1e-10));
  CHECK(g.y == Approx(0.0).margin(1e-8));
  CHECK(g.z == Approx(700.0).epsilon(1e-10));
}

TEST_CASE("the corrected gradient leaves out wall particles out of the water", "[gradient]") {
  // the lattice block's centre c with hydrostatic pressure below and at its level; above it the
  // block is wall particles out of the water (dry: P = 0, as the solver leaves them). The
  // corrected forms leave them out as they leave out the space above a free surface, and the
  // gradient at c is the hydrostatic one; the same particles taken for fluid at P = 0 spoil it
  const LatticeBlock block(4);
  const double rho_g = 9810.0, level = block.x[block.c].z + 0.5 * l0; // the water line half a spacing up
  std::vector<double> p(block.x.size());
  std::vector<ParticleKind> dry(block.x.size(), ParticleKind::Fluid), as_fluid(block.x.size(), ParticleKind::Fluid);
  for (std::size_t i = 0; i < block.x.size(); ++i) {
    const bool above = block.x[i].z > block.x[block.c].z + 0.5 * l0;
    p[i] = above ? 0.0 : rho_g * (level - block.x[i].z);
    if (above) dry[i] = ParticleKind::Wall;
  }
  const Vec3 hydrostatic{0, 0, -rho_g};
  for (GradientForm form : {GradientForm::Corrected, GradientForm::CorrectedMinimum}) {
    const MpsOperators ops(l0, re_g, re_l, form);
    const Vec3 left_out = ops.pressureGradient(block.x, p, dry, block.list.narrow(), block.c, hydrostatic);
    const Vec3 taken_in = ops.pressureGradient(block.x, p, as_fluid, block.list.narrow(), block.c, hydrostatic);
    INFO("form " << static_cast<int>(form) << ": left out " << left_out.z << ", taken in " << taken_in.z << " Pa/m");
    CHECK(norm(left_out - hydrostatic) < 1e-8 * rho_g);
    CHECK(norm(taken_in - hydrostatic) > 0.05 * rho_g);
  }
}

TEST_CASE("the corrected gradients read a wall particle without pressure as a dummy", "[gradient]") {
  // the water line 1.5 spacings above the block's centre c; every particle above c's layer is a
  // wall particle with P = 0, as the completed rows leave one at the water line
  // (wallSurfaceFlag). Read at c's quasi-static P_c + rho f . r (0.5 rho g l0 one layer up, out of
  // the water two layers up), the gradient is what it is with those particles holding the
  // hydrostatic pressure themselves. Left out of the water instead (as before 1340da9;
  // docs/validation.md, "The water line at the wall"), the layer just above took no part in
  // corrected_minimum's repulsion, whose other pairs then pushed c up
  const LatticeBlock block(4);
  const double rho_g = 9810.0, zc = block.x[block.c].z, level = zc + 1.5 * l0;
  std::vector<double> unknown(block.x.size()), held(block.x.size());
  std::vector<ParticleKind> kind(block.x.size(), ParticleKind::Fluid);
  for (std::size_t i = 0; i < block.x.size(); ++i) {
    const double z = block.x[i].z;
    held[i] = std::max(0.0, rho_g * (level - z));
    unknown[i] = z > zc + 0.5 * l0 ? 0.0 : held[i];
    if (z > zc + 0.5 * l0) kind[i] = ParticleKind::Wall;
  }
  const Vec3 hydrostatic{0, 0, -rho_g};
  for (GradientForm form : {GradientForm::Corrected, GradientForm::CorrectedMinimum}) {
    const MpsOperators ops(l0, re_g, re_l, form);
    const Vec3 read = ops.pressureGradient(block.x, unknown, kind, block.list.narrow(), block.c, hydrostatic);
    const Vec3 reference = ops.pressureGradient(block.x, held, kind, block.list.narrow(), block.c, hydrostatic);
    INFO("form " << static_cast<int>(form) << ": read " << read.z << ", held " << reference.z << " Pa/m");
    CHECK(norm(read - reference) < 1e-8 * rho_g);
  }
}

TEST_CASE("a repulsion within l0 or of the Wendland shape does not push a sheared lattice's layers apart", "[gradient]") {
  // alternate horizontal layers of the lattice block slid by +-0.05 l0 along x, in hydrostatic
  // pressure (linear: the exact part of the corrected gradient gives rho g whatever the positions).
  // With Khayyer & Gotoh's repulsive part over the whole row, the layers above and below push
  // the centre further along its slide (the shear instability of still water); with the
  // repulsion only within l0, no pair of the slid lattice is that close and the gradient is exact;
  // with the Wendland shape's pair forces r (1 - r/re)^3 the centre is pushed back
  const LatticeBlock block(4);
  std::vector<Vec3> x = block.x;
  auto layer = [&](const Vec3 &r) { return static_cast<long>(std::lround((r.z - block.x[block.c].z) / l0)); };
  for (Vec3 &r : x) r.x += (layer(r) % 2 == 0 ? 0.05 : -0.05) * l0;
  const NeighborList list = test::neighborsOf(x, re_l, re_g);
  const double rho_g = 9810.0;
  std::vector<double> p(x.size());
  for (std::size_t i = 0; i < x.size(); ++i) p[i] = rho_g * (1.0 - x[i].z);
  const std::vector<ParticleKind> kind(x.size(), ParticleKind::Fluid);
  const Vec3 hydrostatic{0, 0, -rho_g};
  const Vec3 whole_row = MpsOperators(l0, re_g, re_l, GradientForm::CorrectedMinimum)
                             .pressureGradient(x, p, kind, list.narrow(), block.c, hydrostatic);
  const Vec3 within_l0 = MpsOperators(l0, re_g, re_l, GradientForm::CorrectedMinimum, l0)
                             .pressureGradient(x, p, kind, list.narrow(), block.c, hydrostatic);
  const Vec3 wendland = MpsOperators(l0, re_g, re_l, GradientForm::CorrectedMinimum, 0.0, RepulsionShape::Wendland)
                            .pressureGradient(x, p, kind, list.narrow(), block.c, hydrostatic);
  INFO("x component: whole row " << whole_row.x << ", within l0 " << within_l0.x << ", Wendland " << wendland.x
                                 << " Pa/m");
  CHECK(-whole_row.x > 0.01 * rho_g); // the acceleration -grad P / rho points along the centre's slide (+x)
  CHECK(norm(within_l0 - hydrostatic) < 1e-8 * rho_g);
  CHECK(-wendland.x < 0.0); // the Wendland shape's pair forces push the centre back
  CHECK(std::abs(wendland.z + rho_g) < 1e-8 * rho_g);
}

TEST_CASE("the corrected gradients match their sums evaluated term by term on a disordered block", "[gradient]") {
  // Khayyer & Gotoh (2011)'s C_i sum_j (P_j - min P) W r_ij / r^2 (whole-row repulsion) and the
  // split form sum_j (P_j - P_i) W r / r^2 + (P_i - min P) sum_j w_rep r / r^2 (w_rep of radius
  // l0), summed here pair by pair from their definitions, on a lattice block moved off its sites
  // (no symmetry to hide a missing term) under a pressure with x^2 and y z parts
  const LatticeBlock block(3);
  std::vector<Vec3> x = block.x;
  for (std::size_t i = 0; i < x.size(); ++i)
    x[i] += 0.2 * l0 * Vec3{std::sin(1.7 * i), std::cos(2.3 * i), std::sin(0.9 * i + 0.4)};
  const NeighborList list = test::neighborsOf(x, re_l, re_g);
  std::vector<double> p(x.size());
  for (std::size_t i = 0; i < x.size(); ++i) p[i] = 1000.0 + 5.0e5 * x[i].x * x[i].x + 3.0e5 * x[i].y * x[i].z + 300.0 * x[i].z;
  const std::vector<ParticleKind> kind(x.size(), ParticleKind::Fluid);
  const std::size_t c = block.c;
  const KernelWeight w{re_g}, w_rep{l0};
  double lowest = p[c];
  Mat3 moment;
  moment.a.fill(0.0);
  Vec3 whole_row, relative, repelling;
  const NeighborRows &rows = list.narrow();
  for (std::int64_t k = rows.begin(c); k < rows.end(c); ++k) lowest = std::min(lowest, p[rows.index[k]]);
  for (std::int64_t k = rows.begin(c); k < rows.end(c); ++k) {
    const std::size_t j = rows.index[k];
    const Vec3 r = x[j] - x[c];
    const double r2 = norm2(r), weight = w(std::sqrt(r2)) / r2;
    for (int a = 0; a < 3; ++a)
      for (int b = 0; b < 3; ++b) moment(a, b) += weight * r[a] * r[b];
    whole_row += ((p[j] - lowest) * weight) * r;
    relative += ((p[j] - p[c]) * weight) * r;
    repelling += (w_rep(std::sqrt(r2)) / r2) * r;
  }
  // C_i s by Cramer's rule: the columns of the moment with s in place of one of them
  auto det = [](const Vec3 &a, const Vec3 &b, const Vec3 &d) { return dot(a, cross(b, d)); };
  const Vec3 c0{moment(0, 0), moment(1, 0), moment(2, 0)}, c1{moment(0, 1), moment(1, 1), moment(2, 1)},
      c2{moment(0, 2), moment(1, 2), moment(2, 2)};
  auto solve = [&](const Vec3 &s) {
    const double d = det(c0, c1, c2);
    return Vec3{det(s, c1, c2) / d, det(c0, s, c2) / d, det(c0, c1, s) / d};
  };
  const Vec3 expected_whole = solve(whole_row), expected_split = solve(relative + (p[c] - lowest) * repelling);
  const Vec3 none{};
  const Vec3 got_whole =
      MpsOperators(l0, re_g, re_l, GradientForm::CorrectedMinimum).pressureGradient(x, p, kind, rows, c, none);
  const Vec3 got_split =
      MpsOperators(l0, re_g, re_l, GradientForm::CorrectedMinimum, l0).pressureGradient(x, p, kind, rows, c, none);
  INFO("whole row " << got_whole.x << " " << got_whole.y << " " << got_whole.z << " against " << expected_whole.x
                    << " " << expected_whole.y << " " << expected_whole.z);
  CHECK(norm(got_whole - expected_whole) < 1e-10 * norm(expected_whole));
  CHECK(norm(got_split - expected_split) < 1e-10 * norm(expected_split));
  CHECK(norm(expected_split - expected_whole) > 1e-3 * norm(expected_whole)); // the two forms differ here
}
