#pragma once
// The axes a run resolves. A 3D run (tank.dimensions 3) resolves x, y and z. A 2D run
// (tank.dimensions 2) resolves the x-z plane: every particle stands at the tank's mid-breadth,
// y = tank.width / 2, with zero y-velocity, and nothing varies along y, so the y axis has no
// wall layers, one lattice point and one cell, and no wall plane to mirror in or clamp at.
// D of eqs. (4)-(8) is the number of resolved axes.

namespace mps {

/// True for the axes (0 x, 1 y, 2 z) that a run of `dimensions` (2 or 3) resolves.
constexpr bool resolvesAxis(int dimensions, int axis) { return dimensions == 3 || axis != 1; }

} // namespace mps
