#pragma once
// CellGrid: one fixed grid of cells over the tank's lattice bounds (z-major, then y, then x),
// shared by the particle order and the neighbour search. The owned particles are kept in cell
// order (permutation(), a stable radix sort by cell number), and the search bins particles in the same
// cells, so the neighbours it finds come in nearly ascending index order: PPE rows need almost
// no sorting, and the particles a search visits together lie together in memory. Walls and
// dummies do not move: once sorted they keep their relative order, so a wall layout changes
// only when the set of walls on a rank does.
#include "core/cell_index.hpp"
#include "core/vec3.hpp"

#include <array>
#include <cstdint>
#include <vector>

namespace mps {

class CellGrid {
public:
  /// \param cell_size edge of the cells (m); points outside [low, high] go to the border cells
  CellGrid(const Vec3 &low, const Vec3 &high, double cell_size);

  double cellSize() const { return m_cell_size; }
  const std::array<int, 3> &dims() const { return m_dims; }
  std::array<int, 3> cellOf(const Vec3 &p) const {
    return {cellIndexAlong(p.x - m_low.x, m_cell_size, m_dims[0]), cellIndexAlong(p.y - m_low.y, m_cell_size, m_dims[1]),
            cellIndexAlong(p.z - m_low.z, m_cell_size, m_dims[2])};
  }
  std::size_t flat(const std::array<int, 3> &c) const {
    return (static_cast<std::size_t>(c[2]) * m_dims[1] + c[1]) * m_dims[0] + c[0];
  }
  std::size_t cellCount() const { return static_cast<std::size_t>(m_dims[0]) * m_dims[1] * m_dims[2]; }

  /// order[k] = index of the particle that goes to place k, for positions[0 .. count).
  std::vector<std::int32_t> permutation(const std::vector<Vec3> &positions, std::size_t count) const;
  /// True when positions[0 .. count) already are in cell order.
  bool isSorted(const std::vector<Vec3> &positions, std::size_t count) const;

private:
  Vec3 m_low;
  double m_cell_size;
  std::array<int, 3> m_dims{};
};

} // namespace mps
