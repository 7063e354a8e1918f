#include "parallel/cell_decomposition.hpp"

#include <algorithm>
#include <cmath>
#include <stdexcept>

namespace mps {

CellDecomposition::CellDecomposition(const Vec3 &lo, const Vec3 &hi, double min_width, int rank, int size)
    : m_lo(lo), m_rank(rank), m_size(size) {
  std::size_t cells = 1;
  for (int d = 0; d < 3; ++d) {
    m_dims[d] = std::max(1, static_cast<int>(std::floor((hi[d] - lo[d]) / min_width)));
    // a box flat along an axis (a 2D run's y) is one cell of the smallest width along it
    m_width[d] = hi[d] > lo[d] ? (hi[d] - lo[d]) / m_dims[d] : min_width;
    cells *= static_cast<std::size_t>(m_dims[d]);
  }
  m_owner.assign(cells, 0);
  findNeighborRanks();
}

void CellDecomposition::assignOwners(std::vector<int> owner) {
  if (owner.size() != m_owner.size()) throw std::invalid_argument("assignOwners: one owner per cell");
  m_owner = std::move(owner);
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
  tabulateForeignOwners();
}

void CellDecomposition::tabulateForeignOwners() {
  m_foreign.clear();
  m_foreign_offset.assign(1, 0);
  std::vector<int> around;
  for (std::size_t c = 0; c < m_owner.size(); ++c) {
    around.clear();
    foreignOwnersAround(c, around);
    m_foreign.insert(m_foreign.end(), around.begin(), around.end());
    m_foreign_offset.push_back(m_foreign.size());
  }
}

} // namespace mps
