// The cell partitioners: equal work per part, every cell assigned, and a cut that follows the
// work (METIS leaves the empty cells where they cost nothing).
#include "parallel/cell_partition.hpp"

#include <catch2/catch.hpp>

#include <algorithm>
#include <numeric>

using namespace mps;

namespace {

/// Work per part of an owner map.
std::vector<double> partWork(const std::vector<int> &owner, const std::vector<double> &weight, int parts) {
  std::vector<double> work(parts, 0.0);
  for (std::size_t c = 0; c < owner.size(); ++c) work[owner[c]] += weight[c];
  return work;
}

double imbalance(const std::vector<double> &work) {
  const double mean = std::accumulate(work.begin(), work.end(), 0.0) / work.size();
  return *std::max_element(work.begin(), work.end()) / mean;
}

/// A 20 x 8 x 10 grid with "water" (weight 8) in the lower 4 layers and one wet wall column.
std::vector<double> sloshedWeights(const std::array<int, 3> &dims) {
  std::vector<double> w(static_cast<std::size_t>(dims[0]) * dims[1] * dims[2], 0.0);
  for (int z = 0; z < dims[2]; ++z)
    for (int y = 0; y < dims[1]; ++y)
      for (int x = 0; x < dims[0]; ++x) {
        const bool water = z < 4 || (x < 3 && z < 8); // a run-up on the left wall
        w[(static_cast<std::size_t>(z) * dims[1] + y) * dims[0] + x] = water ? 8.0 : 0.0;
      }
  return w;
}

} // namespace

TEST_CASE("METIS gives every part the same work within 5 %", "[partition]") {
  const std::array<int, 3> dims{20, 8, 10};
  const std::vector<double> weight = sloshedWeights(dims);
  for (int parts : {2, 3, 4, 7, 12}) {
    const std::vector<int> owner = partitionCellGraph(dims, weight, parts);
    REQUIRE(owner.size() == weight.size());
    CHECK(*std::min_element(owner.begin(), owner.end()) == 0);
    CHECK(*std::max_element(owner.begin(), owner.end()) == parts - 1);
    INFO(parts << " parts");
    CHECK(imbalance(partWork(owner, weight, parts)) < 1.05);
  }
}

TEST_CASE("one part takes every cell", "[partition]") {
  const std::array<int, 3> dims{5, 4, 3};
  const std::vector<int> owner = partitionCellGraph(dims, std::vector<double>(60, 1.0), 1);
  CHECK(std::all_of(owner.begin(), owner.end(), [](int o) { return o == 0; }));
}

TEST_CASE("slabs split the work along x", "[partition]") {
  const std::array<int, 3> dims{20, 8, 10};
  const std::vector<double> weight = sloshedWeights(dims);
  const std::vector<int> owner = partitionSlabs(dims, weight, 2);
  // each x column has one owner, and the owners do not decrease along x
  for (std::size_t c = 0; c < owner.size(); ++c) CHECK(owner[c] == owner[c % dims[0]]);
  for (int x = 1; x < dims[0]; ++x) CHECK(owner[x] >= owner[x - 1]);
  CHECK(imbalance(partWork(owner, weight, 2)) < 1.15); // slabs are whole columns: coarse steps
}
