#pragma once
// Communicator: a non-owning view of an MPI communicator with the typed collective
// reductions the physics needs. Data movement between ranks lives in parallel/, not here.
#include <mpi.h>

#include <cstdint>
#include <vector>

namespace mps {

class Communicator {
public:
  explicit Communicator(MPI_Comm comm = MPI_COMM_WORLD);

  MPI_Comm raw() const { return m_comm; }
  int rank() const { return m_rank; }
  int size() const { return m_size; }
  bool isRoot() const { return m_rank == 0; }

  double sum(double v) const;
  double max(double v) const;
  double min(double v) const;
  std::int64_t sum(std::int64_t v) const;
  std::int64_t max(std::int64_t v) const;
  std::int64_t min(std::int64_t v) const;
  /// Sum modulo 2^64 (checksums).
  std::uint64_t sum(std::uint64_t v) const;
  /// Element-wise sum of a vector over all ranks, result on every rank.
  std::vector<double> sum(const std::vector<double> &v) const;
  /// Element-wise maximum of a vector over all ranks, result on every rank.
  std::vector<double> max(const std::vector<double> &v) const;
  /// Exclusive prefix sum: the sum of `v` over ranks below this one (0 on rank 0).
  std::int64_t exclusiveScan(std::int64_t v) const;
  bool any(bool v) const;
  /// Waits until every rank got here (e.g. rank 0 made a folder the others will use).
  void barrier() const;

private:
  MPI_Comm m_comm;
  int m_rank = 0;
  int m_size = 1;
};

} // namespace mps
