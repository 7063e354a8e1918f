#pragma once
// TankLattice: the initial particle arrangement of a case in the tank frame.
//
// Per axis the coordinates are the interior points (i + 1/2) l0 + o, i = 0 .. n-1, with
// n = floor(side / l0), and the wall layers k = 0 .. layers-1 at -(k + 1/2) l0 and
// side + (k + 1/2) l0. A point outside the interior on any axis is a wall point; its layer
// is the largest layer index over those axes: layer 0 is a Wall particle (pressure solved),
// deeper layers are Dummy particles (number density only). layers = 1 + floor(max(re_gradient,
// re_laplacian)), 5 at the paper's 4.01 l0, so that the Laplacian row of a first-layer wall
// particle (eq. 6) finds a full lattice behind it. The wall surfaces lie at 0 and at the side
// length. When a side is no whole multiple of l0 (misfit m l0, 0 <= m < 1), the interior
// along x and y is shifted by o = m l0 / 2, so both walls stand (1 + m/2) l0 from the nearest
// interior point; along z, o = 0 (the fluid stands on the floor, the ceiling takes the misfit).
// fitNotes() says so at start-up. Fluid fills the interior points whose l0-cube lies inside
// the fluid box.
//
// Global ids number the full lattice (walls included) in x-fastest order, so they do not
// depend on how many ranks create the particles.
//
// A 2D run (tank.dimensions 2) lays out the x-z plane: one point along y, at the mid-breadth,
// and no wall layers along y (core/dimensions.hpp); the bounds along y are that one plane.
#include "config/case_config.hpp"
#include "particles/particle_set.hpp"

#include <array>
#include <cstdint>
#include <functional>
#include <string>
#include <vector>

namespace mps {

/// Particles of a lattice by kind, counted without making them.
struct LatticeCounts {
  std::int64_t fluid = 0, wall = 0, dummy = 0;
  std::int64_t total() const { return fluid + wall + dummy; }
};

class TankLattice {
public:
  explicit TankLattice(const CaseConfig &config);

  /// Box of all particle centres, walls included, widened by l0/2.
  Vec3 boundsLow() const;
  Vec3 boundsHigh() const;

  using Visitor = std::function<void(const Vec3 &position, ParticleKind kind, GlobalId id)>;
  /// Calls visit for every fluid, wall and dummy particle of the case, in global-id order.
  void forEachParticle(const Visitor &visit) const;
  /// How many particles of each kind forEachParticle visits, from the lattice's extents alone
  /// (cheap at any size: the memory a case needs is judged from it before anything is made).
  LatticeCounts count() const;

  /// Wall layers (1 pressure layer plus dummies) needed so that a first-layer wall particle
  /// has a full neighbourhood within support radius re (in l0): 1 + floor(re).
  static int layersFor(double re);
  int layers() const { return m_layers; }

  /// Tank side along axis in l0 minus the interior points n: 0 when the side is a whole
  /// multiple of l0; otherwise the walls have that much more gap (in l0) between them, shared
  /// along x and y, at the ceiling along z.
  double sideMisfit(int axis) const;
  /// Extent of the fluid block along axis that the lattice leaves empty (in l0): the
  /// requested extent minus the whole l0-cubes that fit in it.
  double fluidShortfall(int axis) const;
  /// True when the fluid block reaches both walls of axis (it fills the side's columns).
  bool fluidSpansSide(int axis) const;
  /// One sentence for each side or fluid extent that misses the lattice by more than
  /// tolerance * l0, saying what the case gets instead and which spacing would fit (a fluid
  /// extent spanning a side that misses is covered by that side's sentence).
  std::vector<std::string> fitNotes(double tolerance = 0.1) const;

private:
  bool resolves(int axis) const;                ///< false for y in a 2D run
  int pointsAlong(int axis) const;              ///< lattice points along axis, walls included
  double coordinate(int axis, int index) const; ///< index from 0 over the whole axis
  int layerOf(int axis, int index) const;       ///< -1 for interior points

  double m_spacing;
  int m_layers;
  int m_dimensions; ///< 3, or 2: the x-z plane
  Vec3 m_side;
  std::array<int, 3> m_interior{};
  Vec3 m_offset; ///< shift of the interior points: half the side misfit along x and y, 0 along z
  Vec3 m_fluid_lo, m_fluid_hi;
};

} // namespace mps
