#pragma once
// FreeSurfaceCriterion: which particles carry the free-surface condition P = 0
// (Yang, Tang & Wan, section 2.5, eqs. 9-11):
//   n < low n0                        -> surface (splashed or truncated neighbourhood);
//   low n0 <= n < high n0 and |F| > asymmetry |F|0  -> surface (eq. 11);
//   otherwise                         -> interior (pressure from the PPE).
// The paper's values: low 0.8, high 0.97, asymmetry 0.9.
namespace mps {

struct FreeSurfaceCriterion {
  double low = 0.8;
  double high = 0.97;
  double asymmetry = 0.9;

  /// \param n_ratio n_i / n0; \param f_ratio |F|_i / |F|0
  bool isSurface(double n_ratio, double f_ratio) const {
    if (n_ratio < low) return true;
    if (n_ratio < high) return f_ratio > asymmetry;
    return false;
  }
};

} // namespace mps
