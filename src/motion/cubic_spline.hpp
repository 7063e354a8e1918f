#pragma once
// CubicSpline: the not-a-knot cubic spline through samples (t_i, y_i), with its first and second
// derivatives. TankMotion uses one per DOF of a motion file (case key motion.file).
//
// On each interval [t_i, t_{i+1}] of length h_i the spline is the cubic with second derivatives
// M_i, M_{i+1} at the ends:
//   s(t) = M_i (t_{i+1} - t)^3 / (6 h_i) + M_{i+1} (t - t_i)^3 / (6 h_i)
//        + (y_i / h_i - M_i h_i / 6) (t_{i+1} - t) + (y_{i+1} / h_i - M_{i+1} h_i / 6) (t - t_i).
// Continuity of s' at the inner samples gives h_{i-1} M_{i-1} + 2 (h_{i-1} + h_i) M_i + h_i M_{i+1}
// = 6 ((y_{i+1} - y_i) / h_i - (y_i - y_{i-1}) / h_{i-1}); the two missing equations are
// "not-a-knot" (s''' continuous at t_1 and t_{n-2}), so no end value of s'' is imposed.
// s is C2: position, velocity and acceleration are continuous. Errors for smooth data sampled at
// spacing h: O(h^4) in s, O(h^3) in s', O(h^2) in s'' (for sin(w t): about (w h)^2 / 12 relative).
// Outside [t_0, t_{n-1}] the end cubic is continued.
#include <vector>

namespace mps {

class CubicSpline {
public:
  struct Point {
    double value, rate, acceleration; ///< s, s', s''
  };

  /// \param t strictly increasing sample times, at least 4
  /// \param y sample values, as many as t
  CubicSpline(std::vector<double> t, std::vector<double> y);

  Point at(double t) const;

private:
  std::size_t intervalOf(double t) const;

  std::vector<double> m_t, m_y, m_second; ///< samples and s'' at the samples
};

} // namespace mps
