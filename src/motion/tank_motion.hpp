#pragma once
// TankMotion: the prescribed 6-DOF motion of the tank and the inertial body force it causes in
// the tank-fixed frame in which mpslosh solves (ARCHITECTURE.md, "Tank frame").
//
// Earth position of a tank-frame point r:  X(t) = c + T(t) + R(t) (r - c), with c the rotation
// centre, T = (surge, sway, heave) in the earth frame and R = Rz(yaw) Ry(pitch) Rx(roll).
// In the tank frame a fluid particle then feels, besides pressure and viscosity,
//   f = R^T g  -  R^T T''  -  alpha x (r - c)  -  2 omega x u  -  omega x (omega x (r - c)),
// gravity, translational, Euler, Coriolis and centrifugal terms, with omega and alpha the
// tank's angular velocity and acceleration in tank axes.
//
// Each DOF is either the harmonic amplitude sin(omega t + phase) of the case or, when motion.file
// has a column for it, the not-a-knot cubic spline through that column's samples (CubicSpline):
// velocities and accelerations are the spline's derivatives, continuous in time (C2). The file's
// samples are used as they are; smoothing noisy measurements is the job of the script that
// writes the file (e.g. scripts/make_spheric10_motion.py).
#include "config/case_config.hpp"
#include "core/vec3.hpp"
#include "motion/cubic_spline.hpp"

#include <array>
#include <optional>

namespace mps {

/// The tank's state at one instant, in the terms the body force needs.
struct TankKinematics {
  double time = 0.0;
  Mat3 rotation;             ///< R: tank axes to earth axes
  Vec3 translation;          ///< T, earth frame
  Vec3 acceleration_earth;   ///< T'', earth frame
  Vec3 gravity_tank;         ///< R^T g
  Vec3 acceleration_tank;    ///< R^T T''
  Vec3 angular_velocity;     ///< omega, tank axes
  Vec3 angular_acceleration; ///< alpha, tank axes
  Vec3 euler_angles;         ///< roll, pitch, yaw (rad)
};

class TankMotion {
public:
  TankMotion(const MotionConfig &motion, double gravity);

  TankKinematics at(double time) const;
  bool translates() const { return m_translates; }
  bool rotates() const { return m_rotates; }
  const Vec3 &center() const { return m_motion.center; }

  /// Body force per unit mass on a particle at tank-frame position r with velocity u;
  /// terms the case does not need (no rotation: no rotational terms) are not evaluated.
  Vec3 bodyForce(const TankKinematics &k, const Vec3 &r, const Vec3 &u) const {
    Vec3 f = k.gravity_tank;
    if (m_translates) f -= k.acceleration_tank;
    if (m_rotates) {
      const Vec3 arm = r - m_motion.center;
      f -= cross(k.angular_acceleration, arm);
      f -= 2.0 * cross(k.angular_velocity, u);
      f -= cross(k.angular_velocity, cross(k.angular_velocity, arm));
    }
    return f;
  }

  /// Earth-frame position of a tank-frame point.
  Vec3 toEarth(const TankKinematics &k, const Vec3 &r) const;

private:
  /// value, rate and acceleration of DOF d at time t
  CubicSpline::Point dofAt(int d, double t) const;

  MotionConfig m_motion;
  std::array<std::optional<CubicSpline>, kDofCount> m_splines; ///< DOFs from motion.file
  Vec3 m_gravity_earth;
  bool m_translates, m_rotates;
};

/// R = Rz(yaw) Ry(pitch) Rx(roll).
Mat3 rotationFromEuler(double roll, double pitch, double yaw);

} // namespace mps
