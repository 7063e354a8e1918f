#pragma once
// cellIndexAlong: the cell of a coordinate along one axis of a uniform grid, the one rule that
// CellGrid (particle order, neighbour bins) and CellDecomposition (owner cells) share.
#include <limits>

namespace mps {

/// floor(offset / width) clamped to [0, cells - 1]; 0 for a NaN or infinite quotient (the step's
/// health check reports such a particle). Inline: it is asked for every particle several times a
/// step (bins, cell order, halo, migration).
inline int cellIndexAlong(double offset, double width, int cells) {
  const double f = offset / width;
  if (f >= 0 && f < cells) return static_cast<int>(f); // truncation is floor for f >= 0
  if (f >= cells && f <= std::numeric_limits<double>::max()) return cells - 1;
  return 0; // below the first cell, NaN or infinite
}

} // namespace mps
