#include "parallel/cell_decomposition.hpp"

#include <algorithm>
#include <cmath>
#include <numeric>
#include <stdexcept>

namespace mps {

CellDecomposition::CellDecomposition(const Vec3 &lo, const Vec3 &hi, double min_width, int rank, int size)
    : m_lo(lo), m_rank(rank), m_size(size) {
  std::size_t cells = 1;
  for (int d = 0; d < 3; ++d) {
    m_dims[d] = std::max(1, static_cast<int>(std::floor((hi[d] - lo[d]) / min_width)));
    m_width[d] = (hi[d] - lo[d]) / m_dims[d];
    cells *= static_cast<std::size_t>(m_dims[d]);
  }
  m_owner.assign(cells, 0);
  findNeighborRanks();
}

std::size_t CellDecomposition::cellOf(const Vec3 &p) const {
  std::array<int, 3> c{};
  for (int d = 0; d < 3; ++d) {
    const double f = std::floor((p[d] - m_lo[d]) / m_width[d]);
    c[d] = std::isfinite(f) ? std::clamp(static_cast<int>(std::clamp(f, -1.0, 1e9)), 0, m_dims[d] - 1) : 0;
  }
  return (static_cast<std::size_t>(c[2]) * m_dims[1] + c[1]) * m_dims[0] + c[0];
}

void CellDecomposition::partitionSlabs(const std::vector<double> &cell_weight) {
  if (cell_weight.size() != m_owner.size()) throw std::invalid_argument("partitionSlabs: one weight per cell");
  std::vector<double> slab(m_dims[0], 0.0);
  for (std::size_t c = 0; c < cell_weight.size(); ++c) slab[c % m_dims[0]] += cell_weight[c];
  const double total = std::accumulate(slab.begin(), slab.end(), 0.0);
  std::vector<int> slab_owner(m_dims[0], 0);
  double below = 0.0;
  for (int x = 0; x < m_dims[0]; ++x) {
    // the rank whose share of the total weight contains this slab's midpoint
    const double mid = below + 0.5 * slab[x];
    slab_owner[x] = total > 0 ? std::min(m_size - 1, static_cast<int>(mid / total * m_size)) : x * m_size / m_dims[0];
    below += slab[x];
  }
  for (std::size_t c = 0; c < m_owner.size(); ++c) m_owner[c] = slab_owner[c % m_dims[0]];
  findNeighborRanks();
}

void CellDecomposition::foreignOwnersAround(std::size_t cell, std::vector<int> &out) const {
  const int x = static_cast<int>(cell % m_dims[0]);
  const int y = static_cast<int>((cell / m_dims[0]) % m_dims[1]);
  const int z = static_cast<int>(cell / (static_cast<std::size_t>(m_dims[0]) * m_dims[1]));
  for (int dz = -1; dz <= 1; ++dz)
    for (int dy = -1; dy <= 1; ++dy)
      for (int dx = -1; dx <= 1; ++dx) {
        const int cx = x + dx, cy = y + dy, cz = z + dz;
        if (cx < 0 || cy < 0 || cz < 0 || cx >= m_dims[0] || cy >= m_dims[1] || cz >= m_dims[2]) continue;
        const int owner = m_owner[(static_cast<std::size_t>(cz) * m_dims[1] + cy) * m_dims[0] + cx];
        if (owner != m_owner[cell] && std::find(out.begin(), out.end(), owner) == out.end()) out.push_back(owner);
      }
}

void CellDecomposition::findNeighborRanks() {
  m_neighbors.clear();
  for (std::size_t c = 0; c < m_owner.size(); ++c)
    if (m_owner[c] == m_rank) foreignOwnersAround(c, m_neighbors);
  std::sort(m_neighbors.begin(), m_neighbors.end());
}

} // namespace mps
