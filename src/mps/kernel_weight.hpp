#pragma once
// KernelWeight: the MPS weight function of Yang, Tang & Wan, eq. (3) (Zhang & Wan 2011b):
//   W(r) = re / (0.85 r + 0.15 re) - 1   for 0 <= r < re,   0 otherwise.
// It is finite at r = 0 (W(0) = 1/0.15 - 1) and falls to 0 at r = re.

namespace mps {

struct KernelWeight {
  double re; ///< support radius (m)

  double operator()(double r) const { return r < re ? re / (0.85 * r + 0.15 * re) - 1.0 : 0.0; }
};

} // namespace mps
