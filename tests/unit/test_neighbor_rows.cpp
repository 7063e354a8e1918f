// Cell order of the particles and the neighbour list's row rules: the pieces that let the cost
// follow the water (ARCHITECTURE.md, "One neighbour list per step").
#include "neighbor/neighbor_list.hpp"
#include "particles/cell_grid.hpp"

#include <catch2/catch.hpp>

#include <algorithm>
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

TEST_CASE("a NearAlways particle gets a row only near an Always particle", "[neighbors]") {
  // a row of particles along x at l0 = 0.01: an Always (fluid) particle at x = 0, NearAlways
  // (wall) particles at 0.01 .. 0.29; bins of re/2 searched two bins out reach 1.25 re at most
  const double re = 0.041;
  std::vector<Vec3> x;
  std::vector<RowRule> rules;
  x.push_back({0, 0, 0});
  rules.push_back(RowRule::Always);
  for (int i = 1; i < 30; ++i) {
    x.push_back({0.01 * i, 0, 0});
    rules.push_back(RowRule::NearAlways);
  }
  NeighborList list;
  buildNeighborList(x, x.size(), re, 0.021, rules, list);
  CHECK(list.hasRow(0));
  for (std::size_t i = 1; i < x.size(); ++i) {
    INFO("particle at x = " << x[i].x);
    if (x[i].x < re) CHECK(list.hasRow(i)); // within reach of the fluid: always a row
    if (x[i].x > 1.5 * re) CHECK_FALSE(list.hasRow(i)); // far away: dry, no row
    if (!list.hasRow(i)) CHECK(list.wide.end(i) == list.wide.begin(i));
  }
  // the row of particle 1 holds its neighbours within re, the Always particle among them
  const auto first = list.wide.index.begin() + list.wide.begin(1), last = list.wide.index.begin() + list.wide.end(1);
  CHECK(std::find(first, last, 0) != last);
  CHECK(list.wide.end(1) - list.wide.begin(1) == 5); // x = 0, 0.02, 0.03, 0.04, 0.05 (0.01 is itself)
}

TEST_CASE("the pruned bin search finds exactly the pairs within each radius", "[neighbors]") {
  // random points against an all-pairs search, binned over the bounding box and on a grid
  std::mt19937 random(11);
  std::uniform_real_distribution<double> u(0.0, 0.1);
  std::vector<Vec3> x(1500);
  for (Vec3 &p : x) p = {u(random), u(random), 0.5 * u(random)};
  const double wide = 0.0201, narrow = 0.0105;
  const CellGrid grid({0, 0, 0}, {0.1, 0.1, 0.05}, wide / kNeighborBinsPerRadius);
  const std::vector<RowRule> all(x.size(), RowRule::Always);
  NeighborList boxed, gridded;
  buildNeighborList(x, x.size(), wide, narrow, nullptr, boxed);
  buildNeighborList(x, x.size(), wide, narrow, all, grid, gridded);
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
    for (const NeighborList *list : {&boxed, &gridded}) {
      const std::set<std::int32_t> found_wide(list->wide.index.begin() + list->wide.begin(i),
                                              list->wide.index.begin() + list->wide.end(i));
      const std::set<std::int32_t> found_narrow(list->narrow.index.begin() + list->narrow.begin(i),
                                                list->narrow.index.begin() + list->narrow.end(i));
      wrong += (found_wide != expected_wide) + (found_narrow != expected_narrow);
    }
  }
  INFO(pairs << " pairs within the wide radius");
  CHECK(pairs > 10 * x.size()); // the test has neighbours to find
  CHECK(wrong == 0);
}
