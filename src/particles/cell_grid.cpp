#include "particles/cell_grid.hpp"

#include <algorithm>
#include <array>
#include <limits>
#include <cmath>
#include <stdexcept>

namespace mps {

CellGrid::CellGrid(const Vec3 &low, const Vec3 &high, double cell_size) : m_low(low), m_cell_size(cell_size) {
  if (!(cell_size > 0)) throw std::invalid_argument("CellGrid: the cell size must be positive");
  for (int d = 0; d < 3; ++d)
    m_dims[d] = std::max(1, static_cast<int>(std::floor((high[d] - low[d]) / cell_size)) + 1);
}

std::vector<std::int32_t> CellGrid::permutation(const std::vector<Vec3> &positions, std::size_t count) const {
  // a stable sort by cell, so the one permutation a counting sort over the cells would give; as
  // a least-significant-digit radix sort of the cell numbers (11 bits a pass, two passes up to
  // 4 million cells) it costs a few passes over the particles, none over the cells, which
  // outnumber the particles ten to one with bins of a quarter radius
  constexpr int kBits = 11;
  constexpr std::uint32_t kBuckets = 1u << kBits;
  if (cellCount() > std::numeric_limits<std::uint32_t>::max()) throw std::length_error("CellGrid: too many cells");
  std::vector<std::uint32_t> cell(count);
  for (std::size_t i = 0; i < count; ++i) cell[i] = static_cast<std::uint32_t>(flat(cellOf(positions[i])));
  std::vector<std::int32_t> order(count), sorted(count);
  for (std::size_t i = 0; i < count; ++i) order[i] = static_cast<std::int32_t>(i);
  const std::uint64_t largest = cellCount() > 0 ? cellCount() - 1 : 0;
  for (int shift = 0; shift == 0 || (largest >> shift) > 0; shift += kBits) {
    std::array<std::int64_t, kBuckets + 1> start{};
    for (std::int32_t i : order) ++start[((cell[i] >> shift) & (kBuckets - 1)) + 1];
    for (std::uint32_t b = 0; b < kBuckets; ++b) start[b + 1] += start[b];
    for (std::int32_t i : order) sorted[start[(cell[i] >> shift) & (kBuckets - 1)]++] = i;
    order.swap(sorted);
  }
  return order;
}

bool CellGrid::isSorted(const std::vector<Vec3> &positions, std::size_t count) const {
  for (std::size_t i = 1; i < count; ++i)
    if (flat(cellOf(positions[i])) < flat(cellOf(positions[i - 1]))) return false;
  return true;
}

} // namespace mps
