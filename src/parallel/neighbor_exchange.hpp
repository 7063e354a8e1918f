#pragma once
// Pieces shared by HaloPlan and MigrationPlan: exchanging per-neighbour counts, packing the
// selected elements of a field into a send buffer, and MPI's int message sizes.
#include "core/communicator.hpp"

#include <cstdint>
#include <vector>

namespace mps {

/// Sends send_count[n] to neighbors[n] and returns what each neighbour sent back (same tag on
/// both sides; the neighbour relation must be symmetric).
std::vector<std::uint64_t> exchangeCounts(const Communicator &comm, const std::vector<int> &neighbors,
                                          const std::vector<std::uint64_t> &send_count, int tag);

/// Copies data[index[k]] (elements of element_size bytes) to buffer, in order.
void packElements(const char *data, std::size_t element_size, const std::vector<std::int32_t> &index,
                  std::vector<char> &buffer);

/// A message size in bytes as MPI's int count; aborts (naming `who`) beyond 2 GB.
int messageBytes(std::size_t bytes, const char *who);

} // namespace mps
