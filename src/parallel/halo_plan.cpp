#include "parallel/halo_plan.hpp"

#include "core/error.hpp"
#include "parallel/neighbor_exchange.hpp"

#include <algorithm>
#include <cstring>

namespace mps {

namespace {
constexpr int kCountTag = 701;
constexpr int kDataTag = 702;
} // namespace

HaloPlan::HaloPlan(const CellDecomposition &decomposition, const Communicator &comm)
    : m_decomposition(decomposition), m_comm(comm) {}

void HaloPlan::build(const std::vector<Vec3> &positions, std::size_t owned_count) {
  m_owned = owned_count;
  m_neighbors = m_decomposition.neighborRanks();
  const std::size_t nn = m_neighbors.size();
  m_exports.assign(nn, {});
  for (std::size_t i = 0; i < owned_count && nn > 0; ++i) { // a rank without neighbours sends none
    for (int r : m_decomposition.foreignOwnersOf(m_decomposition.cellOf(positions[i]))) {
      const auto it = std::lower_bound(m_neighbors.begin(), m_neighbors.end(), r);
      if (it == m_neighbors.end() || *it != r) continue; // cell of a non-neighbour: particle left our cells
      m_exports[it - m_neighbors.begin()].push_back(static_cast<std::int32_t>(i));
    }
  }
  std::vector<std::uint64_t> send_count(nn);
  for (std::size_t n = 0; n < nn; ++n) send_count[n] = m_exports[n].size();
  const std::vector<std::uint64_t> recv_count = exchangeCounts(m_comm, m_neighbors, send_count, kCountTag);
  m_import_count.assign(nn, 0);
  m_import_offset.assign(nn, 0);
  m_ghost_total = 0;
  for (std::size_t n = 0; n < nn; ++n) {
    m_import_offset[n] = owned_count + m_ghost_total;
    m_import_count[n] = recv_count[n];
    m_ghost_total += recv_count[n];
  }
  m_send_buffers.resize(nn);
}

void HaloPlan::gatherBytes(char *data, std::size_t element_size, std::size_t element_count) const {
  if (element_count != m_owned + m_ghost_total)
    abortAll("HaloPlan::gather: field has " + std::to_string(element_count) + " entries, expected " +
             std::to_string(m_owned + m_ghost_total));
  const std::size_t nn = m_neighbors.size();
  std::vector<MPI_Request> requests(2 * nn);
  for (std::size_t n = 0; n < nn; ++n)
    MPI_Irecv(data + m_import_offset[n] * element_size, messageBytes(m_import_count[n] * element_size, "HaloPlan"), MPI_BYTE,
              m_neighbors[n], kDataTag, m_comm.raw(), &requests[n]);
  for (std::size_t n = 0; n < nn; ++n) {
    std::vector<char> &buffer = m_send_buffers[n];
    packElements(data, element_size, m_exports[n], buffer);
    MPI_Isend(buffer.data(), messageBytes(buffer.size(), "HaloPlan"), MPI_BYTE, m_neighbors[n], kDataTag, m_comm.raw(),
              &requests[nn + n]);
  }
  MPI_Waitall(static_cast<int>(requests.size()), requests.data(), MPI_STATUSES_IGNORE);
}

} // namespace mps
