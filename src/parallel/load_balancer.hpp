#pragma once
// LoadBalancer: keeps the ranks' work equal while the water sloshes from wall to wall.
//
//   partition()         sums the work per cell over all ranks (each rank gives the work of
//                       the particles it knows, counted once over all ranks), partitions the cell graph on
//                       rank 0 (METIS or slabs) and broadcasts the owner map into the
//                       CellDecomposition; every rank then holds the same map.
//   measureImbalance()  max over mean of the per-rank work, two reductions;
//   isDue()             true when that ratio passes the case's threshold and the last
//                       partition is at least `interval` steps old.
// After a repartition, particles may belong to any rank: migrate them with
// MigrationPlan::Reach::AnyRank once.
//
// Work of a particle (particleWork): fluid 1 (every operator's neighbour loop, a PPE row); a
// wall near the water 0.7 (a neighbour row and a PPE row, which is most of a step, but few other
// loops); a dry wall 0.05 (no rows: binned, sorted and asked for fluid nearby); a dummy 0 (only
// ever a neighbour). Counting dry walls as wet put SPHERIC's split at x = 0.33 m of 0.9 (most of
// the walls are the dry lid and upper sides): 4 128 fluid particles on one rank, 7 008 on the
// other, and the PPE rows, the step's main cost, in the same ratio.
#include "core/communicator.hpp"
#include "core/model_choices.hpp"
#include "parallel/cell_decomposition.hpp"
#include "parallel/cell_partition.hpp"
#include "particles/particle_set.hpp"

namespace mps {

/// Work weight of one particle of this kind; `near_water` counts for walls only (a wall with rows).
double particleWork(ParticleKind kind, bool near_water);
/// True when p lies within `reach` of the box [lo, hi]: before the first neighbour list, a wall
/// near the case's initial fluid block is taken to be near the water.
bool nearBox(const Vec3 &p, const Vec3 &lo, const Vec3 &hi, double reach);

class LoadBalancer {
public:
  LoadBalancer(CellDecomposition &decomposition, const Communicator &comm, const BalanceSettings &settings);

  /// Partitions by the work per cell, summed over the ranks' `local_cell_work` (collective).
  void partition(std::vector<double> local_cell_work, long step);
  /// max over mean of `local_work` over all ranks (collective: the work follows the water, so
  /// the total is summed each time).
  double measureImbalance(double local_work) const;
  bool isDue(double imbalance, long step) const;
  /// Takes an owner map and the partition history from a checkpoint.
  void adopt(std::vector<int> owner, int partitions, long last_step);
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
};

} // namespace mps
