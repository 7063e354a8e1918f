// Prescribed 6-DOF motion: kinematics against analytic values and finite differences.
#include "motion/tank_motion.hpp"

#include <catch2/catch.hpp>

#include <cmath>

using namespace mps;

namespace {
MotionConfig sixDof() {
  MotionConfig m;
  const double deg = M_PI / 180;
  const double amplitude[6] = {0.02, 0.02, 0.005, 4 * deg, 4 * deg, 2 * deg};
  for (int d = 0; d < 6; ++d) m.dof[d] = {amplitude[d], 4.49, 0.3 * d};
  m.center = {0.4, 0.175, 0.25};
  return m;
}
Mat3 skewOf(const Mat3 &rt_dr) { return rt_dr; }
} // namespace

TEST_CASE("pure surge: inertial force is minus the tank acceleration", "[motion]") {
  MotionConfig m;
  m.dof[0] = {0.0575, 4.49, 0.0};
  const TankMotion motion(m, 9.81);
  CHECK(motion.translates());
  CHECK_FALSE(motion.rotates());
  const double t = 0.37;
  const TankKinematics k = motion.at(t);
  const Vec3 f = motion.bodyForce(k, {0.1, 0.1, 0.1}, {1, 2, 3});
  CHECK(f.x == Approx(0.0575 * 4.49 * 4.49 * std::sin(4.49 * t)));
  CHECK(f.y == 0.0);
  CHECK(f.z == Approx(-9.81));
}

TEST_CASE("angular velocity and acceleration match finite differences of the rotation", "[motion]") {
  const TankMotion motion(sixDof(), 9.81);
  const double t = 0.83, h = 1e-5;
  const TankKinematics k = motion.at(t), kp = motion.at(t + h), km = motion.at(t - h);
  // R^T dR/dt = [omega]x in tank axes
  Mat3 dr;
  for (int i = 0; i < 9; ++i) dr.a[i] = (kp.rotation.a[i] - km.rotation.a[i]) / (2 * h);
  const Mat3 w = skewOf(transpose(k.rotation) * dr);
  CHECK(w(2, 1) == Approx(k.angular_velocity.x).margin(1e-8));
  CHECK(w(0, 2) == Approx(k.angular_velocity.y).margin(1e-8));
  CHECK(w(1, 0) == Approx(k.angular_velocity.z).margin(1e-8));
  for (int d = 0; d < 3; ++d)
    CHECK((kp.angular_velocity[d] - km.angular_velocity[d]) / (2 * h) == Approx(k.angular_acceleration[d]).margin(1e-7));
}

TEST_CASE("rotated gravity keeps its magnitude; the centre of rotation does not move", "[motion]") {
  const TankMotion motion(sixDof(), 9.81);
  const TankKinematics k = motion.at(1.234);
  CHECK(norm(k.gravity_tank) == Approx(9.81));
  const Vec3 c = motion.toEarth(k, motion.center());
  CHECK(norm(c - (motion.center() + k.translation)) < 1e-14);
}
