#pragma once
// MirrorPlanes: the tank walls a point lies beyond or near, and its mirror images in them. The
// free-surface test (eq. 10's F) and particle shifting sum over fluid neighbours and their
// images, which stand in for the wall below the water line without the dry wall above it.
#include "core/dimensions.hpp"
#include "core/vec3.hpp"

namespace mps {

struct MirrorPlanes {
  int axis[3] = {0, 0, 0};
  double plane[3] = {0, 0, 0};
  int count = 0;

  /// The walls (planes 0 and tank_size along each resolved axis, core/dimensions.hpp) closer to
  /// p than `reach`, or behind it.
  MirrorPlanes(const Vec3 &p, const Vec3 &tank_size, double reach, int dimensions) {
    for (int d = 0; d < 3; ++d) {
      if (!resolvesAxis(dimensions, d)) continue;
      if (p[d] < reach) axis[count] = d, plane[count++] = 0.0;
      else if (p[d] > tank_size[d] - reach) axis[count] = d, plane[count++] = tank_size[d];
    }
  }
  /// The image of p in the planes selected by the bits of `subset`.
  Vec3 image(Vec3 p, int subset) const {
    for (int m = 0; m < count; ++m)
      if (subset & (1 << m)) p[axis[m]] = 2.0 * plane[m] - p[axis[m]];
    return p;
  }
  /// Calls visit(image) for every image of the fluid neighbours of i in the row and of i itself
  /// (not i's own position): the sum that stands in for the walls.
  template <class Row, class Kinds, class Points, class Visit>
  void forEachFluidImage(const Points &x, const Kinds &kind, const Row &row, std::size_t i, Visit visit) const {
    for (std::int64_t k = row.begin(i) - 1; k < row.end(i); ++k) {
      const std::size_t j = k < row.begin(i) ? i : row.index[k]; // i's own images stand in for walls too
      if (kind[j] != ParticleKind::Fluid) continue;
      for (int subset = j == i ? 1 : 0; subset < (1 << count); ++subset) visit(image(x[j], subset));
    }
  }
};

} // namespace mps
