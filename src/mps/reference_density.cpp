#include "mps/reference_density.hpp"

#include "core/vec3.hpp"
#include "mps/kernel_weight.hpp"

#include <cmath>

namespace mps {

ReferenceDensity ReferenceDensity::fromLattice(double spacing, double re_gradient, double re_laplacian,
                                               int dimensions) {
  const KernelWeight wg{re_gradient}, wl{re_laplacian};
  const int reach = static_cast<int>(std::ceil(re_laplacian / spacing)) + 1;
  const int reach_y = dimensions == 3 ? reach : 0; // 2D: the x-z plane
  ReferenceDensity ref;
  double weighted_r2 = 0.0;
  Vec3 asymmetry; // over the half lattice z <= 0 (the particle sits on a flat top surface)
  for (int i = -reach; i <= reach; ++i)
    for (int j = -reach_y; j <= reach_y; ++j)
      for (int k = -reach; k <= reach; ++k) {
        if (i == 0 && j == 0 && k == 0) continue;
        const Vec3 rij{i * spacing, j * spacing, k * spacing}; // r_j - r_i
        const double r = norm(rij);
        ref.n0_gradient += wg(r);
        ref.n0_laplacian += wl(r);
        weighted_r2 += wl(r) * r * r;
        if (k <= 0) asymmetry += (wg(r) / r) * (-rij); // (r_i - r_j) / |r_ij| W, eq. (10)
      }
  ref.lambda = weighted_r2 / ref.n0_laplacian; // eq. (7)
  ref.asymmetry_surface = dimensions / ref.n0_gradient * norm(asymmetry); // D/n0, eq. (10)
  return ref;
}

} // namespace mps
