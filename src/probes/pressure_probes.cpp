#include "probes/pressure_probes.hpp"

#include "mps/kernel_weight.hpp"

namespace mps {

PressureProbes::PressureProbes(const std::vector<Probe> &probes, double radius) : m_probes(probes), m_radius(radius) {}

std::vector<double> PressureProbes::sample(const ParticleSet &particles, const Communicator &comm) const {
  const KernelWeight w{m_radius};
  const std::size_t np = m_probes.size();
  std::vector<double> sums(2 * np, 0.0); // [weighted pressure..., weight...]
  const auto &x = particles.position();
  const auto &p = particles.pressure();
  const double r2max = m_radius * m_radius;
  for (std::size_t i = 0; i < particles.ownedCount(); ++i) {
    if (!particles.solvesPressure(i)) continue;
    for (std::size_t k = 0; k < np; ++k) {
      const double r2 = norm2(x[i] - m_probes[k].position);
      if (r2 >= r2max) continue;
      const double wk = w(std::sqrt(r2));
      sums[k] += wk * p[i];
      sums[np + k] += wk;
    }
  }
  sums = comm.sum(sums);
  std::vector<double> out(np, 0.0);
  for (std::size_t k = 0; k < np; ++k) out[k] = sums[np + k] > 0 ? sums[k] / sums[np + k] : 0.0;
  return out;
}

} // namespace mps
