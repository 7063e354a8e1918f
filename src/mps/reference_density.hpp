#pragma once
// ReferenceDensity: the constants the MPS operators normalise by, computed on the initial
// cubic lattice of spacing l0 (a full neighbourhood around one particle; the square lattice of
// the x-z plane in 2D):
//   n0 for number density, gradient and divergence (re_gradient), eq. (4);
//   n0 and lambda for the Laplacian (re_laplacian), eqs. (6)-(7);
//   |F|0, the asymmetry |F| (eq. 10) of a particle on a flat free surface of that lattice.
#include "core/vec3.hpp"

#include <cmath>

namespace mps {

/// sum_j w(|r_j - r_i|) over the cubic lattice of spacing l0 (m) around one point (the square
/// lattice of the x-z plane for dimensions 2), for a weight w(r) that vanishes at and beyond
/// `radius` (m).
template <class Weight> double latticeSum(double spacing, double radius, const Weight &w, int dimensions = 3) {
  const int reach = static_cast<int>(std::ceil(radius / spacing)) + 1;
  const int reach_y = dimensions == 3 ? reach : 0;
  double sum = 0.0;
  for (int i = -reach; i <= reach; ++i)
    for (int j = -reach_y; j <= reach_y; ++j)
      for (int k = -reach; k <= reach; ++k)
        if (i != 0 || j != 0 || k != 0) sum += w(norm(Vec3{i * spacing, j * spacing, k * spacing}));
  return sum;
}

struct ReferenceDensity {
  double n0_gradient = 0.0;
  double n0_laplacian = 0.0;
  double lambda = 0.0;            ///< m^2
  double asymmetry_surface = 0.0; ///< |F|0 (1/m... dimensionless D/n0 * sum W: see eq. 10)

  /// \param spacing l0; radii in metres; dimensions 3, or 2 (the x-z plane's square lattice)
  static ReferenceDensity fromLattice(double spacing, double re_gradient, double re_laplacian, int dimensions = 3);
};

} // namespace mps
