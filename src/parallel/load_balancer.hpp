#pragma once
// LoadBalancer: keeps the ranks' work equal while the water sloshes from wall to wall.
//
//   partition()         sums the work per cell over all ranks (each rank gives the work of
//                       the particles it knows, counted once over all ranks), partitions the cell graph on
//                       rank 0 (METIS or slabs) and broadcasts the owner map into the
//                       CellDecomposition; every rank then holds the same map.
//   measureImbalance()  max over mean of the per-rank work, one reduction;
//   isDue()             true when that ratio passes the case's threshold and the last
//                       partition is at least `interval` steps old.
// After a repartition, particles may belong to any rank: migrate them with
// MigrationPlan::Reach::AnyRank once.
//
// Work of a particle: fluid 1 (neighbour loops, PPE row), wall 0.5 (PPE row, fewer loops),
// dummy 0 (only ever a neighbour).
#include "core/communicator.hpp"
#include "core/model_choices.hpp"
#include "parallel/cell_decomposition.hpp"
#include "parallel/cell_partition.hpp"
#include "particles/particle_set.hpp"

namespace mps {

/// Work weight of one particle of this kind.
double particleWork(ParticleKind kind);

class LoadBalancer {
public:
  LoadBalancer(CellDecomposition &decomposition, const Communicator &comm, const BalanceSettings &settings);

  /// Partitions by the work per cell, summed over the ranks' `local_cell_work` (collective).
  void partition(std::vector<double> local_cell_work, long step);
  /// max over mean of `local_work` over all ranks (collective, one reduction); the mean is
  /// the total work found by the last partition().
  double measureImbalance(double local_work) const;
  bool isDue(double imbalance, long step) const;
  /// Takes an owner map and the partition history from a checkpoint (collective: the total
  /// work is summed from `local_work`).
  void adopt(std::vector<int> owner, int partitions, long last_step, double local_work);
  /// Partitions after the first one.
  int repartitions() const { return m_partitions > 0 ? m_partitions - 1 : 0; }
  int partitions() const { return m_partitions; }
  long lastPartitionStep() const { return m_last_step; }

private:
  std::vector<int> ownersOnRoot(const std::vector<double> &cell_weight) const;

  CellDecomposition &m_decomposition;
  Communicator m_comm;
  BalanceSettings m_settings;
  int m_partitions = 0;
  long m_last_step = 0;
  double m_total_work = 0.0;
};

} // namespace mps
