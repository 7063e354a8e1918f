#pragma once
// CellOrder: a permutation that puts particles in cell order (cells of a fixed grid over the
// tank's lattice bounds, z-major, then y, then x; stable within a cell), so that the particles a
// neighbour search visits together, and the PPE rows that couple, lie together in memory.
// Walls and dummies do not move: once sorted they keep their relative order, so a wall layout
// changes only when the set of walls on a rank does.
#include "core/vec3.hpp"

#include <array>
#include <cstdint>
#include <vector>

namespace mps {

class CellOrder {
public:
  /// \param cell_size edge of the grid's cells (m); points outside [low, high] go to the border cells
  CellOrder(const Vec3 &low, const Vec3 &high, double cell_size);

  /// order[k] = index of the particle that goes to place k, for positions[0 .. count).
  std::vector<std::int32_t> permutation(const std::vector<Vec3> &positions, std::size_t count) const;
  /// True when positions[0 .. count) already are in cell order.
  bool isSorted(const std::vector<Vec3> &positions, std::size_t count) const;

private:
  std::size_t cellOf(const Vec3 &p) const;

  Vec3 m_low;
  double m_cell_size;
  std::array<std::int64_t, 3> m_dims{};
};

} // namespace mps
