#include "parallel/neighbor_exchange.hpp"

#include "core/error.hpp"

#include <climits>
#include <cstring>
#include <string>

namespace mps {

std::vector<std::uint64_t> exchangeCounts(const Communicator &comm, const std::vector<int> &neighbors,
                                          const std::vector<std::uint64_t> &send_count, int tag) {
  const std::size_t nn = neighbors.size();
  std::vector<std::uint64_t> recv_count(nn, 0);
  std::vector<MPI_Request> requests(2 * nn);
  for (std::size_t n = 0; n < nn; ++n) {
    MPI_Irecv(&recv_count[n], 1, MPI_UINT64_T, neighbors[n], tag, comm.raw(), &requests[n]);
    MPI_Isend(&send_count[n], 1, MPI_UINT64_T, neighbors[n], tag, comm.raw(), &requests[nn + n]);
  }
  MPI_Waitall(static_cast<int>(requests.size()), requests.data(), MPI_STATUSES_IGNORE);
  return recv_count;
}

void packElements(const char *data, std::size_t element_size, const std::vector<std::int32_t> &index,
                  std::vector<char> &buffer) {
  buffer.resize(index.size() * element_size);
  for (std::size_t k = 0; k < index.size(); ++k)
    std::memcpy(buffer.data() + k * element_size, data + static_cast<std::size_t>(index[k]) * element_size,
                element_size);
}

int messageBytes(std::size_t bytes, const char *who) {
  if (bytes > static_cast<std::size_t>(INT_MAX)) abortAll(std::string(who) + ": message larger than 2 GB");
  return static_cast<int>(bytes);
}

} // namespace mps
