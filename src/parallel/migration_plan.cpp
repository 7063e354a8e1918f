#include "parallel/migration_plan.hpp"

#include "core/error.hpp"
#include "parallel/neighbor_exchange.hpp"

#include <algorithm>

namespace mps {

namespace {
constexpr int kCountTag = 711;
constexpr int kDataTag = 712;
} // namespace

MigrationPlan::MigrationPlan(const CellDecomposition &decomposition, const Communicator &comm)
    : m_decomposition(decomposition), m_comm(comm) {}

void MigrationPlan::build(const std::vector<Vec3> &positions, std::size_t owned_count, Reach reach) {
  m_owned = owned_count;
  const std::vector<int> destination = destinations(positions);
  if (reach == Reach::AnyRank)
    findPeers(destination);
  else
    m_neighbors = m_decomposition.neighborRanks();
  sortLeavers(destination, reach);
  const std::size_t nn = m_neighbors.size();
  std::vector<std::uint64_t> send_count(nn);
  for (std::size_t n = 0; n < nn; ++n) send_count[n] = m_leavers[n].size();
  const std::vector<std::uint64_t> recv_count = exchangeCounts(m_comm, m_neighbors, send_count, kCountTag);
  m_arrive_count.assign(recv_count.begin(), recv_count.end());
  m_arriving = 0;
  for (std::size_t c : m_arrive_count) m_arriving += c;
  m_send_buffers.resize(nn);
}

std::vector<int> MigrationPlan::destinations(const std::vector<Vec3> &positions) const {
  std::vector<int> destination(m_owned, -1);
  if (m_comm.size() == 1) return destination; // one rank owns every cell
  for (std::size_t i = 0; i < m_owned; ++i) {
    const int owner = m_decomposition.ownerOf(positions[i]);
    if (owner != m_comm.rank()) destination[i] = owner;
  }
  return destination;
}

void MigrationPlan::findPeers(const std::vector<int> &destination) {
  std::vector<int> send(m_comm.size(), 0), receive(m_comm.size(), 0);
  for (int d : destination)
    if (d >= 0) send[d] = 1;
  MPI_Alltoall(send.data(), 1, MPI_INT, receive.data(), 1, MPI_INT, m_comm.raw());
  m_neighbors.clear();
  for (int r = 0; r < m_comm.size(); ++r)
    if (r != m_comm.rank() && (send[r] || receive[r])) m_neighbors.push_back(r);
}

void MigrationPlan::sortLeavers(const std::vector<int> &destination, Reach reach) {
  m_leavers.assign(m_neighbors.size(), {});
  m_keep.clear();
  m_leaving = 0;
  for (std::size_t i = 0; i < m_owned; ++i) {
    const int owner = destination[i];
    if (owner < 0) {
      m_keep.push_back(static_cast<std::int32_t>(i));
      continue;
    }
    const auto it = std::lower_bound(m_neighbors.begin(), m_neighbors.end(), owner);
    if (it == m_neighbors.end() || *it != owner)
      abortAll("MigrationPlan::build: particle at local index " + std::to_string(i) + " moved to rank " +
               std::to_string(owner) + ", which is not a neighbour of rank " + std::to_string(m_comm.rank()) +
               (reach == Reach::Neighbors ? " (a particle crossed a whole halo cell in one step)" : ""));
    m_leavers[it - m_neighbors.begin()].push_back(static_cast<std::int32_t>(i));
    ++m_leaving;
  }
}

void MigrationPlan::exchangeBytes(char *data, std::size_t element_size, std::size_t element_count) const {
  if (element_count != m_owned)
    abortAll("MigrationPlan::apply: field has " + std::to_string(element_count) + " entries, expected " +
             std::to_string(m_owned));
  const std::size_t nn = m_neighbors.size();
  m_scratch.resize(m_arriving * element_size);
  std::vector<MPI_Request> requests(2 * nn);
  std::size_t offset = 0;
  for (std::size_t n = 0; n < nn; ++n) {
    MPI_Irecv(m_scratch.data() + offset, messageBytes(m_arrive_count[n] * element_size, "MigrationPlan"), MPI_BYTE, m_neighbors[n],
              kDataTag, m_comm.raw(), &requests[n]);
    offset += m_arrive_count[n] * element_size;
  }
  for (std::size_t n = 0; n < nn; ++n) {
    std::vector<char> &buffer = m_send_buffers[n];
    packElements(data, element_size, m_leavers[n], buffer);
    MPI_Isend(buffer.data(), messageBytes(buffer.size(), "MigrationPlan"), MPI_BYTE, m_neighbors[n], kDataTag, m_comm.raw(),
              &requests[nn + n]);
  }
  for (std::size_t k = 0; k < m_keep.size(); ++k)
    if (static_cast<std::size_t>(m_keep[k]) != k)
      std::memmove(data + k * element_size, data + static_cast<std::size_t>(m_keep[k]) * element_size, element_size);
  MPI_Waitall(static_cast<int>(requests.size()), requests.data(), MPI_STATUSES_IGNORE);
}

} // namespace mps
