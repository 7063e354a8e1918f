#pragma once
// WaveGauges: the case's wave-elevation gauges (case key gauges.NAME: [x, y], tank frame).
//
// A gauge reads the free-surface height above the tank bottom at (x, y), along the tank's z axis:
//     eta = max { z_i : fluid particle i with (x_i - x)^2 + (y_i - y)^2 < R^2 } + l0 / 2,
// the top of the highest fluid particle in a vertical column of radius R = output.gauge_radius l0
// (default 1.5; a particle
// stands for a cube of side l0, so its top is l0/2 above its centre). A column without fluid
// reads 0 (dry bottom).
// Accuracy: exact for the still lattice block (top particle centres at d - l0/2). In motion the
// reading follows the surface particles, which are disordered by up to about l0/2; on a surface
// of slope s it reads high by up to R |s| (the highest particle anywhere in the column), and a
// detached droplet or a jet above the column counts too (a spike, not filtered). A gauge within
// R of a wall sees the run-up film on it.
// When: sampled with the pressure probes; each rank scans its owned fluid particles, one max
// reduction per sample.
#include "config/case_config.hpp"
#include "core/communicator.hpp"
#include "particles/particle_set.hpp"

#include <vector>

namespace mps {

class WaveGauges {
public:
  /// \param gauges the case's gauges
  /// \param spacing l0 (m)
  /// \param column_radius R in units of l0 (output.gauge_radius)
  WaveGauges(const std::vector<Gauge> &gauges, double spacing, double column_radius);

  std::size_t count() const { return m_gauges.size(); }

  /// Elevations (m above the tank bottom) from the owned particles of every rank; the same on all ranks.
  std::vector<double> sample(const ParticleSet &particles, const Communicator &comm) const;

private:
  std::vector<Gauge> m_gauges;
  double m_half_spacing;
  double m_radius; ///< m
};

} // namespace mps
