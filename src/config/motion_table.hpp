#pragma once
// MotionTable: a prescribed tank motion given as a time series (case key motion.file), read once
// at start-up with the case. TankMotion interpolates it (motion/tank_motion.hpp).
//
// File format: text or CSV. Lines starting with '#' and blank lines are skipped. The first other
// line is the header; it names the columns, separated by commas, semicolons, tabs or spaces:
// `time` (s) and any of `surge sway heave` (m) and `roll pitch yaw` (degrees), in any order.
// Every following line holds one number per column; time strictly increases.
#include <array>
#include <string>
#include <vector>

namespace mps {

/// The six DOF names, in the order of mps::Dof (surge, sway, heave, roll, pitch, yaw).
extern const char *const kMotionColumnNames[6];

struct MotionTable {
  std::string path;                         ///< the file as read
  std::vector<double> time;                 ///< s, strictly increasing
  std::array<std::vector<double>, 6> value; ///< per DOF (m or rad); empty: the file has no such column

  bool empty() const { return time.empty(); }
  bool has(int dof) const { return !value[dof].empty(); }
  double firstTime() const { return time.front(); }
  double lastTime() const { return time.back(); }
};

/// Reads a motion file. Angles are converted from degrees to radians.
/// Throws ConfigError "motion.file PATH:LINE: ..." for a missing or unreadable file, an unknown,
/// repeated or missing column, a field that is no number, a short row, a time that does not
/// increase, and fewer than 4 rows (the spline needs 4).
MotionTable readMotionTable(const std::string &path);

} // namespace mps
