#pragma once
// CellDecomposition: the spatial domain decomposition. A uniform grid of cells, each at least
// the halo width (largest support radius plus skin) wide, covers the tank with its wall layers;
// every cell has one owner rank, and a rank owns exactly the particles inside its cells.
// Because cells are at least the halo width, every neighbour of an owned particle lies in one
// of the 27 cells around its own: those cells' particles owned elsewhere are the ghosts.
//
// The owner map comes from a partitioner (parallel/cell_partition.hpp) through LoadBalancer,
// which makes sure every rank holds the same map.
#include "core/cell_index.hpp"
#include "core/vec3.hpp"

#include <array>
#include <vector>

namespace mps {

class CellDecomposition {
public:
  /// \param lo, hi      box covering every particle position
  /// \param min_width   smallest allowed cell width (halo width)
  CellDecomposition(const Vec3 &lo, const Vec3 &hi, double min_width, int rank, int size);

  std::size_t cellCount() const { return m_owner.size(); }
  const std::array<int, 3> &dims() const { return m_dims; }
  /// positions outside the box map to the nearest cell
  std::size_t cellOf(const Vec3 &p) const {
    const std::size_t x = cellIndexAlong(p.x - m_lo.x, m_width.x, m_dims[0]);
    const std::size_t y = cellIndexAlong(p.y - m_lo.y, m_width.y, m_dims[1]);
    const std::size_t z = cellIndexAlong(p.z - m_lo.z, m_width.z, m_dims[2]);
    return (z * m_dims[1] + y) * m_dims[0] + x;
  }
  int ownerOf(const Vec3 &p) const { return m_owner[cellOf(p)]; }
  int ownerOfCell(std::size_t cell) const { return m_owner[cell]; }
  const std::vector<int> &owners() const { return m_owner; }
  int rank() const { return m_rank; }
  int size() const { return m_size; }

  /// Sets the owner rank of every cell (the same map on every rank) and the neighbour ranks.
  void assignOwners(std::vector<int> owner);

  /// Ranks other than this one that own a cell adjacent to one of this rank's cells (sorted).
  const std::vector<int> &neighborRanks() const { return m_neighbors; }
  /// Ranks other than the owner of `cell` that own any of the 27 cells around it, appended to out.
  void foreignOwnersAround(std::size_t cell, std::vector<int> &out) const;

  /// The same ranks, from a table made once per owner map: [first, last) of a cell's ranks, in
  /// the order foreignOwnersAround gives them. The halo asks this for every particle each step.
  struct RankRange {
    const int *first, *last;
    const int *begin() const { return first; }
    const int *end() const { return last; }
  };
  RankRange foreignOwnersOf(std::size_t cell) const {
    return {m_foreign.data() + m_foreign_offset[cell], m_foreign.data() + m_foreign_offset[cell + 1]};
  }

private:
  void findNeighborRanks();
  void tabulateForeignOwners();

  Vec3 m_lo;
  Vec3 m_width;
  std::array<int, 3> m_dims{};
  int m_rank, m_size;
  std::vector<int> m_owner;
  std::vector<int> m_neighbors;
  std::vector<std::size_t> m_foreign_offset; ///< per cell, into m_foreign (cellCount() + 1 entries)
  std::vector<int> m_foreign;               ///< foreignOwnersAround of every cell, one after the other
};

} // namespace mps
