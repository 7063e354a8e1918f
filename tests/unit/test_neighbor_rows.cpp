// Cell order of the particles and the neighbour list's row rules: the pieces that let the cost
// follow the water (ARCHITECTURE.md, "One neighbour list per step").
#include "neighbor/neighbor_list.hpp"
#include "particles/cell_grid.hpp"

#include <catch2/catch.hpp>

#include <algorithm>
#include <cmath>
#include <random>
#include <set>

using namespace mps;

TEST_CASE("CellGrid sorts a shuffled lattice into cell order, stably", "[order]") {
  std::vector<Vec3> x;
  for (int k = 0; k < 6; ++k)
    for (int j = 0; j < 5; ++j)
      for (int i = 0; i < 7; ++i) x.push_back({0.01 * i, 0.01 * j, 0.01 * k});
  std::mt19937 random(7);
  std::shuffle(x.begin(), x.end(), random);
  const CellGrid order({0, 0, 0}, {0.07, 0.05, 0.06}, 0.02);
  REQUIRE_FALSE(order.isSorted(x, x.size())); // the check can fail
  const std::vector<std::int32_t> perm = order.permutation(x, x.size());
  std::vector<std::int32_t> seen(perm);
  std::sort(seen.begin(), seen.end());
  for (std::size_t k = 0; k < seen.size(); ++k) REQUIRE(seen[k] == static_cast<std::int32_t>(k)); // a permutation
  std::vector<Vec3> sorted;
  for (std::int32_t p : perm) sorted.push_back(x[static_cast<std::size_t>(p)]);
  CHECK(order.isSorted(sorted, sorted.size()));
  // stable: sorting the sorted set again leaves it in place
  const std::vector<std::int32_t> again = order.permutation(sorted, sorted.size());
  for (std::size_t k = 0; k < again.size(); ++k) CHECK(again[k] == static_cast<std::int32_t>(k));
}

TEST_CASE("CellGrid's permutation is the stable sort by cell on a grid of many cells", "[order]") {
  // 240 000 cells, more than one radix pass of 2 048: half the points crowd into a few cells (ties
  // that stability must keep in index order), half spread over the grid
  const CellGrid grid({0, 0, 0}, {1.0, 0.6, 0.4}, 0.01);
  REQUIRE(grid.cellCount() > 2048u * 2048u / 20);
  std::mt19937 random(3);
  std::uniform_real_distribution<double> u(0.0, 1.0);
  std::vector<Vec3> x(6000);
  for (std::size_t i = 0; i < x.size(); ++i)
    x[i] = i % 2 ? Vec3{u(random), 0.6 * u(random), 0.4 * u(random)} : Vec3{0.5 + 0.02 * u(random), 0.3, 0.2 + 0.02 * u(random)};
  std::vector<std::int32_t> expected(x.size());
  for (std::size_t i = 0; i < x.size(); ++i) expected[i] = static_cast<std::int32_t>(i);
  std::stable_sort(expected.begin(), expected.end(), [&](std::int32_t a, std::int32_t b) {
    return grid.flat(grid.cellOf(x[static_cast<std::size_t>(a)])) < grid.flat(grid.cellOf(x[static_cast<std::size_t>(b)]));
  });
  CHECK(grid.permutation(x, x.size()) == expected);
}

TEST_CASE("a NearAlways particle gets a row only near an Always particle", "[neighbors]") {
  // a row of particles along x at l0 = 0.01: an Always (fluid) particle at x = 0.15, NearAlways
  // (wall) particles at 0.01 .. 0.29 on both sides of it; bins of re/n searched n bins out reach
  // re + re/n along x, so with n = 2 to 4 the last particle with a row is within 1.5 re. The
  // fluid sits at the edge of some walls' search runs (the first bin of a run counts too)
  const double re = 0.041, fluid_x = 0.15;
  std::vector<Vec3> x;
  std::vector<RowRule> rules;
  for (int i = 1; i < 30; ++i) {
    x.push_back({0.01 * i, 0, 0});
    rules.push_back(std::abs(0.01 * i - fluid_x) < 1e-9 ? RowRule::Always : RowRule::NearAlways);
  }
  const std::size_t fluid = 14;
  REQUIRE(rules[fluid] == RowRule::Always);
  std::vector<NeighborList> lists(4);
  buildNeighborList(x, x.size(), re, 0.021, rules, lists[0]);
  for (int bins = 2; bins <= kNeighborBinsPerRadius; ++bins)
    buildNeighborList(x, x.size(), re, 0.021, rules, CellGrid({0, 0, 0}, {0.3, 0.01, 0.01}, re / bins),
                      lists[bins - 1]);
  for (const NeighborList &list : lists) {
    CHECK(list.hasRow(fluid));
    for (std::size_t i = 0; i < x.size(); ++i) {
      INFO("particle at x = " << x[i].x);
      const double distance = std::abs(x[i].x - fluid_x);
      if (distance < re) CHECK(list.hasRow(i)); // within reach of the fluid: always a row
      if (distance > 1.5 * re) CHECK_FALSE(list.hasRow(i)); // far away: dry, no row
      if (!list.hasRow(i)) CHECK(list.wide.end(i) == list.wide.begin(i));
    }
    // the row of the wall next to the fluid holds its neighbours within re, the fluid among them
    const std::size_t next = fluid + 1;
    const auto first = list.wide.index.begin() + list.wide.begin(next), last = list.wide.index.begin() + list.wide.end(next);
    CHECK(std::find(first, last, static_cast<std::int32_t>(fluid)) != last);
    CHECK(list.wide.end(next) - list.wide.begin(next) == 8); // 4 on each side within 0.041 (itself excluded)
  }
}

TEST_CASE("the pruned bin search finds exactly the pairs within each radius", "[neighbors]") {
  // random points against an all-pairs search, binned over the bounding box and on grids of 2, 3
  // and 4 cells per wide radius; at equal radii the narrow list is the wide one
  std::mt19937 random(11);
  std::uniform_real_distribution<double> u(0.0, 0.1);
  std::vector<Vec3> x(1500);
  for (Vec3 &p : x) p = {u(random), u(random), 0.5 * u(random)};
  const double wide = 0.0201;
  const std::vector<RowRule> all(x.size(), RowRule::Always);
  for (const double narrow : {0.0105, wide}) {
    std::vector<NeighborList> lists(4);
    buildNeighborList(x, x.size(), wide, narrow, nullptr, lists[0]);
    for (int bins = 2; bins <= kNeighborBinsPerRadius; ++bins)
      buildNeighborList(x, x.size(), wide, narrow, all, CellGrid({0, 0, 0}, {0.1, 0.1, 0.05}, wide / bins),
                        lists[bins - 1]);
    std::size_t wrong = 0, pairs = 0;
    for (std::size_t i = 0; i < x.size(); ++i) {
      std::set<std::int32_t> expected_wide, expected_narrow;
      for (std::size_t j = 0; j < x.size(); ++j) {
        if (j == i) continue;
        const double r2 = norm2(x[j] - x[i]);
        if (r2 < wide * wide) expected_wide.insert(static_cast<std::int32_t>(j));
        if (r2 < narrow * narrow) expected_narrow.insert(static_cast<std::int32_t>(j));
      }
      pairs += expected_wide.size();
      for (const NeighborList &list : lists) {
        const std::set<std::int32_t> found_wide(list.wide.index.begin() + list.wide.begin(i),
                                                list.wide.index.begin() + list.wide.end(i));
        const std::set<std::int32_t> found_narrow(list.narrow().index.begin() + list.narrow().begin(i),
                                                  list.narrow().index.begin() + list.narrow().end(i));
        wrong += (found_wide != expected_wide) + (found_narrow != expected_narrow);
      }
    }
    INFO(pairs << " pairs within the wide radius, narrow radius " << narrow);
    CHECK(pairs > 10 * x.size()); // the test has neighbours to find
    CHECK(wrong == 0);
  }
}

TEST_CASE("in 3D a NearAlways particle gets a row within the radius of an Always one, none far away", "[neighbors]") {
  // random points, a third of those with x < 0.025 Always (fluid), the rest NearAlways (walls): a wall within re of a
  // fluid particle has a row; one beyond re + 2 sqrt(3) bins (the farthest that a visited bin can
  // hold) has none. A wrong look-up table for the dry test would drop walls next to the fluid.
  std::mt19937 random(5);
  std::uniform_real_distribution<double> u(0.0, 0.1);
  std::vector<Vec3> x(3000);
  std::vector<RowRule> rules(x.size());
  for (std::size_t i = 0; i < x.size(); ++i) {
    x[i] = {u(random), 0.6 * u(random), 0.8 * u(random)};
    rules[i] = x[i].x < 0.025 && i % 3 == 0 ? RowRule::Always : RowRule::NearAlways;
  }
  const double re = 0.0121;
  for (int bins = 2; bins <= kNeighborBinsPerRadius + 1; ++bins) { // the last: bins over the bounding box
    NeighborList list;
    if (bins <= kNeighborBinsPerRadius)
      buildNeighborList(x, x.size(), re, re, rules, CellGrid({0, 0, 0}, {0.1, 0.06, 0.08}, re / bins), list);
    else
      buildNeighborList(x, x.size(), re, re, rules, list);
    const double bin = re / std::min(bins, kNeighborBinsPerRadius);
    std::size_t near = 0, far = 0, wrong = 0;
    for (std::size_t i = 0; i < x.size(); ++i) {
      double nearest = 1e9;
      for (std::size_t j = 0; j < x.size(); ++j)
        if (j != i && rules[j] == RowRule::Always) nearest = std::min(nearest, std::sqrt(norm2(x[j] - x[i])));
      if (rules[i] == RowRule::Always || nearest < re) {
        ++near;
        wrong += list.hasRow(i) ? 0 : 1;
      } else if (nearest > re + 2 * std::sqrt(3.0) * bin) {
        ++far;
        wrong += list.hasRow(i) ? 1 : 0;
      }
    }
    INFO(bins << " bins a radius: " << near << " particles near the fluid, " << far << " far from it");
    CHECK(near > 300);
    CHECK(far > 300);
    CHECK(wrong == 0);
  }
}
