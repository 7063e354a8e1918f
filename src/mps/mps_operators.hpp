#pragma once
// MpsOperators: the particle interaction models of Yang, Tang & Wan, section 2, in 3D (D = 3)
// or in the x-z plane (D = 2, core/dimensions.hpp).
// Each method evaluates one operator for one owned particle i over one neighbour row, reading
// positions and fields of owned and ghost particles alike; the drivers that loop over all
// particles live with the caller (TimeStepper) or in free functions below. No MPI, no PETSc.
#include "core/model_choices.hpp"
#include "core/vec3.hpp"
#include "mps/kernel_weight.hpp"
#include "mps/reference_density.hpp"
#include "neighbor/neighbor_list.hpp"
#include "particles/particle_set.hpp"

#include <vector>

namespace mps {

/// Collision model (Lee et al. 2011, cited by Yang, Tang & Wan for eq. 8): two particles
/// closer than `distance` that approach each other exchange the normal part of their relative
/// velocity with restitution coefficient `restitution`. Without it nothing keeps two
/// free-surface particles (P = 0) apart, and an overlapping pair gives the 1/r terms of
/// eqs. (5) and the divergence unbounded values.
struct CollisionModel {
  double distance = 0.0;    ///< m
  double restitution = 0.2; ///< 0: perfectly plastic, 1: elastic
};

class MpsOperators {
public:
  /// \param re_gradient, re_laplacian support radii in metres
  /// \param re_repulsion radius (m) of CorrectedMinimum's repulsive part; 0 or re_gradient: the
  ///        whole row (Khayyer & Gotoh's form)
  /// \param repulsion_shape, repulsion_strength that part's pair weight and a factor on it
  ///        (RepulsionShape in core/model_choices.hpp)
  /// \param dimensions D of eqs. (4)-(8): 3, or 2 for the x-z plane (n0, lambda, |F|0 of its
  ///        square lattice)
  MpsOperators(double spacing, double re_gradient, double re_laplacian,
               GradientForm gradient_form = GradientForm::Conservative, double re_repulsion = 0.0,
               RepulsionShape repulsion_shape = RepulsionShape::Kernel, double repulsion_strength = 1.0,
               int dimensions = 3);

  /// D of eqs. (4)-(8): the resolved axes (core/dimensions.hpp).
  int dimensions() const { return m_dimensions; }

  const ReferenceDensity &reference() const { return m_reference; }
  double spacing() const { return m_spacing; }
  const KernelWeight &gradientWeight() const { return m_wg; }
  const KernelWeight &laplacianWeight() const { return m_wl; }

  /// <n>_i = sum_j W(|r_j - r_i|), eq. (4), over the narrow row.
  double numberDensity(const std::vector<Vec3> &x, const NeighborRows &narrow, std::size_t i) const;

  /// <F>_i = D/n0 sum_j (r_i - r_j)/|r_ij| W(r_ij), eq. (10), over the narrow row.
  Vec3 asymmetry(const std::vector<Vec3> &x, const NeighborRows &narrow, std::size_t i) const;
  /// One term of eq. (10) for a neighbour at r_j, without the D/n0 factor.
  Vec3 asymmetryTerm(const Vec3 &ri, const Vec3 &rj) const {
    const Vec3 rji = ri - rj;
    const double r = norm(rji);
    return r > 0 && r < m_wg.re ? (m_wg(r) / r) * rji : Vec3{};
  }

  /// <div u>_i = D/n0 sum_j (u_j - u_i).(r_j - r_i)/|r_ij|^2 W(r_ij) (the MPS divergence model).
  double divergence(const std::vector<Vec3> &x, const std::vector<Vec3> &u, const NeighborRows &narrow,
                    std::size_t i) const;

  /// The divergence read from the rate of change of the number density (Khayyer & Gotoh 2009's
  /// higher-order source, "HS"): Dn/Dt = sum_j W'(r_ij) (u_j - u_i).(r_j - r_i)/|r_ij| is the
  /// time derivative of eq. (4), and continuity gives div u = -(Dn/Dt) / n0. Divided by kappa =
  /// sum_lattice (-W'(r) r) / (D n0) (1.025 at 2.1 l0), so that, like the divergence model
  /// above, it is exact for a linear field on the cubic lattice. Over the narrow row.
  double densityRateDivergence(const std::vector<Vec3> &x, const std::vector<Vec3> &u, const NeighborRows &narrow,
                               std::size_t i) const;
  /// kappa of densityRateDivergence().
  double densityRateScale() const { return m_density_rate_scale; }

  /// <lap u>_i = 2D/(n0 lambda) sum_j (u_j - u_i) W(r_ij), eq. (6), over the wide row.
  Vec3 laplacian(const std::vector<Vec3> &x, const std::vector<Vec3> &u, const NeighborRows &wide,
                 std::size_t i) const;
  double laplacian(const std::vector<Vec3> &x, const std::vector<double> &phi, const NeighborRows &wide,
                   std::size_t i) const;

  /// The coefficient of (phi_j - phi_i) in eq. (6): 2D/(n0 lambda) W(r).
  double laplacianCoefficient(double r) const { return m_laplacian_scale * m_wl(r); }
  /// 2D/(n0 lambda) of eq. (6).
  double laplacianScale() const { return m_laplacian_scale; }

  /// <grad P>_i = D/n0 sum_j (P_j + P_i)/|r_ij|^2 (r_j - r_i) W(r_ij), eq. (5), over the narrow
  /// row (GradientForm::Conservative); P_j - min P (Minimum); or, for Corrected, Khayyer &
  /// Gotoh's (2011) C_i sum_j (P_j - P_i) W r_ij / r^2 with C_i = (sum_j W r_ij (x) r_ij / r^2)^-1,
  /// exact for a linear field on any particle set (eq. 5's D/n0 where C_i is singular);
  /// CorrectedMinimum: C_i [sum_j (P_j - P_i) W r / r^2 + (P_i - min P) sum_j W_rep r / r^2],
  /// the repulsive part with the weight of radius re_repulsion and shape repulsion_shape, times
  /// repulsion_strength (by default eq. (3)'s W over the whole row). Dummy neighbours are no PPE unknowns; they enter with the pressure extrapolated from
  /// particle i along the expected pressure gradient, P_j = P_i + G_i . (r_j - r_i), with
  /// G_i = rho f_i (f_i the body force per unit mass): the quasi-static balance grad P = rho f,
  /// and never below zero (a dummy above the free surface carries no suction).
  Vec3 pressureGradient(const std::vector<Vec3> &x, const std::vector<double> &p,
                        const std::vector<ParticleKind> &kind, const NeighborRows &narrow, std::size_t i,
                        const Vec3 &dummy_gradient) const;

  /// The share of eq. (6) at row i that the pressures known before the solve give, moved to the
  /// PPE's right-hand side so that the matrix stays symmetric:
  ///  - dummies at P_i + G_i . r_ij (their Neumann extrapolation), G_i = rho f_i;
  ///  - surface neighbours at their Dirichlet pressure p[j] (0, or the half layer's value);
  ///  - with `complete_row`, the neighbours that a full neighbourhood holds and the row lacks
  ///    (those beyond a free surface) at the same extrapolation P_i + G_i . r: a full
  ///    neighbourhood's sum W r vanishes, so theirs is -sum_j W r_ij over the row, and their
  ///    share is -2D/(n0 lambda) G_i . sum_j W r_ij. Eq. (6) is then exact for a field of
  ///    gradient G_i on any row, as it already was in the interior of a regular lattice. Dry wall
  ///    particles (surface() == kDryWall) then count among the missing: they stand where the
  ///    water is not, so their P = 0 would hold the pressure above the extrapolation.
  double knownLaplacian(const std::vector<Vec3> &x, const std::vector<double> &p, const std::vector<ParticleKind> &kind,
                        const std::vector<std::uint8_t> &surface, const NeighborRows &wide, std::size_t i,
                        const Vec3 &dummy_gradient, bool complete_row) const;

  /// Velocity change of fluid particle i from the collision model over its narrow row;
  /// returns the number of colliding pairs. Walls and dummies count as fixed and heavy.
  int collisionChange(const std::vector<Vec3> &x, const std::vector<Vec3> &u, const std::vector<ParticleKind> &kind,
                      const NeighborRows &narrow, std::size_t i, const CollisionModel &model, Vec3 &change) const;

private:
  double m_spacing;
  int m_dimensions;
  GradientForm m_gradient_form;
  KernelWeight m_wg, m_wl;
  ReferenceDensity m_reference;
  RepulsionWeight m_wr; ///< CorrectedMinimum's repulsive part; eq. (3)'s W at m_wg.re: Khayyer & Gotoh's
  double m_laplacian_scale;
  double m_density_rate_scale; ///< kappa of densityRateDivergence()
};

} // namespace mps
