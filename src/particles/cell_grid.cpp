#include "particles/cell_grid.hpp"

#include <algorithm>
#include <cmath>
#include <stdexcept>

namespace mps {

CellGrid::CellGrid(const Vec3 &low, const Vec3 &high, double cell_size) : m_low(low), m_cell_size(cell_size) {
  if (!(cell_size > 0)) throw std::invalid_argument("CellGrid: the cell size must be positive");
  for (int d = 0; d < 3; ++d)
    m_dims[d] = std::max(1, static_cast<int>(std::floor((high[d] - low[d]) / cell_size)) + 1);
}

std::vector<std::int32_t> CellGrid::permutation(const std::vector<Vec3> &positions, std::size_t count) const {
  // counting sort by cell: linear, and stable
  std::vector<std::size_t> cell(count);
  std::vector<std::int64_t> start(cellCount() + 1, 0);
  for (std::size_t i = 0; i < count; ++i) {
    cell[i] = flat(cellOf(positions[i]));
    ++start[cell[i] + 1];
  }
  for (std::size_t c = 0; c + 1 < start.size(); ++c) start[c + 1] += start[c];
  std::vector<std::int32_t> order(count);
  for (std::size_t i = 0; i < count; ++i) order[start[cell[i]]++] = static_cast<std::int32_t>(i);
  return order;
}

bool CellGrid::isSorted(const std::vector<Vec3> &positions, std::size_t count) const {
  for (std::size_t i = 1; i < count; ++i)
    if (flat(cellOf(positions[i])) < flat(cellOf(positions[i - 1]))) return false;
  return true;
}

} // namespace mps
