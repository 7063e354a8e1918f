#pragma once
// Model choices shared by the case configuration and the MPS operators.
namespace mps {

/// Which pair pressure the gradient model, eq. (5), sums: the paper's conservative P_j + P_i,
/// or Koshizuka et al.'s (1998) P_j - min(P) over the neighbourhood, which is always repulsive.
enum class GradientForm { Conservative, Minimum };

} // namespace mps
