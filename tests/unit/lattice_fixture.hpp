#pragma once
// Test fixtures: a case of a small tank and its full particle set on one rank, plus a plain
// cubic lattice block (no walls) for operator tests.
#include "config/case_config.hpp"
#include "motion/tank_lattice.hpp"
#include "mps/free_surface.hpp"
#include "mps/mps_operators.hpp"
#include "neighbor/neighbor_list.hpp"
#include "particles/particle_set.hpp"

#include <cmath>
#include <vector>

namespace mps::test {

/// A 0.4 x 0.2 x 0.3 m tank, every other key at the key table's default.
inline CaseConfig smallTank(double spacing = 0.01, double depth = 0.1) {
  CaseConfig c = defaultCaseConfig();
  c.tank_size = {0.4, 0.2, 0.3};
  c.fluid_lo = {0, 0, 0};
  c.fluid_hi = {0.4, 0.2, depth};
  c.spacing = spacing;
  c.dt = 1e-3;
  c.time_end = 1.0;
  return c;
}

inline ParticleSet tankParticles(const CaseConfig &c) {
  ParticleSet particles;
  TankLattice(c).forEachParticle([&](const Vec3 &p, ParticleKind kind, GlobalId id) { particles.addOwned(p, kind, id); });
  return particles;
}

/// Cubic lattice of (2 half + 1)^3 points of spacing l0 centred on the origin; index of the centre.
inline std::vector<Vec3> latticeBlock(double spacing, int half, std::size_t &centre) {
  std::vector<Vec3> x;
  for (int k = -half; k <= half; ++k)
    for (int j = -half; j <= half; ++j)
      for (int i = -half; i <= half; ++i) {
        if (i == 0 && j == 0 && k == 0) centre = x.size();
        x.push_back({i * spacing, j * spacing, k * spacing});
      }
  return x;
}

/// Square lattice of (2 half + 1)^2 points of spacing l0 in the x-z plane (y = 0) centred on
/// the origin, as a 2D run lays out the fluid; index of the centre.
inline std::vector<Vec3> planeLatticeBlock(double spacing, int half, std::size_t &centre) {
  std::vector<Vec3> x;
  for (int k = -half; k <= half; ++k)
    for (int i = -half; i <= half; ++i) {
      if (i == 0 && k == 0) centre = x.size();
      x.push_back({i * spacing, 0.0, k * spacing});
    }
  return x;
}

inline NeighborList neighborsOf(const std::vector<Vec3> &x, double wide, double narrow) {
  NeighborList list;
  buildNeighborList(x, x.size(), wide, narrow, nullptr, list);
  return list;
}

/// The free-surface thresholds of the mps.surface_* keys' defaults.
inline FreeSurfaceCriterion defaultSurfaceCriterion() {
  const MpsParameters m = defaultCaseConfig().mps;
  return {m.surface_low, m.surface_high, m.surface_asymmetry};
}

/// Free-surface flags of all particles of a single-rank set, as TimeStepper sets them
/// (`complete_rows`: mps.surface_condition completed or half_layer; wallSurfaceFlag).
inline void classifyAll(ParticleSet &particles, const MpsOperators &ops, const NeighborList &list,
                        const Vec3 &tank_size, bool complete_rows = false) {
  auto &surface = particles.surface();
  for (std::size_t i = 0; i < particles.ownedCount(); ++i)
    if (particles.isFluid(i))
      surface[i] = classifyFluid(ops, defaultSurfaceCriterion(), particles.position(), particles.kind(), list.narrow(), i,
                                 tank_size).surface;
  for (std::size_t i = 0; i < particles.ownedCount(); ++i)
    if (particles.kind()[i] == ParticleKind::Wall) {
      const SurfaceState s =
          classifyWall(ops, particles.position(), particles.kind(), surface, list.narrow(), list.wide, i, tank_size);
      surface[i] = wallSurfaceFlag(s, complete_rows);
    }
}

} // namespace mps::test
