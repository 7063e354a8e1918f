#pragma once
// MigrationPlan: owned particles whose position now lies in a cell of another rank change
// owner, with all their persistent fields and their global id. Phases:
//   build(positions)  -- decides which owned particles leave and to whom, exchanges counts;
//   apply(field)      -- for each persistent field: packs the leavers, keeps the stayers in
//                        order, appends the arrivals (same order for every field);
//   then ParticleSet::setOwnedCount(ownedAfter()).
// Ghosts must be dropped before migrating. In a time step (Reach::Neighbors) particles only move
// between neighbour ranks, and a particle that would jump further is a fatal error (time step
// far too large). After a repartition (Reach::AnyRank) a particle may go to any rank: the
// counts then travel by one MPI_Alltoall of one number per rank, the particles themselves
// still point-to-point to the ranks that receive some.
#include "core/communicator.hpp"
#include "core/vec3.hpp"
#include "parallel/cell_decomposition.hpp"

#include <cstdint>
#include <cstring>
#include <vector>

namespace mps {

class MigrationPlan {
public:
  enum class Reach { Neighbors, AnyRank };

  MigrationPlan(const CellDecomposition &decomposition, const Communicator &comm);

  void build(const std::vector<Vec3> &positions, std::size_t owned_count, Reach reach = Reach::Neighbors);
  std::size_t leavingCount() const { return m_leaving; }
  std::size_t arrivingCount() const { return m_arriving; }
  std::size_t ownedAfter() const { return m_keep.size() + m_arriving; }

  /// field.size() must be the owned count the plan was built for.
  template <class T> void apply(std::vector<T> &field) const {
    exchangeBytes(reinterpret_cast<char *>(field.data()), sizeof(T), field.size());
    field.resize(ownedAfter()); // the stayers are at the front now
    std::memcpy(reinterpret_cast<char *>(field.data() + m_keep.size()), m_scratch.data(), m_arriving * sizeof(T));
  }

private:
  /// Sends the leavers, compacts the stayers to the front of data and receives the arrivals
  /// into m_scratch.
  void exchangeBytes(char *data, std::size_t element_size, std::size_t element_count) const;
  /// Destination rank of every owned particle; -1 for those that stay.
  std::vector<int> destinations(const std::vector<Vec3> &positions) const;
  /// Reach::AnyRank: the peers are the ranks this one sends to or receives from.
  void findPeers(const std::vector<int> &destination);
  void sortLeavers(const std::vector<int> &destination, Reach reach);

  const CellDecomposition &m_decomposition;
  Communicator m_comm;
  std::size_t m_owned = 0;
  std::vector<int> m_neighbors;                     ///< peers of this plan, sorted
  std::vector<std::vector<std::int32_t>> m_leavers; ///< per peer
  std::vector<std::int32_t> m_keep;                 ///< owned indices that stay, in order
  std::vector<std::size_t> m_arrive_count;          ///< per peer
  std::size_t m_leaving = 0, m_arriving = 0;
  mutable std::vector<char> m_scratch;
  mutable std::vector<std::vector<char>> m_send_buffers;
};

} // namespace mps
