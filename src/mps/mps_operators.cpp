#include "mps/mps_operators.hpp"

#include <algorithm>
#include <cmath>

namespace mps {

namespace {

/// The inverse of m; false where m is (nearly) singular.
bool invert(const Mat3 &m, Mat3 &inverse) {
  const double det = m(0, 0) * (m(1, 1) * m(2, 2) - m(1, 2) * m(2, 1)) - m(0, 1) * (m(1, 0) * m(2, 2) - m(1, 2) * m(2, 0)) +
                     m(0, 2) * (m(1, 0) * m(2, 1) - m(1, 1) * m(2, 0));
  const double scale = (m(0, 0) + m(1, 1) + m(2, 2)) / 3.0;
  if (!(std::abs(det) > 1e-6 * scale * scale * scale)) return false; // (nearly) singular: too few neighbours around
  const double f = 1.0 / det;
  inverse(0, 0) = f * (m(1, 1) * m(2, 2) - m(1, 2) * m(2, 1));
  inverse(0, 1) = f * (m(0, 2) * m(2, 1) - m(0, 1) * m(2, 2));
  inverse(0, 2) = f * (m(0, 1) * m(1, 2) - m(0, 2) * m(1, 1));
  inverse(1, 0) = f * (m(1, 2) * m(2, 0) - m(1, 0) * m(2, 2));
  inverse(1, 1) = f * (m(0, 0) * m(2, 2) - m(0, 2) * m(2, 0));
  inverse(1, 2) = f * (m(0, 2) * m(1, 0) - m(0, 0) * m(1, 2));
  inverse(2, 0) = f * (m(1, 0) * m(2, 1) - m(1, 1) * m(2, 0));
  inverse(2, 1) = f * (m(0, 1) * m(2, 0) - m(0, 0) * m(2, 1));
  inverse(2, 2) = f * (m(0, 0) * m(1, 1) - m(0, 1) * m(1, 0));
  return true;
}

/// The repulsive weight of radius re_repulsion (re_gradient where 0 or larger), times strength;
/// the Wendland shape's scale makes its lattice sum n0, that of eq. (3)'s W at re_gradient.
RepulsionWeight makeRepulsionWeight(double spacing, double re_gradient, double n0, double re_repulsion,
                                    RepulsionShape shape, double strength, int dimensions) {
  const double re = re_repulsion > 0 && re_repulsion < re_gradient ? re_repulsion : re_gradient;
  if (shape == RepulsionShape::Kernel) return RepulsionWeight{shape, re, strength};
  const double shape_sum = latticeSum(spacing, re, RepulsionWeight{shape, re, 1.0}, dimensions);
  return RepulsionWeight{shape, re, shape_sum > 0 ? strength * n0 / shape_sum : strength};
}

} // namespace

MpsOperators::MpsOperators(double spacing, double re_gradient, double re_laplacian, GradientForm gradient_form,
                           double re_repulsion, RepulsionShape repulsion_shape, double repulsion_strength,
                           int dimensions)
    : m_spacing(spacing), m_dimensions(dimensions), m_gradient_form(gradient_form), m_wg{re_gradient},
      m_wl{re_laplacian}, m_reference(ReferenceDensity::fromLattice(spacing, re_gradient, re_laplacian, dimensions)),
      m_wr(makeRepulsionWeight(spacing, re_gradient, m_reference.n0_gradient, re_repulsion, repulsion_shape,
                               repulsion_strength, dimensions)),
      m_laplacian_scale(2.0 * dimensions / (m_reference.n0_laplacian * m_reference.lambda)), // eq. (6)
      m_density_rate_scale(
          latticeSum(spacing, re_gradient, [this](double r) { return -m_wg.derivative(r) * r; }, dimensions) /
          (dimensions * m_reference.n0_gradient)) {}

double MpsOperators::numberDensity(const std::vector<Vec3> &x, const NeighborRows &narrow, std::size_t i) const {
  double n = 0.0;
  for (std::int64_t k = narrow.begin(i); k < narrow.end(i); ++k) n += m_wg(norm(x[narrow.index[k]] - x[i]));
  return n;
}

Vec3 MpsOperators::asymmetry(const std::vector<Vec3> &x, const NeighborRows &narrow, std::size_t i) const {
  Vec3 f;
  for (std::int64_t k = narrow.begin(i); k < narrow.end(i); ++k) f += asymmetryTerm(x[i], x[narrow.index[k]]);
  return (m_dimensions / m_reference.n0_gradient) * f;
}

double MpsOperators::divergence(const std::vector<Vec3> &x, const std::vector<Vec3> &u, const NeighborRows &narrow,
                                std::size_t i) const {
  double div = 0.0;
  for (std::int64_t k = narrow.begin(i); k < narrow.end(i); ++k) {
    const std::size_t j = narrow.index[k];
    const Vec3 rij = x[j] - x[i];
    const double r2 = norm2(rij);
    if (r2 > 0) div += dot(u[j] - u[i], rij) / r2 * m_wg(std::sqrt(r2));
  }
  return m_dimensions / m_reference.n0_gradient * div;
}

double MpsOperators::densityRateDivergence(const std::vector<Vec3> &x, const std::vector<Vec3> &u,
                                           const NeighborRows &narrow, std::size_t i) const {
  double rate = 0.0; // Dn/Dt, the time derivative of eq. (4)
  for (std::int64_t k = narrow.begin(i); k < narrow.end(i); ++k) {
    const std::size_t j = narrow.index[k];
    const Vec3 rij = x[j] - x[i];
    const double r = norm(rij);
    if (r > 0) rate += m_wg.derivative(r) * dot(u[j] - u[i], rij) / r;
  }
  return -rate / (m_reference.n0_gradient * m_density_rate_scale);
}

Vec3 MpsOperators::laplacian(const std::vector<Vec3> &x, const std::vector<Vec3> &u, const NeighborRows &wide,
                             std::size_t i) const {
  Vec3 lap;
  for (std::int64_t k = wide.begin(i); k < wide.end(i); ++k) {
    const std::size_t j = wide.index[k];
    lap += m_wl(norm(x[j] - x[i])) * (u[j] - u[i]);
  }
  return m_laplacian_scale * lap;
}

double MpsOperators::laplacian(const std::vector<Vec3> &x, const std::vector<double> &phi, const NeighborRows &wide,
                               std::size_t i) const {
  double lap = 0.0;
  for (std::int64_t k = wide.begin(i); k < wide.end(i); ++k) {
    const std::size_t j = wide.index[k];
    lap += m_wl(norm(x[j] - x[i])) * (phi[j] - phi[i]);
  }
  return m_laplacian_scale * lap;
}

Vec3 MpsOperators::pressureGradient(const std::vector<Vec3> &x, const std::vector<double> &p,
                                    const std::vector<ParticleKind> &kind, const NeighborRows &narrow, std::size_t i,
                                    const Vec3 &dummy_gradient) const {
  auto pressureOf = [&](std::size_t j, const Vec3 &rij) {
    return kind[j] == ParticleKind::Dummy ? std::max(0.0, p[i] + dot(dummy_gradient, rij)) : p[j];
  };
  const bool corrected = m_gradient_form == GradientForm::Corrected || m_gradient_form == GradientForm::CorrectedMinimum;
  if (corrected) {
    // A wall particle without a pressure of its own (P = 0: dry, or at the water line where the
    // rows are completed, wallSurfaceFlag) is read as the dummies are, at the row's quasi-static
    // P_i + rho f . r_ij clamped at 0: the pressure the completed PPE rows give it. A neighbour
    // whose reading is still 0 stands out of the water: its P = 0 is not the fluid's pressure
    // there, and in the corrected sums it would read as a pressure higher than the hydrostatic
    // field continued, next to every wall and doubly in the tank's vertical edges. The corrected
    // forms leave it out, as they leave out the space beyond a free surface.
    auto readOf = [&](std::size_t j, const Vec3 &rij) {
      const double pj = pressureOf(j, rij);
      return kind[j] == ParticleKind::Wall && pj <= 0.0 ? std::max(0.0, p[i] + dot(dummy_gradient, rij)) : pj;
    };
    auto outOfWater = [&](ParticleKind k, double pj) { return k != ParticleKind::Fluid && pj <= 0.0; };
    // Khayyer & Gotoh (2011): C_i sum_j (P_j - P_i) W r_ij / r^2 with the corrective matrix
    // C_i = (sum_j W r_ij (x) r_ij / r^2)^-1: exact for a linear P on any particle set.
    // CorrectedMinimum sums P_j - min(P_i, P_j over the row) instead: every pair repels, as in
    // eq. (5), at the price of exactness (the error is (P_i - min P) C_i sum W r_ij / r^2).
    // A repulsion over the whole row makes the lattice unstable to shear: a pair's repulsion has
    // a transverse part that pushes alternate layers of still water to slide further apart
    // (docs/validation.md, "Still water's slow instability"). The split form sums
    // (P_j - P_i) W r / r^2 + (P_i - min P) w_rep r / r^2, with w_rep of a shorter radius (only
    // pairs closer than it repel) or of the Wendland shape (a lattice stable to shear).
    // One pass: the minimum is known at the row's end, so (P_i - min P) multiplies the sum of
    // the repelling weights, sum_j W r / r^2 (whole row) or sum_j w_rep r / r^2 (split form).
    const bool minimum = m_gradient_form == GradientForm::CorrectedMinimum;
    const bool split = minimum && (m_wr.re < m_wg.re || m_wr.shape != RepulsionShape::Kernel || m_wr.scale != 1.0);
    const double re2 = m_wg.re * m_wg.re;
    double lowest = p[i];
    // the moment sum_j W r_ij (x) r_ij / r^2, symmetric: its upper triangle
    double moment_xx = 0, moment_xy = 0, moment_xz = 0, moment_yy = 0, moment_yz = 0, moment_zz = 0;
    Vec3 relative; // sum_j (P_j - P_i) W r_ij / r^2
    Vec3 repelling; // sum_j W r_ij / r^2, or sum_j w_rep r_ij / r^2 in the split form
    for (std::int64_t k = narrow.begin(i); k < narrow.end(i); ++k) {
      const std::size_t j = narrow.index[k];
      const Vec3 rij = x[j] - x[i];
      const double r2 = norm2(rij);
      if (r2 >= re2) continue; // rows may reach past re
      const double pj = readOf(j, rij);
      if (outOfWater(kind[j], pj)) continue; // missing, as beyond a free surface: C_i renormalises
      lowest = std::min(lowest, pj);
      if (r2 <= 0) continue;
      const double r = std::sqrt(r2);
      const double w = m_wg(r) / r2;
      relative += ((pj - p[i]) * w) * rij;
      if (minimum) repelling += (split ? m_wr(r) / r2 : w) * rij; // m_wr(r) = 0 beyond its radius
      const Vec3 wr = w * rij;
      moment_xx += wr[0] * rij[0];
      moment_xy += wr[0] * rij[1];
      moment_xz += wr[0] * rij[2];
      moment_yy += wr[1] * rij[1];
      moment_yz += wr[1] * rij[2];
      moment_zz += wr[2] * rij[2];
    }
    const Vec3 sum = minimum ? relative + (p[i] - lowest) * repelling : relative;
    Mat3 moment;
    moment(0, 0) = moment_xx;
    moment(0, 1) = moment(1, 0) = moment_xy;
    moment(0, 2) = moment(2, 0) = moment_xz;
    moment(1, 1) = moment_yy;
    moment(1, 2) = moment(2, 1) = moment_yz;
    moment(2, 2) = moment_zz;
    // In the x-z plane no neighbour lies off it: the moment's y row and column are 0. A y entry
    // of the x-z block's scale leaves that block's inverse as it is and the y component 0.
    if (m_dimensions == 2) moment(1, 1) = 0.5 * (moment(0, 0) + moment(2, 2));
    Mat3 corrective;
    if (invert(moment, corrective)) return corrective * sum;
    return (m_dimensions / m_reference.n0_gradient) * sum; // too few neighbours: eq. (5)'s D/n0 instead
  }
  double base = p[i]; // eq. (5): P_i + P_j; Koshizuka's form: P_j - min_j P_j
  if (m_gradient_form == GradientForm::Minimum)
    for (std::int64_t k = narrow.begin(i); k < narrow.end(i); ++k) {
      const std::size_t j = narrow.index[k];
      const Vec3 rij = x[j] - x[i];
      if (norm2(rij) < m_wg.re * m_wg.re) base = std::min(base, pressureOf(j, rij)); // rows may reach past re
    }
  const double sign = m_gradient_form == GradientForm::Minimum ? -1.0 : 1.0;
  Vec3 grad;
  for (std::int64_t k = narrow.begin(i); k < narrow.end(i); ++k) {
    const std::size_t j = narrow.index[k];
    const Vec3 rij = x[j] - x[i];
    const double r2 = norm2(rij);
    if (r2 <= 0) continue;
    grad += ((pressureOf(j, rij) + sign * base) / r2 * m_wg(std::sqrt(r2))) * rij;
  }
  return (m_dimensions / m_reference.n0_gradient) * grad;
}

} // namespace mps

namespace mps {

double MpsOperators::knownLaplacian(const std::vector<Vec3> &x, const std::vector<double> &p,
                                    const std::vector<ParticleKind> &kind, const std::vector<std::uint8_t> &surface,
                                    const NeighborRows &wide, std::size_t i, const Vec3 &dummy_gradient,
                                    bool complete_row) const {
  double lap = 0.0;
  Vec3 moment; // sum_j W r_ij over the row: minus the first moment of the neighbours it lacks
  for (std::int64_t k = wide.begin(i); k < wide.end(i); ++k) {
    const std::size_t j = wide.index[k];
    const bool dummy = kind[j] == ParticleKind::Dummy;
    // without the completion only dummies and surface neighbours with a pressure contribute:
    // the rest of the row costs no distance (the paper's condition's rows are 256 long)
    if (!complete_row && !dummy && !(surface[j] && p[j] != 0.0)) continue;
    if (complete_row && surface[j] == kDryWall) continue; // completed like the missing neighbours
    const Vec3 rij = x[j] - x[i];
    const double w = m_wl(norm(rij));
    if (w == 0.0) continue;
    moment += w * rij;
    if (dummy)
      lap += w * dot(dummy_gradient, rij);
    else if (surface[j])
      lap += w * p[j];
  }
  if (complete_row) lap -= dot(dummy_gradient, moment);
  return m_laplacian_scale * lap;
}

} // namespace mps

namespace mps {

int MpsOperators::collisionChange(const std::vector<Vec3> &x, const std::vector<Vec3> &u,
                                  const std::vector<ParticleKind> &kind, const NeighborRows &narrow, std::size_t i,
                                  const CollisionModel &model, Vec3 &change) const {
  int pairs = 0;
  const double d2 = model.distance * model.distance;
  change = Vec3{};
  for (std::int64_t k = narrow.begin(i); k < narrow.end(i); ++k) {
    const std::size_t j = narrow.index[k];
    const Vec3 rij = x[j] - x[i];
    const double r2 = norm2(rij);
    if (r2 >= d2 || r2 <= 0) continue;
    const Vec3 normal = (1.0 / std::sqrt(r2)) * rij;
    const double approach = dot(u[i] - u[j], normal); // > 0: closing in
    if (approach <= 0) continue;
    // equal masses share the exchange; a wall or dummy is fixed and takes none of it
    const double share = kind[j] == ParticleKind::Fluid ? 0.5 : 1.0;
    change -= (share * (1.0 + model.restitution) * approach) * normal;
    ++pairs;
  }
  return pairs;
}

} // namespace mps
