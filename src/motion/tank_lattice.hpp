#pragma once
// TankLattice: the initial particle arrangement of a case in the tank frame.
//
// Per axis the coordinates are the interior points (i + 1/2) l0, i = 0 .. n-1, with
// n = floor(side / l0), and the wall layers k = 0 .. layers-1 at -(k + 1/2) l0 and
// side + (k + 1/2) l0. A point outside the interior on any axis is a wall point; its layer
// is the largest layer index over those axes: layer 0 is a Wall particle (pressure solved),
// deeper layers are Dummy particles (number density only). The wall surfaces lie at 0 and
// at the side length; when a side is no whole multiple of l0 the last interior point sits
// between l0/2 and 3 l0/2 from that wall (fitNotes() says so at start-up: fluid then crowds
// into the wider gap and is clamped at the wall plane). Fluid fills the interior points whose l0-cube
// lies inside the fluid box.
//
// Global ids number the full lattice (walls included) in x-fastest order, so they do not
// depend on how many ranks create the particles.
#include "config/case_config.hpp"
#include "particles/particle_set.hpp"

#include <array>
#include <functional>
#include <string>
#include <vector>

namespace mps {

class TankLattice {
public:
  explicit TankLattice(const CaseConfig &config);

  /// Box of all particle centres, walls included, widened by l0/2.
  Vec3 boundsLow() const;
  Vec3 boundsHigh() const;

  using Visitor = std::function<void(const Vec3 &position, ParticleKind kind, GlobalId id)>;
  /// Calls visit for every fluid, wall and dummy particle of the case, in global-id order.
  void forEachParticle(const Visitor &visit) const;

  /// Wall layers (1 pressure layer plus dummies) needed so that a first-layer wall particle
  /// has a full number density: 1 + floor(re_gradient).
  static int layersFor(double re_gradient);

  /// Tank side along axis in l0 minus the interior points n: 0 when the side is a whole
  /// multiple of l0; otherwise the far wall has that much more gap (in l0) than the near one.
  double sideMisfit(int axis) const;
  /// Extent of the fluid block along axis that the lattice leaves empty (in l0): the
  /// requested extent minus the whole l0-cubes that fit in it.
  double fluidShortfall(int axis) const;
  /// One sentence for each side or fluid extent that misses the lattice by more than
  /// tolerance * l0, saying what the case gets instead and which spacing would fit (a fluid
  /// extent spanning a side that misses is covered by that side's sentence).
  std::vector<std::string> fitNotes(double tolerance = 0.1) const;

private:
  double coordinate(int axis, int index) const; ///< index from 0 over the whole axis
  int layerOf(int axis, int index) const;       ///< -1 for interior points

  double m_spacing;
  int m_layers;
  Vec3 m_side;
  std::array<int, 3> m_interior{};
  Vec3 m_fluid_lo, m_fluid_hi;
};

} // namespace mps
