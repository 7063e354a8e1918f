#include "mps/particle_shifting.hpp"

#include "mps/mirror_planes.hpp"
#include "mps/mps_operators.hpp"

#include <cmath>

namespace mps {

Vec3 concentrationGradient(const MpsOperators &operators, const std::vector<Vec3> &x,
                           const std::vector<ParticleKind> &kind, const NeighborRows &narrow, std::size_t i,
                           const Vec3 &tank_size) {
  const KernelWeight &w = operators.gradientWeight();
  const MirrorPlanes mirror(x[i], tank_size, w.re, operators.dimensions());
  Vec3 sum;
  mirror.forEachFluidImage(x, kind, narrow, i, [&](const Vec3 &xj) {
    const Vec3 rij = xj - x[i];
    const double r2 = norm2(rij);
    if (r2 > 0 && r2 < w.re * w.re) sum += (w(std::sqrt(r2)) / r2) * rij;
  });
  return (operators.dimensions() / operators.reference().n0_gradient) * sum;
}

bool nearFreeSurface(const std::vector<ParticleKind> &kind, const std::vector<std::uint8_t> &surface,
                     const NeighborRows &narrow, std::size_t i) {
  if (surface[i]) return true;
  for (std::int64_t k = narrow.begin(i); k < narrow.end(i); ++k) {
    const std::size_t j = narrow.index[k];
    if (kind[j] == ParticleKind::Fluid && surface[j]) return true;
  }
  return false;
}

Vec3 shiftDisplacement(const ShiftingModel &model, double spacing, const Vec3 &concentration_gradient, double speed,
                       double dt, bool surface, const Vec3 &normal) {
  Vec3 shift = (-model.coefficient * spacing * speed * dt) * concentration_gradient;
  if (surface) shift -= dot(shift, normal) * normal;
  const double size = norm(shift);
  if (size > model.max_shift) shift *= model.max_shift / size;
  return shift;
}

Vec3 shiftedVelocityChange(const MpsOperators &operators, const std::vector<Vec3> &x, const std::vector<Vec3> &u,
                           const std::vector<ParticleKind> &kind, const NeighborRows &narrow, std::size_t i,
                           const Vec3 &shift) {
  const KernelWeight &w = operators.gradientWeight();
  Vec3 change;
  for (std::int64_t k = narrow.begin(i); k < narrow.end(i); ++k) {
    const std::size_t j = narrow.index[k];
    if (kind[j] != ParticleKind::Fluid) continue;
    const Vec3 rij = x[j] - x[i];
    const double r2 = norm2(rij);
    if (r2 > 0) change += (dot(rij, shift) * w(std::sqrt(r2)) / r2) * (u[j] - u[i]);
  }
  return (operators.dimensions() / operators.reference().n0_gradient) * change;
}

} // namespace mps
