#pragma once
// Model choices shared by the case configuration and the modules that implement them.
namespace mps {

/// Which pair pressure the gradient model, eq. (5), sums: the paper's conservative P_j + P_i,
/// Koshizuka et al.'s (1998) P_j - min(P) over the neighbourhood, which is always repulsive, or
/// P_j - P_i with Khayyer & Gotoh's (2011) corrective matrix, exact for a linear field.
enum class GradientForm { Conservative, Minimum, Corrected };

/// How the cells are assigned to ranks (parallel/cell_partition.hpp).
enum class Partitioner { Metis, Slabs };

/// When the ranks are re-partitioned (parallel/load_balancer.hpp).
struct BalanceSettings {
  Partitioner partitioner = Partitioner::Metis;
  double threshold = 1.1; ///< repartition when max/mean work exceeds this; 0: never
  long interval = 50;     ///< steps at least between two partitions
};

} // namespace mps
