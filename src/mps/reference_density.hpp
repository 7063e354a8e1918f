#pragma once
// ReferenceDensity: the constants the MPS operators normalise by, computed on the initial
// cubic lattice of spacing l0 (a full neighbourhood around one particle):
//   n0 for number density, gradient and divergence (re_gradient), eq. (4);
//   n0 and lambda for the Laplacian (re_laplacian), eqs. (6)-(7);
//   |F|0, the asymmetry |F| (eq. 10) of a particle on a flat free surface of that lattice.
namespace mps {

struct ReferenceDensity {
  double n0_gradient = 0.0;
  double n0_laplacian = 0.0;
  double lambda = 0.0;            ///< m^2
  double asymmetry_surface = 0.0; ///< |F|0 (1/m... dimensionless D/n0 * sum W: see eq. 10)

  /// \param spacing l0; radii in metres
  static ReferenceDensity fromLattice(double spacing, double re_gradient, double re_laplacian);
};

} // namespace mps
