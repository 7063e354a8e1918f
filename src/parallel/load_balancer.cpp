#include "parallel/load_balancer.hpp"

#include "core/error.hpp"

#include <algorithm>
#include <stdexcept>

namespace mps {

double particleWork(ParticleKind kind, bool near_water) {
  switch (kind) {
  case ParticleKind::Fluid: return 1.0;
  case ParticleKind::Wall: return near_water ? 0.7 : 0.05;
  default: return 0.0;
  }
}

bool nearBox(const Vec3 &p, const Vec3 &lo, const Vec3 &hi, double reach) {
  double gap2 = 0.0; // squared distance from p to the box
  for (int d = 0; d < 3; ++d) {
    const double gap = std::max({0.0, lo[d] - p[d], p[d] - hi[d]});
    gap2 += gap * gap;
  }
  return gap2 < reach * reach;
}

LoadBalancer::LoadBalancer(CellDecomposition &decomposition, const Communicator &comm, const BalanceSettings &settings)
    : m_decomposition(decomposition), m_comm(comm), m_settings(settings) {}

void LoadBalancer::partition(std::vector<double> local_cell_work, long step) {
  if (local_cell_work.size() != m_decomposition.cellCount())
    throw std::invalid_argument("LoadBalancer::partition: one work value per cell");
  const std::vector<double> weight = m_comm.sum(local_cell_work);
  std::vector<int> owner(weight.size(), 0);
  int failed = 0;
  if (m_comm.isRoot()) {
    try {
      owner = ownersOnRoot(weight);
    } catch (const std::exception &) {
      failed = 1;
    }
  }
  // the outcome first, so that a failure on rank 0 ends every rank instead of hanging them
  MPI_Bcast(&failed, 1, MPI_INT, 0, m_comm.raw());
  if (failed) throw SimulationError("the cell partitioner (METIS) failed; try parallel.partitioner: slabs");
  MPI_Bcast(owner.data(), static_cast<int>(owner.size()), MPI_INT, 0, m_comm.raw());
  m_decomposition.assignOwners(std::move(owner));
  ++m_partitions;
  m_last_step = step;
}

void LoadBalancer::adopt(std::vector<int> owner, int partitions, long last_step) {
  m_decomposition.assignOwners(std::move(owner));
  m_partitions = partitions;
  m_last_step = last_step;
}

std::vector<int> LoadBalancer::ownersOnRoot(const std::vector<double> &cell_weight) const {
  if (m_settings.partitioner == Partitioner::Slabs)
    return partitionSlabs(m_decomposition.dims(), cell_weight, m_comm.size());
  return partitionCellGraph(m_decomposition.dims(), cell_weight, m_comm.size());
}

double LoadBalancer::measureImbalance(double local_work) const {
  const double most = m_comm.max(local_work), total = m_comm.sum(local_work);
  return total > 0 ? most / (total / m_comm.size()) : 1.0;
}

bool LoadBalancer::isDue(double imbalance, long step) const {
  return m_comm.size() > 1 && m_settings.threshold > 0 && imbalance > m_settings.threshold &&
         step - m_last_step >= m_settings.interval;
}

} // namespace mps
