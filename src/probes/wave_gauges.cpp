#include "probes/wave_gauges.hpp"

#include <algorithm>
#include <limits>

namespace mps {

WaveGauges::WaveGauges(const std::vector<Gauge> &gauges, double spacing, double column_radius)
    : m_gauges(gauges), m_half_spacing(0.5 * spacing), m_radius(column_radius * spacing) {}

std::vector<double> WaveGauges::sample(const ParticleSet &particles, const Communicator &comm) const {
  constexpr double kNone = -std::numeric_limits<double>::max();
  std::vector<double> highest(m_gauges.size(), kNone);
  const auto &x = particles.position();
  const double r2max = m_radius * m_radius;
  for (std::size_t i = 0; i < particles.ownedCount(); ++i) {
    if (!particles.isFluid(i)) continue;
    for (std::size_t k = 0; k < m_gauges.size(); ++k) {
      const double dx = x[i].x - m_gauges[k].x, dy = x[i].y - m_gauges[k].y;
      if (dx * dx + dy * dy < r2max) highest[k] = std::max(highest[k], x[i].z);
    }
  }
  highest = comm.max(highest);
  std::vector<double> out(m_gauges.size(), 0.0);
  for (std::size_t k = 0; k < m_gauges.size(); ++k)
    if (highest[k] > kNone) out[k] = highest[k] + m_half_spacing;
  return out;
}

} // namespace mps
