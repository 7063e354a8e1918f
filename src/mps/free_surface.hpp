#pragma once
// FreeSurfaceCriterion: which particles carry the free-surface condition P = 0
// (Yang, Tang & Wan, section 2.5, eqs. 9-11):
//   n < low n0                        -> surface (splashed or truncated neighbourhood);
//   low n0 <= n < high n0 and |F| > asymmetry |F|0  -> surface (eq. 11);
//   otherwise                         -> interior (pressure from the PPE).
// The values are the case's mps.surface_* keys (the paper's 0.8, 0.97, 0.9 by default).
#include "core/vec3.hpp"
#include "neighbor/neighbor_list.hpp"
#include "particles/particle_set.hpp"

#include <vector>

namespace mps {

class MpsOperators;

struct FreeSurfaceCriterion {
  double low = 0.0;
  double high = 0.0;
  double asymmetry = 0.0;

  /// \param n_ratio n_i / n0; \param f_ratio |F|_i / |F|0
  bool isSurface(double n_ratio, double f_ratio) const {
    if (n_ratio < low) return true;
    if (n_ratio < high) return f_ratio > asymmetry;
    return false;
  }
};

/// Free-surface state of a fluid particle i (FreeSurfaceCriterion on n/n0 and |F|/|F|0) with its
/// number density n_i (eq. 4). F (eq. 10) is summed over the fluid neighbours and their mirror
/// images in the tank walls closer than re: the images stand in for the wall and dummy particles
/// below the water line, without filling the empty space above it as the wall particles standing
/// above the water line would (they would hide a surface particle next to a wall or edge).
/// `tank_size`: the walls are the planes 0 and tank_size along each axis of the tank frame.
struct SurfaceState {
  double number_density = 0.0;
  bool surface = false;
  /// classifyWall: no fluid particle within l0 of the wall particle's mirror image (a dry wall
  /// particle is surface too)
  bool dry = false;
};

/// ParticleSet::surface()'s flag of a wall particle classified by classifyWall: kDryWall, 1
/// (surface: a Dirichlet pressure) or 0. kDryWall where no fluid particle is at its image, and,
/// when the rows are completed beyond the free surface (`complete_rows`: mps.surface_condition
/// completed or half_layer), also where that particle is a surface one: a wall particle at the
/// water line is then completed like the space beyond the surface, with each row's own
/// quasi-static P_i + rho f . r_ij, which moves continuously with the particles. Held at its
/// image's pressure instead, it took a value that jumps whenever the nearest particle to its image
/// changes (a surface particle one spacing below sits at exactly l0 from the image of the dry
/// wall particle above), and still water grew restless from the top of the tank's vertical edges
/// (docs/validation.md, "The water line at the wall").
inline std::uint8_t wallSurfaceFlag(const SurfaceState &s, bool complete_rows) {
  if (s.dry || (complete_rows && s.surface)) return kDryWall;
  return static_cast<std::uint8_t>(s.surface);
}
SurfaceState classifyFluid(const MpsOperators &operators, const FreeSurfaceCriterion &criterion,
                           const std::vector<Vec3> &x, const std::vector<ParticleKind> &kind,
                           const NeighborRows &narrow, std::size_t i, const Vec3 &tank_size);

/// The outward unit normal of the free surface at fluid particle i: F of eq. (10) summed as
/// classifyFluid sums it (fluid neighbours and their mirror images in the walls), normalised;
/// 0 where F vanishes.
Vec3 surfaceNormal(const MpsOperators &operators, const std::vector<Vec3> &x, const std::vector<ParticleKind> &kind,
                   const NeighborRows &narrow, std::size_t i, const Vec3 &tank_size);

/// The Dirichlet pressure of a surface particle under SurfaceCondition::HalfLayer: the water line
/// lies l0/2 beyond its centre along the outward normal n, so that P = -G . n l0/2 with G = rho f
/// the quasi-static gradient, and 0 where that is negative (f pointing out of the water, as under
/// an overhanging sheet).
inline double halfLayerPressure(const Vec3 &quasi_static_gradient, const Vec3 &normal, double spacing) {
  const double p = -0.5 * spacing * dot(quasi_static_gradient, normal);
  return p > 0 ? p : 0.0;
}

/// Free-surface state of a wall particle i, given the states of the fluid particles: a wall
/// particle mirrors the fluid particle nearest to its mirror image inside the tank and shares
/// its state; with no fluid particle within l0 of that image it is "dry" and carries P = 0.
SurfaceState classifyWall(const MpsOperators &operators, const std::vector<Vec3> &x,
                          const std::vector<ParticleKind> &kind, const std::vector<std::uint8_t> &surface,
                          const NeighborRows &narrow, const NeighborRows &wide, std::size_t i,
                          const Vec3 &tank_size);

} // namespace mps
