#pragma once
// NeighborList: for every owned particle, the particles (owned or ghost) within a radius, in
// compressed-row form. Built by a cell-linked list (cells of the largest radius) over all
// positions held by the rank; rows exist for owned particles only.
//
// One build gives two lists: `wide` within the Laplacian radius and `narrow` (a subset) within
// the gradient radius, so the two MPS support radii share one binning. Rows of particles for
// which `needs_row` is false (dummies) are left empty. Call after the ghost positions are
// gathered; the lists stay valid as long as the positions they were built from.
#include "core/vec3.hpp"
#include "particles/cell_grid.hpp"

#include <cstdint>
#include <functional>
#include <vector>

namespace mps {

/// The step's grid bins a search radius into this many cells, and a CellGrid for the search needs
/// cells of at least radius / kNeighborBinsPerRadius (coarser grids are searched fewer cells out).
/// Bins of r/2 at 2.1 l0 take a third fewer instructions, but they reach further for the wall row
/// test (RowRule::NearAlways), which changed the coarse Faltinsen run beyond round-off
/// (docs/performance.md, "the neighbour search and the halo"): kept at 4.
constexpr int kNeighborBinsPerRadius = 4;

/// Neighbours in compressed-row form: the neighbours of i are index[offset[i] .. offset[i+1]).
struct NeighborRows {
  std::vector<std::int64_t> offset{0};
  std::vector<std::int32_t> index;

  std::int64_t begin(std::size_t i) const { return offset[i]; }
  std::int64_t end(std::size_t i) const { return offset[i + 1]; }
};

struct NeighborList {
  NeighborRows wide;         ///< |r_ij| < wide radius (Laplacian)
  NeighborRows narrow_rows;  ///< |r_ij| < narrow radius, when it is below the wide one
  bool narrow_is_wide = false; ///< equal radii (the default's 2.1 l0 for both): one list, not a copy
  std::vector<std::uint8_t> has_row; ///< per owned particle: 1 where its rows were built

  /// |r_ij| < narrow radius (number density, gradient, divergence)
  const NeighborRows &narrow() const { return narrow_is_wide ? wide : narrow_rows; }
  bool hasRow(std::size_t i) const { return has_row[i] != 0; }
};

/// Which particles get rows, so that the cost follows the water rather than the tank:
///  Always      a row (fluid);
///  NearAlways  a row only where an Always particle (owned or ghost) lies in the bins within
///              reach, i.e. possibly within the wide radius (walls: a dry wall gets none);
///  Never       no row (dummies).
enum class RowRule : std::uint8_t { Never = 0, Always = 1, NearAlways = 2 };

/// Builds both lists for positions[0 .. owned_count) against all of `positions`.
/// \param needs_row  false for particles that get an empty row (may be empty: all rows)
void buildNeighborList(const std::vector<Vec3> &positions, std::size_t owned_count, double wide_radius,
                       double narrow_radius, const std::function<bool(std::size_t)> &needs_row, NeighborList &out);
/// The same with a rule per particle (owned and ghost: rules.size() == positions.size()).
void buildNeighborList(const std::vector<Vec3> &positions, std::size_t owned_count, double wide_radius,
                       double narrow_radius, const std::vector<RowRule> &rules, NeighborList &out);
/// The same, binned on `grid` (cells at least wide radius / kNeighborBinsPerRadius; searched as many
/// cells out as the radius needs): with the particles in the
/// grid's cell order, every row lists its owned neighbours in nearly ascending index order.
void buildNeighborList(const std::vector<Vec3> &positions, std::size_t owned_count, double wide_radius,
                       double narrow_radius, const std::vector<RowRule> &rules, const CellGrid &grid,
                       NeighborList &out);

} // namespace mps
