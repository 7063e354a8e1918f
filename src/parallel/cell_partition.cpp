#include "parallel/cell_partition.hpp"

#include <metis.h>

#include <algorithm>
#include <cmath>
#include <numeric>
#include <stdexcept>
#include <string>

namespace mps {

namespace {

std::size_t cellIndex(const std::array<int, 3> &dims, int x, int y, int z) {
  return (static_cast<std::size_t>(z) * dims[1] + y) * dims[0] + x;
}

/// METIS takes integer weights: work in units of half a fluid particle (wall 0.5 -> 1).
idx_t integerWeight(double work) { return static_cast<idx_t>(std::lround(2.0 * work)); }

/// The cell graph in METIS's CSR form, 26-neighbour stencil.
struct CellGraph {
  std::vector<idx_t> offsets, adjacency, vertex_weight, edge_weight;
};

CellGraph buildCellGraph(const std::array<int, 3> &dims, const std::vector<double> &cell_weight) {
  CellGraph g;
  g.offsets.reserve(cell_weight.size() + 1);
  g.offsets.push_back(0);
  for (double w : cell_weight) g.vertex_weight.push_back(integerWeight(w));
  for (int z = 0; z < dims[2]; ++z)
    for (int y = 0; y < dims[1]; ++y)
      for (int x = 0; x < dims[0]; ++x) {
        const std::size_t c = cellIndex(dims, x, y, z);
        for (int dz = -1; dz <= 1; ++dz)
          for (int dy = -1; dy <= 1; ++dy)
            for (int dx = -1; dx <= 1; ++dx) {
              const int nx = x + dx, ny = y + dy, nz = z + dz;
              if ((dx == 0 && dy == 0 && dz == 0) || nx < 0 || ny < 0 || nz < 0 || nx >= dims[0] || ny >= dims[1] ||
                  nz >= dims[2])
                continue;
              const std::size_t n = cellIndex(dims, nx, ny, nz);
              g.adjacency.push_back(static_cast<idx_t>(n));
              g.edge_weight.push_back(1 + g.vertex_weight[c] + g.vertex_weight[n]);
            }
        g.offsets.push_back(static_cast<idx_t>(g.adjacency.size()));
      }
  return g;
}

} // namespace

std::vector<int> partitionSlabs(const std::array<int, 3> &dims, const std::vector<double> &cell_weight, int parts) {
  std::vector<double> slab(dims[0], 0.0);
  for (std::size_t c = 0; c < cell_weight.size(); ++c) slab[c % dims[0]] += cell_weight[c];
  const double total = std::accumulate(slab.begin(), slab.end(), 0.0);
  std::vector<int> slab_owner(dims[0], 0);
  double below = 0.0;
  for (int x = 0; x < dims[0]; ++x) {
    // the rank whose share of the total weight contains this slab's midpoint
    const double mid = below + 0.5 * slab[x];
    slab_owner[x] = total > 0 ? std::min(parts - 1, static_cast<int>(mid / total * parts)) : x * parts / dims[0];
    below += slab[x];
  }
  std::vector<int> owner(cell_weight.size());
  for (std::size_t c = 0; c < owner.size(); ++c) owner[c] = slab_owner[c % dims[0]];
  return owner;
}

std::vector<int> partitionCellGraph(const std::array<int, 3> &dims, const std::vector<double> &cell_weight, int parts) {
  if (parts <= 1) return std::vector<int>(cell_weight.size(), 0);
  CellGraph g = buildCellGraph(dims, cell_weight);
  idx_t vertices = static_cast<idx_t>(cell_weight.size()), constraints = 1, nparts = parts, cut = 0;
  std::vector<idx_t> part(cell_weight.size(), 0);
  idx_t options[METIS_NOPTIONS];
  METIS_SetDefaultOptions(options);
  options[METIS_OPTION_SEED] = 1; // the same owner map for the same weights
  const bool kway = parts > 8;    // METIS's manual: recursive bisection for a few parts, k-way for many
  if (kway) options[METIS_OPTION_CONTIG] = 1;
  const int status = kway ? METIS_PartGraphKway(&vertices, &constraints, g.offsets.data(), g.adjacency.data(),
                                                g.vertex_weight.data(), nullptr, g.edge_weight.data(), &nparts,
                                                nullptr, nullptr, options, &cut, part.data())
                          : METIS_PartGraphRecursive(&vertices, &constraints, g.offsets.data(), g.adjacency.data(),
                                                     g.vertex_weight.data(), nullptr, g.edge_weight.data(), &nparts,
                                                     nullptr, nullptr, options, &cut, part.data());
  if (status != METIS_OK) throw std::runtime_error("METIS partitioning failed with status " + std::to_string(status));
  return std::vector<int>(part.begin(), part.end());
}

} // namespace mps
