#include "mps/free_surface.hpp"

#include "mps/mirror_planes.hpp"
#include "mps/mps_operators.hpp"

namespace mps {

namespace {

Vec3 mirroredAsymmetry(const MpsOperators &operators, const std::vector<Vec3> &x, const std::vector<ParticleKind> &kind,
                       const NeighborRows &narrow, std::size_t i, const Vec3 &tank_size) {
  const MirrorPlanes mirror(x[i], tank_size, operators.gradientWeight().re, operators.dimensions());
  Vec3 f;
  mirror.forEachFluidImage(x, kind, narrow, i, [&](const Vec3 &xj) { f += operators.asymmetryTerm(x[i], xj); });
  return (operators.dimensions() / operators.reference().n0_gradient) * f;
}

} // namespace

Vec3 surfaceNormal(const MpsOperators &operators, const std::vector<Vec3> &x, const std::vector<ParticleKind> &kind,
                   const NeighborRows &narrow, std::size_t i, const Vec3 &tank_size) {
  const Vec3 f = mirroredAsymmetry(operators, x, kind, narrow, i, tank_size);
  const double size = norm(f);
  return size > 0 ? (1.0 / size) * f : Vec3{};
}

SurfaceState classifyFluid(const MpsOperators &operators, const FreeSurfaceCriterion &criterion,
                           const std::vector<Vec3> &x, const std::vector<ParticleKind> &kind,
                           const NeighborRows &narrow, std::size_t i, const Vec3 &tank_size) {
  const ReferenceDensity &ref = operators.reference();
  SurfaceState state;
  state.number_density = operators.numberDensity(x, narrow, i); // eq. (4)
  const double n_ratio = state.number_density / ref.n0_gradient;
  // |F| (eq. 10) only matters between the two number-density thresholds (eq. 11)
  const bool needs_f = n_ratio >= criterion.low && n_ratio < criterion.high;
  const double f_ratio =
      needs_f ? norm(mirroredAsymmetry(operators, x, kind, narrow, i, tank_size)) / ref.asymmetry_surface : 0.0;
  state.surface = criterion.isSurface(n_ratio, f_ratio);
  return state;
}

SurfaceState classifyWall(const MpsOperators &operators, const std::vector<Vec3> &x,
                          const std::vector<ParticleKind> &kind, const std::vector<std::uint8_t> &surface,
                          const NeighborRows &narrow, const NeighborRows &wide, std::size_t i,
                          const Vec3 &tank_size) {
  SurfaceState state;
  state.number_density = operators.numberDensity(x, narrow, i); // eq. (4), for the PPE source
  const MirrorPlanes mirror(x[i], tank_size, 0.0, operators.dimensions());
  const Vec3 image = mirror.image(x[i], (1 << mirror.count) - 1);
  const double spacing = operators.spacing();
  double nearest = spacing * spacing;
  state.dry = true;
  // the image lies up to sqrt(3) l0 away (corners): search the wide row
  for (std::int64_t k = wide.begin(i); k < wide.end(i); ++k) {
    const std::size_t j = wide.index[k];
    if (kind[j] != ParticleKind::Fluid) continue;
    const double d2 = norm2(x[j] - image);
    if (d2 < nearest) nearest = d2, state.dry = false, state.surface = surface[j] != 0;
  }
  if (state.dry) state.surface = true;
  return state;
}

} // namespace mps
