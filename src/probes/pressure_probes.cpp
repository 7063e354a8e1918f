#include "probes/pressure_probes.hpp"

#include "mps/kernel_weight.hpp"

#include <algorithm>
#include <cmath>

namespace mps {

PressureProbes::PressureProbes(const std::vector<Probe> &probes, const ProbeSettings &settings)
    : m_probes(probes), m_settings(settings) {
  for (const Probe &p : m_probes) m_faces.push_back(nearestFace(p.position, settings.tank_size));
}

PressureProbes::Face PressureProbes::nearestFace(const Vec3 &point, const Vec3 &tank_size) {
  Face face;
  double nearest = 1e300;
  for (int d = 0; d < 3; ++d)
    for (double plane : {0.0, tank_size[d]}) {
      const double distance = std::abs(point[d] - plane);
      if (distance < nearest) nearest = distance, face = Face{d, plane};
    }
  return face;
}

std::vector<double> PressureProbes::sample(const ParticleSet &particles, const Communicator &comm,
                                           const QuasiStaticGradient &gradient) const {
  const std::size_t np = m_probes.size();
  std::vector<double> sums(2 * np, 0.0); // [weighted pressure..., weight...]
  for (std::size_t i = 0; i < particles.ownedCount(); ++i) {
    if (!particles.solvesPressure(i)) continue;
    if (m_settings.mode == ProbeMode::Wall)
      addWall(particles, i, gradient, sums);
    else
      addSphere(particles, i, sums);
  }
  sums = comm.sum(sums);
  std::vector<double> out(np, 0.0);
  for (std::size_t k = 0; k < np; ++k) out[k] = sums[np + k] > 0 ? sums[k] / sums[np + k] : 0.0;
  return out;
}

void PressureProbes::addWall(const ParticleSet &particles, std::size_t i, const QuasiStaticGradient &gradient,
                             std::vector<double> &sums) const {
  if (particles.kind()[i] != ParticleKind::Wall || particles.surface()[i]) return; // dry or surface: no reading
  const Vec3 &r = particles.position()[i];
  const std::size_t np = m_probes.size();
  for (std::size_t k = 0; k < np; ++k) {
    if (!m_faces[k].behind(r)) continue;
    Vec3 offset = m_probes[k].position - r;
    const double normal = offset[m_faces[k].axis];
    offset[m_faces[k].axis] = 0.0;
    const double s = norm(offset);
    if (s >= m_settings.footprint) continue;
    offset[m_faces[k].axis] = normal;
    const double p = particles.pressure()[i];
    const double carried = p + dot(gradient(r), offset);
    const double weight = 1.0 - s / m_settings.footprint;
    sums[k] += weight * (p >= 0 ? std::max(0.0, carried) : carried);
    sums[np + k] += weight;
  }
}

void PressureProbes::addSphere(const ParticleSet &particles, std::size_t i, std::vector<double> &sums) const {
  const KernelWeight w{m_settings.radius};
  const double r2max = m_settings.radius * m_settings.radius;
  const std::size_t np = m_probes.size();
  for (std::size_t k = 0; k < np; ++k) {
    const double r2 = norm2(particles.position()[i] - m_probes[k].position);
    if (r2 >= r2max) continue;
    const double wk = w(std::sqrt(r2));
    sums[k] += wk * particles.pressure()[i];
    sums[np + k] += wk;
  }
}

} // namespace mps
