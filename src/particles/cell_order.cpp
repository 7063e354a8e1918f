#include "particles/cell_order.hpp"

#include <algorithm>
#include <cmath>

namespace mps {

CellOrder::CellOrder(const Vec3 &low, const Vec3 &high, double cell_size) : m_low(low), m_cell_size(cell_size) {
  for (int d = 0; d < 3; ++d)
    m_dims[d] = std::max<std::int64_t>(1, static_cast<std::int64_t>(std::ceil((high[d] - low[d]) / cell_size)));
}

std::size_t CellOrder::cellOf(const Vec3 &p) const {
  std::array<std::int64_t, 3> c{};
  for (int d = 0; d < 3; ++d) {
    const double f = std::floor((p[d] - m_low[d]) / m_cell_size);
    c[d] = std::isfinite(f) ? std::clamp(static_cast<std::int64_t>(f), std::int64_t{0}, m_dims[d] - 1) : 0;
  }
  return static_cast<std::size_t>((c[2] * m_dims[1] + c[1]) * m_dims[0] + c[0]);
}

std::vector<std::int32_t> CellOrder::permutation(const std::vector<Vec3> &positions, std::size_t count) const {
  // counting sort by cell: linear, and stable
  const std::size_t cells = static_cast<std::size_t>(m_dims[0] * m_dims[1] * m_dims[2]);
  std::vector<std::size_t> cell(count);
  std::vector<std::int64_t> start(cells + 1, 0);
  for (std::size_t i = 0; i < count; ++i) {
    cell[i] = cellOf(positions[i]);
    ++start[cell[i] + 1];
  }
  for (std::size_t c = 0; c < cells; ++c) start[c + 1] += start[c];
  std::vector<std::int32_t> order(count);
  for (std::size_t i = 0; i < count; ++i) order[start[cell[i]]++] = static_cast<std::int32_t>(i);
  return order;
}

bool CellOrder::isSorted(const std::vector<Vec3> &positions, std::size_t count) const {
  for (std::size_t i = 1; i < count; ++i)
    if (cellOf(positions[i]) < cellOf(positions[i - 1])) return false;
  return true;
}

} // namespace mps
