#pragma once
// PressureProbes: the case's named pressure probes (sensors on the tank walls).
//
// output.probe_mode wall (default) reads a probe like a wall-mounted sensor: the wetted
// first-layer wall particles of the wall the probe sits on (the nearest tank face) whose
// distance s from the probe point, measured in the wall's plane, is below the footprint radius
// R = output.probe_footprint * l0 (default 1 l0). Each one's pressure is carried from its
// centre (l0/2 behind the wall) to the probe point along the quasi-static gradient rho f,
//     P_w -> P_w + rho f(r_w) . (x_probe - r_w)      (never below 0 when P_w >= 0),
// and the probe reads their mean weighted by the hat 1 - s/R:
//     P_probe = sum_w (1 - s_w/R) P_w,probe / sum_w (1 - s_w/R).
// Wetted means that the wall particle solves the PPE (not surface, not dry): a surface or dry
// particle's P = 0 is a boundary condition, not a measured pressure, so it does not dilute the
// reading. No wetted particle in the footprint: the probe reads 0 (the sensor is dry).
//
// output.probe_mode sphere keeps the earlier volume average: the kernel-weighted mean pressure
// of the fluid and first-layer wall particles within a sphere of radius output.probe_radius l0,
//     P_probe = sum_j W_R(|r_j - x|) P_j / sum_j W_R(|r_j - x|)   (W of eq. 3, support R),
// surface particles counting with P = 0, dummies not at all.
//
// Each rank sums its owned particles; one reduction per sample.
#include "config/case_config.hpp"
#include "core/communicator.hpp"
#include "particles/particle_set.hpp"

#include <functional>
#include <string>
#include <vector>

namespace mps {

struct ProbeSettings {
  ProbeMode mode = ProbeMode::Wall;
  double footprint = 0.0; ///< m, probe_mode wall
  double radius = 0.0;    ///< m, probe_mode sphere
  Vec3 tank_size;
};

/// The quasi-static pressure gradient rho f at a point of the tank at rest (tank frame), Pa/m.
using QuasiStaticGradient = std::function<Vec3(const Vec3 &point)>;

class PressureProbes {
public:
  PressureProbes(const std::vector<Probe> &probes, const ProbeSettings &settings);

  std::size_t count() const { return m_probes.size(); }

  /// Probe pressures (Pa) from the owned particles of every rank; the same on all ranks.
  std::vector<double> sample(const ParticleSet &particles, const Communicator &comm,
                             const QuasiStaticGradient &gradient) const;

private:
  /// The tank face a probe sits on: its normal axis and the plane's coordinate on that axis.
  struct Face {
    int axis = 0;
    double plane = 0.0;
    bool behind(const Vec3 &p) const { return plane == 0.0 ? p[axis] < 0.0 : p[axis] > plane; }
  };
  static Face nearestFace(const Vec3 &point, const Vec3 &tank_size);
  /// Adds probe k's weighted sum and weight for particle i to sums[k], sums[np + k].
  void addWall(const ParticleSet &particles, std::size_t i, const QuasiStaticGradient &gradient,
               std::vector<double> &sums) const;
  void addSphere(const ParticleSet &particles, std::size_t i, std::vector<double> &sums) const;

  std::vector<Probe> m_probes;
  std::vector<Face> m_faces;
  ProbeSettings m_settings;
};

} // namespace mps
