// Prescribed 6-DOF motion: kinematics against analytic values and finite differences; motion
// from a time-series file against the function it samples, and the errors of bad files.
#include "config/motion_table.hpp"
#include "core/error.hpp"
#include "motion/tank_motion.hpp"

#include <catch2/catch.hpp>

#include <algorithm>
#include <cmath>
#include <filesystem>
#include <fstream>
#include <sstream>
#include <string>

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

TEST_CASE("surge, heave and pitch keep a 2D run in its x-z plane: the body force has no y part", "[motion][plane]") {
  // a 2D run's particles stand at y = width / 2 with zero y-velocity; any y force, however
  // small, would move them off the plane (the operators see no y neighbours)
  MotionConfig m;
  m.dof[0] = {0.032, 4.8, 0.3};
  m.dof[2] = {0.005, 4.8, 1.1};
  m.dof[4] = {4 * M_PI / 180, 3.27, 0.7};
  m.center = {0.45, 0.031, 0.2};
  const TankMotion motion(m, 9.81);
  for (double t : {0.0, 0.37, 1.9, 7.3}) {
    const TankKinematics k = motion.at(t);
    for (const Vec3 &r : {Vec3{0.0, 0.031, 0.0}, Vec3{0.9, 0.031, 0.5}, Vec3{0.123, 0.031, 0.0456}}) {
      const Vec3 f = motion.bodyForce(k, r, {0.7, 0.0, -1.3});
      CHECK(f.y == 0.0);
      CHECK(std::abs(f.z) > 1.0);
    }
  }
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

// ---- prescribed motion from a time-series file (motion.file) ----

namespace {

/// Writes `text` to a fresh file in the temporary folder and returns its path.
std::string writeTempFile(const std::string &name, const std::string &text) {
  const std::string path = (std::filesystem::temp_directory_path() / ("mpslosh_test_" + name)).string();
  std::ofstream(path) << text;
  return path;
}

/// A motion file with columns time, surge (a sin(w t), m) and pitch (b sin(w t), deg) sampled every h.
std::string sampledSineFile(double a, double b_deg, double w, double h, double t_end) {
  std::ostringstream s;
  s.precision(17);
  s << "# a sin(w t) test file\ntime,surge,pitch\n";
  for (int i = 0; i * h <= t_end + 1e-12; ++i)
    s << i * h << "," << a * std::sin(w * i * h) << "," << b_deg * std::sin(w * i * h) << "\n";
  return writeTempFile("sine.csv", s.str());
}

std::string errorReading(const std::string &name, const std::string &text) {
  try {
    readMotionTable(writeTempFile(name, text));
  } catch (const ConfigError &e) {
    return e.what();
  }
  return "no error";
}

} // namespace

TEST_CASE("a motion file sampled from a sin(w t) gives its position, velocity and acceleration", "[motion]") {
  // 200 Hz samples of a = 0.05 m, 4 deg at 4.49 rad/s (w h = 0.022). The cubic spline's errors are
  // O((w h)^4) in position, O((w h)^3) in velocity and O((w h)^2) in acceleration. Measured, relative
  // to the amplitudes a, a w, a w^2: 5.5e-9, 1.0e-6, and 2.3e-4 (in the end intervals; 4.2e-5 =
  // (w h)^2 / 12 from the third sample on). Tolerances: about 10 times those.
  const double a = 0.05, b = 4.0, w = 4.49, h = 0.005, t_end = 3.0, deg = M_PI / 180;
  MotionConfig m;
  m.table = readMotionTable(sampledSineFile(a, b, w, h, t_end));
  REQUIRE(m.table.time.size() == 601);
  CHECK(m.fromTable(static_cast<int>(Dof::Surge)));
  CHECK(m.fromTable(static_cast<int>(Dof::Pitch)));
  CHECK_FALSE(m.fromTable(static_cast<int>(Dof::Roll)));
  m.center = {0.4, 0.175, 0.25};
  const TankMotion motion(m, 9.81);
  const CubicSpline surge(m.table.time, m.table.value[static_cast<int>(Dof::Surge)]); // its velocity
  CHECK(motion.translates());
  CHECK(motion.rotates());
  double position = 0, velocity = 0, acceleration = 0, acceleration_inner = 0, pitch = 0, pitch_rate = 0;
  for (double t = 0; t <= t_end; t += 0.0007) {
    const TankKinematics k = motion.at(t);
    const double s = std::sin(w * t), c = std::cos(w * t);
    position = std::max(position, std::fabs(k.translation.x - a * s) / a);
    velocity = std::max(velocity, std::fabs(surge.at(t).rate - a * w * c) / (a * w));
    const double acc_error = std::fabs(k.acceleration_earth.x + a * w * w * s) / (a * w * w);
    acceleration = std::max(acceleration, acc_error);
    if (t > 2 * h && t < t_end - 2 * h) acceleration_inner = std::max(acceleration_inner, acc_error);
    pitch = std::max(pitch, std::fabs(k.euler_angles.y - b * deg * s) / (b * deg));
    pitch_rate = std::max(pitch_rate, std::fabs(k.angular_velocity.y - b * deg * w * c) / (b * deg * w));
  }
  CHECK(position < 1e-7);
  CHECK(velocity < 1e-5);
  CHECK(acceleration < 2e-3);
  CHECK(acceleration_inner < 4e-4);
  CHECK(pitch < 1e-7);
  CHECK(pitch_rate < 1e-5);
}

TEST_CASE("a bad motion file is a one-line ConfigError naming the file and line", "[motion]") {
  CHECK_THAT(errorReading("unknown.csv", "time,surge,wobble\n0,0,0\n"),
             Catch::Contains("unknown.csv:1: unknown column 'wobble'"));
  CHECK_THAT(errorReading("notime.csv", "surge,sway\n0,0\n"), Catch::Contains("notime.csv:1: no 'time' column"));
  CHECK_THAT(errorReading("twice.csv", "time surge surge\n"),
             Catch::Contains("twice.csv:1: column 'surge' appears twice"));
  CHECK_THAT(errorReading("order.csv", "# comment\ntime;roll\n0;0\n0.1;1\n0.1;2\n0.3;3\n"),
             Catch::Contains("order.csv:5: time 0.1 does not increase"));
  CHECK_THAT(errorReading("nan.csv", "time\tyaw\n0\t0\n0.1\tabc\n"),
             Catch::Contains("nan.csv:3: 'abc' is not a number"));
  CHECK_THAT(errorReading("short.csv", "time,heave\n0,0\n0.1\n"),
             Catch::Contains("short.csv:3: expected 2 numbers, got 1"));
  CHECK_THAT(errorReading("few.csv", "time,heave\n0,0\n0.1,0\n"), Catch::Contains("few.csv:3: only 2 rows"));
  CHECK_THAT(errorReading("empty.csv", "# nothing\n"), Catch::Contains("empty.csv:1: no header line"));
  CHECK_THROWS_WITH(readMotionTable("/no/such/motion.csv"),
                    Catch::Contains("motion.file: cannot open '/no/such/motion.csv'"));
  const std::string message = errorReading("unknown.csv", "time,surge,wobble\n0,0,0\n");
  CHECK(message.find('\n') == std::string::npos);
}
