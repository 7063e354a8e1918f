#include "motion/tank_lattice.hpp"

#include "core/dimensions.hpp"

#include <algorithm>
#include <cmath>
#include <cstdio>

namespace mps {

int TankLattice::layersFor(double re) { return 1 + static_cast<int>(std::floor(re)); }

TankLattice::TankLattice(const CaseConfig &config)
    : m_spacing(config.spacing), m_layers(layersFor(std::max(config.mps.re_gradient, config.mps.re_laplacian))),
      m_dimensions(config.dimensions), m_side(config.tank_size), m_fluid_lo(config.fluid_lo),
      m_fluid_hi(config.fluid_hi) {
  for (int d = 0; d < 3; ++d) {
    m_interior[d] = resolves(d) ? std::max(1, static_cast<int>(std::floor(m_side[d] / m_spacing + 1e-6))) : 1;
    // x and y: the misfit is shared by the two walls; z: the fluid stands on the floor
    m_offset[d] = d < 2 ? 0.5 * sideMisfit(d) * m_spacing : 0.0;
  }
}

bool TankLattice::resolves(int axis) const { return resolvesAxis(m_dimensions, axis); }

int TankLattice::pointsAlong(int axis) const { return resolves(axis) ? m_interior[axis] + 2 * m_layers : 1; }

Vec3 TankLattice::boundsLow() const {
  const double w = m_layers * m_spacing;
  return {-w, resolves(1) ? -w : 0.5 * m_side.y, -w};
}

Vec3 TankLattice::boundsHigh() const {
  const double w = m_layers * m_spacing;
  return {m_side.x + w, resolves(1) ? m_side.y + w : 0.5 * m_side.y, m_side.z + w};
}

double TankLattice::coordinate(int axis, int index) const {
  if (!resolves(axis)) return 0.5 * m_side[axis]; // the plane of a 2D run: CaseConfig::planeY()
  const int i = index - m_layers;
  if (i < 0) return (i + 0.5) * m_spacing;
  if (i < m_interior[axis]) return (i + 0.5) * m_spacing + m_offset[axis];
  return m_side[axis] + (i - m_interior[axis] + 0.5) * m_spacing;
}

int TankLattice::layerOf(int axis, int index) const {
  if (!resolves(axis)) return -1;
  const int i = index - m_layers;
  if (i < 0) return -i - 1;
  if (i < m_interior[axis]) return -1;
  return i - m_interior[axis];
}

double TankLattice::sideMisfit(int axis) const {
  return resolves(axis) ? m_side[axis] / m_spacing - m_interior[axis] : 0.0;
}

bool TankLattice::fluidSpansSide(int axis) const {
  return m_fluid_lo[axis] <= 0 && m_fluid_hi[axis] >= m_side[axis] * (1 - 1e-12);
}

double TankLattice::fluidShortfall(int axis) const {
  if (!resolves(axis)) return 0.0;
  const double eps = 1e-6;
  const double first = std::ceil((m_fluid_lo[axis] - m_offset[axis]) / m_spacing - eps);
  const double end =
      std::min<double>(m_interior[axis], std::floor((m_fluid_hi[axis] - m_offset[axis]) / m_spacing + eps));
  const double filled = std::max(0.0, end - first);
  return (m_fluid_hi[axis] - m_fluid_lo[axis]) / m_spacing - filled;
}

std::vector<std::string> TankLattice::fitNotes(double tolerance) const {
  static const char *side_name[3] = {"length", "width", "height"};
  std::vector<std::string> notes;
  char line[320];
  for (int d = 0; d < 3; ++d) {
    const double misfit = sideMisfit(d);
    if (misfit <= tolerance) continue;
    const int n = m_interior[d];
    if (d < 2)
      std::snprintf(line, sizeof line,
                    "tank %s %g m is %.2f l0, no whole number: each wall layer along %c is %.2f l0 from the nearest "
                    "interior point instead of 1 (l0 = %.6g or %.6g m fits)",
                    side_name[d], m_side[d], n + misfit, "xyz"[d], 1 + 0.5 * misfit, m_side[d] / (n + 1),
                    m_side[d] / n);
    else
      std::snprintf(line, sizeof line,
                    "tank %s %g m is %.2f l0, no whole number: the wall layer beyond %c = %g m is %.2f l0 from the "
                    "last interior point instead of 1 (l0 = %.6g or %.6g m fits)",
                    side_name[d], m_side[d], n + misfit, "xyz"[d], m_side[d], 1 + misfit, m_side[d] / (n + 1),
                    m_side[d] / n);
    std::string note = line;
    if (d < 2 && fluidSpansSide(d)) {
      // n fluid columns fill a side of n + misfit l0: once the water spreads to the walls the
      // still level is lower by depth * misfit / (n + misfit)
      const double depth = m_fluid_hi[2] - m_fluid_lo[2];
      std::snprintf(line, sizeof line,
                    "; the fluid spans it with %d columns, %.1f %% less water than the side holds: the still level "
                    "settles about %.3g m lower",
                    n, 100.0 * misfit / (n + misfit), depth * misfit / (n + misfit));
      note += line;
    }
    notes.push_back(note);
  }
  for (int d = 0; d < 3; ++d) {
    const double shortfall = fluidShortfall(d);
    if (shortfall <= tolerance || (fluidSpansSide(d) && sideMisfit(d) > tolerance)) continue; // said above
    const double extent = m_fluid_hi[d] - m_fluid_lo[d];
    std::snprintf(line, sizeof line,
                  "fluid extent along %c of %g m holds %.0f particle layers, %g m: %.1f %% less fluid than asked",
                  "xyz"[d], extent, extent / m_spacing - shortfall, extent - shortfall * m_spacing,
                  100.0 * shortfall * m_spacing / extent);
    notes.emplace_back(line);
  }
  return notes;
}

LatticeCounts TankLattice::count() const {
  std::int64_t interior = 1, first_shell = 1, all = 1, fluid = 1;
  const double eps = 1e-9 * m_spacing, h = 0.5 * m_spacing;
  for (int d = 0; d < 3; ++d) {
    if (!resolves(d)) continue; // one point, no walls along it
    const std::int64_t n = m_interior[d];
    interior *= n;
    first_shell *= n + 2;
    all *= n + 2 * m_layers;
    std::int64_t inside = 0; // the same test as forEachParticle's, along one axis
    for (int i = 0; i < n; ++i) {
      const double p = coordinate(d, i + m_layers);
      inside += p - h >= m_fluid_lo[d] - eps && p + h <= m_fluid_hi[d] + eps ? 1 : 0;
    }
    fluid *= inside;
  }
  return {fluid, first_shell - interior, all - first_shell};
}

void TankLattice::forEachParticle(const Visitor &visit) const {
  std::array<int, 3> total{};
  for (int d = 0; d < 3; ++d) total[d] = pointsAlong(d);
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
            inside = inside && (!resolves(d) || (p[d] - h >= m_fluid_lo[d] - eps && p[d] + h <= m_fluid_hi[d] + eps));
          if (inside) visit(p, ParticleKind::Fluid, id);
        }
      }
}

} // namespace mps
