#pragma once
// HaloPlan: which owned particles this rank exports to which neighbour rank as ghosts, and
// where the imported ghosts go. Phases:
//   build(positions)  -- once per step, after migration: decides the exports and exchanges
//                        counts; the ParticleSet is then resized to owned + ghostCount();
//   gather(field)     -- any number of times, for any per-particle field: copies the owned
//                        values of exported particles into the ghost slots of the receivers
//                        (owned -> ghost). Ghosts are ordered by source rank, then export order.
// An owned particle in a cell adjacent to a cell of rank r is exported to r. Messages go only
// to neighbour ranks of the CellDecomposition (non-blocking point-to-point).
#include "core/communicator.hpp"
#include "core/vec3.hpp"
#include "parallel/cell_decomposition.hpp"

#include <cstdint>
#include <vector>

namespace mps {

class HaloPlan {
public:
  HaloPlan(const CellDecomposition &decomposition, const Communicator &comm);

  /// \param positions  the owned positions (at least owned_count entries)
  void build(const std::vector<Vec3> &positions, std::size_t owned_count);

  std::size_t ghostCount() const { return m_ghost_total; }

  /// Copies owned values of exported particles into the receivers' ghost range.
  /// field.size() must be owned_count + ghostCount().
  template <class T> void gather(std::vector<T> &field) const {
    gatherBytes(reinterpret_cast<char *>(field.data()), sizeof(T), field.size());
  }

private:
  void gatherBytes(char *data, std::size_t element_size, std::size_t element_count) const;

  const CellDecomposition &m_decomposition;
  Communicator m_comm;
  std::size_t m_owned = 0;
  std::vector<int> m_neighbors;                     ///< neighbour ranks, sorted
  std::vector<std::vector<std::int32_t>> m_exports; ///< per neighbour: owned indices to send
  std::vector<std::size_t> m_import_count;          ///< per neighbour: ghosts received
  std::vector<std::size_t> m_import_offset;         ///< per neighbour: first ghost slot (after owned)
  std::size_t m_ghost_total = 0;
  mutable std::vector<std::vector<char>> m_send_buffers;
};

} // namespace mps
