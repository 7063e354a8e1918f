#pragma once
// PressureProbes: the case's named pressure probes (sensors on the tank walls).
//
// A probe reads the kernel-weighted mean pressure of the fluid and first-layer wall particles
// within a sphere of radius R = output.probe_radius * l0 (default 2.1 l0) around its point:
//     P_probe = sum_j W_R(|r_j - x|) P_j / sum_j W_R(|r_j - x|),
// with W_R the kernel of eq. (3) at support R, so particles enter and leave the average
// smoothly. Surface particles count with P = 0; dummies, which carry no pressure, do not count.
// A probe on a wall so sees the wall particles' pressure and that of the fluid next to them.
// An empty sphere reads 0. Each rank sums its owned particles; one reduction per sample.
#include "config/case_config.hpp"
#include "core/communicator.hpp"
#include "particles/particle_set.hpp"

#include <string>
#include <vector>

namespace mps {

class PressureProbes {
public:
  PressureProbes(const std::vector<Probe> &probes, double radius);

  std::size_t count() const { return m_probes.size(); }

  /// Probe pressures (Pa) from the owned particles of every rank; the same on all ranks.
  std::vector<double> sample(const ParticleSet &particles, const Communicator &comm) const;

private:
  std::vector<Probe> m_probes;
  double m_radius;
};

} // namespace mps
