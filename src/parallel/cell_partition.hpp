#pragma once
// Cell partitioners: functions that assign the cells of a CellDecomposition's grid to ranks
// from a work weight per cell. They are pure (no MPI): LoadBalancer runs one on rank 0 and
// broadcasts its owner map.
//
//   partitionSlabs      contiguous slabs along x with equal total weight (no library);
//   partitionCellGraph  METIS on the cell graph: vertices are cells weighted by their work,
//                       edges join the 26 neighbours of a cell (the halo stencil) weighted by
//                       the work on both sides, so that a cut through air costs little and a
//                       cut through water costs the ghosts it creates.
#include "core/model_choices.hpp"

#include <array>
#include <vector>

namespace mps {

/// Owner rank of every cell (index (z * ny + y) * nx + x), slabs along x.
std::vector<int> partitionSlabs(const std::array<int, 3> &dims, const std::vector<double> &cell_weight, int parts);

/// Owner rank of every cell from METIS (recursive bisection up to 8 parts, k-way beyond).
/// Throws std::runtime_error when METIS reports an error.
std::vector<int> partitionCellGraph(const std::array<int, 3> &dims, const std::vector<double> &cell_weight, int parts);

} // namespace mps
