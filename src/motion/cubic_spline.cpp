#include "motion/cubic_spline.hpp"

#include "core/error.hpp"

#include <algorithm>

namespace mps {

namespace {

/// Solves the tridiagonal system a_k x_{k-1} + b_k x_k + c_k x_{k+1} = r_k (Thomas algorithm).
std::vector<double> solveTridiagonal(std::vector<double> a, std::vector<double> b, std::vector<double> c,
                                     std::vector<double> r) {
  const std::size_t n = b.size();
  for (std::size_t k = 1; k < n; ++k) {
    const double m = a[k] / b[k - 1];
    b[k] -= m * c[k - 1];
    r[k] -= m * r[k - 1];
  }
  std::vector<double> x(n);
  x[n - 1] = r[n - 1] / b[n - 1];
  for (std::size_t k = n - 1; k-- > 0;) x[k] = (r[k] - c[k] * x[k + 1]) / b[k];
  return x;
}

/// Second derivatives M_0..M_{n-1} of the not-a-knot spline. The inner equations for
/// M_1..M_{n-2} stay tridiagonal once the not-a-knot conditions
///   h_1 M_0 - (h_0 + h_1) M_1 + h_0 M_2 = 0   (and the mirror image at the far end)
/// are used to eliminate M_0 and M_{n-1} from the first and last inner equations.
std::vector<double> notAKnotSecondDerivatives(const std::vector<double> &t, const std::vector<double> &y) {
  const std::size_t n = t.size(), m = n - 2;
  std::vector<double> h(n - 1);
  for (std::size_t i = 0; i + 1 < n; ++i) h[i] = t[i + 1] - t[i];
  std::vector<double> a(m, 0.0), b(m), c(m, 0.0), r(m);
  for (std::size_t k = 0; k < m; ++k) {
    const std::size_t i = k + 1;
    a[k] = h[i - 1];
    b[k] = 2 * (h[i - 1] + h[i]);
    c[k] = h[i];
    r[k] = 6 * ((y[i + 1] - y[i]) / h[i] - (y[i] - y[i - 1]) / h[i - 1]);
  }
  // M_0 = ((h0 + h1) M_1 - h0 M_2) / h1 into row 1; M_{n-1} likewise into row n-2.
  const double h0 = h[0], h1 = h[1], hl = h[n - 2], hk = h[n - 3];
  b[0] += a[0] * (h0 + h1) / h1;
  c[0] -= a[0] * h0 / h1;
  b[m - 1] += c[m - 1] * (hl + hk) / hk;
  a[m - 1] -= c[m - 1] * hl / hk;
  a[0] = 0.0;
  c[m - 1] = 0.0;
  const std::vector<double> inner = solveTridiagonal(a, b, c, r);
  std::vector<double> second(n);
  std::copy(inner.begin(), inner.end(), second.begin() + 1);
  second[0] = ((h0 + h1) * second[1] - h0 * second[2]) / h1;
  second[n - 1] = ((hl + hk) * second[n - 2] - hl * second[n - 3]) / hk;
  return second;
}

} // namespace

CubicSpline::CubicSpline(std::vector<double> t, std::vector<double> y) : m_t(std::move(t)), m_y(std::move(y)) {
  if (m_t.size() < 4 || m_t.size() != m_y.size())
    throw ConfigError("CubicSpline: needs at least 4 samples and one value per time");
  for (std::size_t i = 1; i < m_t.size(); ++i)
    if (!(m_t[i] > m_t[i - 1])) throw ConfigError("CubicSpline: sample times must increase");
  m_second = notAKnotSecondDerivatives(m_t, m_y);
}

std::size_t CubicSpline::intervalOf(double t) const {
  const auto it = std::upper_bound(m_t.begin(), m_t.end(), t);
  const std::size_t i = it == m_t.begin() ? 0 : static_cast<std::size_t>(it - m_t.begin()) - 1;
  return std::min(i, m_t.size() - 2);
}

CubicSpline::Point CubicSpline::at(double t) const {
  const std::size_t i = intervalOf(t);
  const double h = m_t[i + 1] - m_t[i];
  const double a = m_t[i + 1] - t, b = t - m_t[i]; // distances to the interval's ends
  const double mi = m_second[i], mj = m_second[i + 1];
  const double ci = m_y[i] / h - mi * h / 6, cj = m_y[i + 1] / h - mj * h / 6;
  Point p;
  p.value = (mi * a * a * a + mj * b * b * b) / (6 * h) + ci * a + cj * b;
  p.rate = (-mi * a * a + mj * b * b) / (2 * h) - ci + cj;
  p.acceleration = (mi * a + mj * b) / h;
  return p;
}

} // namespace mps
