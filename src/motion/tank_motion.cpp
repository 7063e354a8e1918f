#include "motion/tank_motion.hpp"

#include <cmath>

namespace mps {

namespace {

/// value, first and second time derivative of amplitude * sin(omega t + phase)
CubicSpline::Point harmonic(const DofMotion &m, double t) {
  const double s = std::sin(m.omega * t + m.phase), c = std::cos(m.omega * t + m.phase);
  return {m.amplitude * s, m.amplitude * m.omega * c, -m.amplitude * m.omega * m.omega * s};
}

} // namespace

Mat3 rotationFromEuler(double roll, double pitch, double yaw) {
  const double cr = std::cos(roll), sr = std::sin(roll), cp = std::cos(pitch), sp = std::sin(pitch);
  const double cy = std::cos(yaw), sy = std::sin(yaw);
  Mat3 rx, ry, rz;
  rx.a = {1, 0, 0, 0, cr, -sr, 0, sr, cr};
  ry.a = {cp, 0, sp, 0, 1, 0, -sp, 0, cp};
  rz.a = {cy, -sy, 0, sy, cy, 0, 0, 0, 1};
  return rz * (ry * rx);
}

TankMotion::TankMotion(const MotionConfig &motion, double gravity)
    : m_motion(motion), m_gravity_earth{0, 0, -gravity}, m_translates(motion.translates()),
      m_rotates(motion.rotates()) {
  for (int d = 0; d < kDofCount; ++d)
    if (motion.fromTable(d)) m_splines[d].emplace(motion.table.time, motion.table.value[d]);
}

CubicSpline::Point TankMotion::dofAt(int d, double t) const {
  return m_splines[d] ? m_splines[d]->at(t) : harmonic(m_motion.dof[d], t);
}

TankKinematics TankMotion::at(double t) const {
  TankKinematics k;
  k.time = t;
  CubicSpline::Point h[kDofCount];
  for (int d = 0; d < kDofCount; ++d) h[d] = dofAt(d, t);
  k.translation = {h[0].value, h[1].value, h[2].value};
  k.acceleration_earth = {h[0].acceleration, h[1].acceleration, h[2].acceleration};

  const double phi = h[3].value, theta = h[4].value, psi = h[5].value;
  const double dphi = h[3].rate, dtheta = h[4].rate, dpsi = h[5].rate;
  const double ddphi = h[3].acceleration, ddtheta = h[4].acceleration, ddpsi = h[5].acceleration;
  k.euler_angles = {phi, theta, psi};
  k.rotation = rotationFromEuler(phi, theta, psi);
  const Mat3 to_tank = transpose(k.rotation);
  k.gravity_tank = to_tank * m_gravity_earth;
  k.acceleration_tank = to_tank * k.acceleration_earth;

  // Angular velocity in tank axes for R = Rz(psi) Ry(theta) Rx(phi), and its time derivative.
  const double sf = std::sin(phi), cf = std::cos(phi), st = std::sin(theta), ct = std::cos(theta);
  k.angular_velocity = {dphi - dpsi * st, dtheta * cf + dpsi * ct * sf, -dtheta * sf + dpsi * ct * cf};
  k.angular_acceleration = {
      ddphi - ddpsi * st - dpsi * ct * dtheta,
      ddtheta * cf - dtheta * sf * dphi + ddpsi * ct * sf - dpsi * st * dtheta * sf + dpsi * ct * cf * dphi,
      -ddtheta * sf - dtheta * cf * dphi + ddpsi * ct * cf - dpsi * st * dtheta * cf - dpsi * ct * sf * dphi};
  return k;
}

Vec3 TankMotion::toEarth(const TankKinematics &k, const Vec3 &r) const {
  return m_motion.center + k.translation + k.rotation * (r - m_motion.center);
}

} // namespace mps
