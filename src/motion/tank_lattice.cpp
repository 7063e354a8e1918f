#include "motion/tank_lattice.hpp"

#include <algorithm>
#include <cmath>

namespace mps {

int TankLattice::layersFor(double re_gradient) { return 1 + static_cast<int>(std::floor(re_gradient)); }

TankLattice::TankLattice(const CaseConfig &config)
    : m_spacing(config.spacing), m_layers(layersFor(config.mps.re_gradient)), m_side(config.tank_size),
      m_fluid_lo(config.fluid_lo), m_fluid_hi(config.fluid_hi) {
  for (int d = 0; d < 3; ++d) m_interior[d] = std::max(1, static_cast<int>(std::floor(m_side[d] / m_spacing + 1e-6)));
}

Vec3 TankLattice::boundsLow() const {
  const double w = m_layers * m_spacing;
  return {-w, -w, -w};
}

Vec3 TankLattice::boundsHigh() const {
  const double w = m_layers * m_spacing;
  return {m_side.x + w, m_side.y + w, m_side.z + w};
}

double TankLattice::coordinate(int axis, int index) const {
  const int i = index - m_layers;
  if (i < 0) return (i + 0.5) * m_spacing;
  if (i < m_interior[axis]) return (i + 0.5) * m_spacing;
  return m_side[axis] + (i - m_interior[axis] + 0.5) * m_spacing;
}

int TankLattice::layerOf(int axis, int index) const {
  const int i = index - m_layers;
  if (i < 0) return -i - 1;
  if (i < m_interior[axis]) return -1;
  return i - m_interior[axis];
}

void TankLattice::forEachParticle(const Visitor &visit) const {
  std::array<int, 3> total{};
  for (int d = 0; d < 3; ++d) total[d] = m_interior[d] + 2 * m_layers;
  const double eps = 1e-9 * m_spacing;
  for (int k = 0; k < total[2]; ++k)
    for (int j = 0; j < total[1]; ++j)
      for (int i = 0; i < total[0]; ++i) {
        const std::array<int, 3> index{i, j, k};
        int layer = -1;
        Vec3 p;
        for (int d = 0; d < 3; ++d) {
          layer = std::max(layer, layerOf(d, index[d]));
          p[d] = coordinate(d, index[d]);
        }
        const GlobalId id = (static_cast<GlobalId>(k) * total[1] + j) * total[0] + i;
        if (layer == 0) {
          visit(p, ParticleKind::Wall, id);
        } else if (layer > 0) {
          visit(p, ParticleKind::Dummy, id);
        } else {
          bool inside = true;
          const double h = 0.5 * m_spacing;
          for (int d = 0; d < 3; ++d)
            inside = inside && p[d] - h >= m_fluid_lo[d] - eps && p[d] + h <= m_fluid_hi[d] + eps;
          if (inside) visit(p, ParticleKind::Fluid, id);
        }
      }
}

} // namespace mps
