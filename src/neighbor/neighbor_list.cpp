#include "neighbor/neighbor_list.hpp"

#include <algorithm>
#include <array>
#include <cmath>
#include <limits>
#include <stdexcept>

namespace mps {

namespace {

/// Bins of r / n, searched n bins out, less the runs of bins that lie wholly beyond the radius:
/// for n = 4, 9.6 r^3 of candidates for the sphere's 4.2 r^3, against 15.6 r^3 for n = 2 and
/// 27 r^3 for 3^3 bins of r; fewer candidates, but more runs of bins (kNeighborBinsPerRadius).
constexpr int kMaxReach = kNeighborBinsPerRadius;

class CellBins {
public:
  /// Bins on a fixed grid (the particles' cell order), or over the positions' bounding box.
  CellBins(const std::vector<Vec3> &positions, const CellGrid &grid, double radius)
      : m_size(grid.cellSize()), m_reach(static_cast<int>(std::ceil(radius / m_size * (1 - 1e-12)))), m_grid(grid) {
    fill(positions);
    pruneStencil(radius);
  }
  CellBins(const std::vector<Vec3> &positions, double radius)
      : m_size(radius / kMaxReach), m_reach(kMaxReach), m_grid(boundingGrid(positions, radius / kMaxReach)) {
    fill(positions);
    pruneStencil(radius);
  }

  /// For each (dz, dy) the x reach whose bins can hold a point within `radius` of a point in
  /// the centre bin (-1: none).
  void pruneStencil(double radius) {
    const int reach = m_reach;
    for (int dz = -reach; dz <= reach; ++dz)
      for (int dy = -reach; dy <= reach; ++dy) {
        const double gz = std::max(0, std::abs(dz) - 1) * m_size, gy = std::max(0, std::abs(dy) - 1) * m_size;
        const double left = radius * radius - gz * gz - gy * gy;
        m_x_reach[dz + kMaxReach][dy + kMaxReach] =
            left < 0 ? -1 : std::min(reach, 1 + static_cast<int>(std::floor(std::sqrt(left) / m_size)));
      }
  }

  static CellGrid boundingGrid(const std::vector<Vec3> &positions, double cell_size) {
    Vec3 lo{std::numeric_limits<double>::max(), std::numeric_limits<double>::max(), std::numeric_limits<double>::max()};
    Vec3 hi = -lo;
    for (const Vec3 &p : positions)
      for (int d = 0; d < 3; ++d) {
        if (!std::isfinite(p[d])) continue; // binned into cell 0; the step's health check reports it
        lo[d] = std::min(lo[d], p[d]);
        hi[d] = std::max(hi[d], p[d]);
      }
    if (positions.empty()) lo = hi = Vec3{};
    std::size_t cells = 1;
    for (int d = 0; d < 3; ++d) cells *= static_cast<std::size_t>(std::floor((hi[d] - lo[d]) / cell_size)) + 1;
    if (cells > 32 * positions.size() + 1000000) throw std::runtime_error("CellBins: particle cloud far too spread out");
    return CellGrid(lo, hi, cell_size);
  }

  /// Bins the positions over the box of the grid's cells that holds them (on a rank of several,
  /// its part of the tank), so that the passes over the bins below scale with the rank's region.
  /// The box's bins are the grid's, in the same z, y, x order: the search visits the same
  /// candidates in the same order as over the whole grid.
  void fill(const std::vector<Vec3> &positions) {
    std::array<int, 3> lo{}, hi{};
    if (!positions.empty()) {
      lo = hi = m_grid.cellOf(positions[0]);
      for (const Vec3 &p : positions) {
        const std::array<int, 3> c = m_grid.cellOf(p);
        for (int d = 0; d < 3; ++d) {
          lo[d] = std::min(lo[d], c[d]);
          hi[d] = std::max(hi[d], c[d]);
        }
      }
    }
    m_lo = lo;
    for (int d = 0; d < 3; ++d) m_dims[d] = hi[d] - lo[d] + 1;
    const std::size_t cells = static_cast<std::size_t>(m_dims[0]) * m_dims[1] * m_dims[2];
    // a counting sort: bin counts summed to each bin's end, then filled from the last particle
    // back, which leaves every bin's start and keeps each bin in index order
    m_start.assign(cells + 1, 0);
    m_cell_of.resize(positions.size());
    for (std::size_t i = 0; i < positions.size(); ++i) {
      m_cell_of[i] = flat(cellOf(positions[i]));
      ++m_start[m_cell_of[i]];
    }
    for (std::size_t c = 1; c < cells; ++c) m_start[c] += m_start[c - 1];
    m_start[cells] = static_cast<std::int64_t>(positions.size());
    m_sorted.resize(positions.size());
    for (std::size_t i = positions.size(); i-- > 0;) m_sorted[--m_start[m_cell_of[i]]] = static_cast<std::int32_t>(i);
    // the positions in bin order too: a search reads its candidates' positions in sequence
    m_sorted_position.resize(positions.size());
    for (std::size_t s = 0; s < positions.size(); ++s) m_sorted_position[s] = positions[m_sorted[s]];
  }

  /// A point's bin, counted from the box's first bin.
  std::array<int, 3> cellOf(const Vec3 &p) const {
    const std::array<int, 3> c = m_grid.cellOf(p);
    return {c[0] - m_lo[0], c[1] - m_lo[1], c[2] - m_lo[2]};
  }
  std::size_t flat(const std::array<int, 3> &c) const {
    return (static_cast<std::size_t>(c[2]) * m_dims[1] + c[1]) * m_dims[0] + c[0];
  }

  /// Calls run(x0, x1, y, z) for every run of bins [x0, x1] along x, in line (y, z), near bin c
  /// that can hold a neighbour, in z, y order; stops early when run returns true, and returns
  /// whether it did.
  template <class F> bool forEachRun(const std::array<int, 3> &c, F &&run) const {
    const int reach = m_reach;
    for (int dz = -reach; dz <= reach; ++dz) {
      const int z = c[2] + dz;
      if (z < 0 || z >= m_dims[2]) continue;
      for (int dy = -reach; dy <= reach; ++dy) {
        const int y = c[1] + dy, xr = m_x_reach[dz + kMaxReach][dy + kMaxReach];
        if (y < 0 || y >= m_dims[1] || xr < 0) continue;
        if (run(std::max(0, c[0] - xr), std::min(m_dims[0] - 1, c[0] + xr), y, z)) return true;
      }
    }
    return false;
  }

  /// Writes every particle other than i in the bins near c at a squared distance from pi not
  /// at or beyond wide2 into wide[count_wide ...], and those also under narrow2 into
  /// narrow[count_narrow ...] (when narrow is not null), in the bins' order, growing the buffers
  /// as needed and advancing the counts. Each candidate is written and then kept or overwritten
  /// by counting the test's outcome, so that the loop takes no branch on it.
  void collectNear(const std::array<int, 3> &c, std::size_t i, const Vec3 &pi, double wide2, double narrow2,
                   std::vector<std::int32_t> &wide, std::size_t &count_wide, std::vector<std::int32_t> *narrow,
                   std::size_t &count_narrow) const {
    const std::int32_t self = static_cast<std::int32_t>(i);
    forEachRun(c, [&](int x0, int x1, int y, int z) {
      const std::int64_t s0 = m_start[flat({x0, y, z})], s1 = m_start[flat({x1, y, z}) + 1];
      const std::size_t run = static_cast<std::size_t>(s1 - s0);
      if (wide.size() < count_wide + run) wide.resize(2 * (count_wide + run));
      if (narrow && narrow->size() < count_narrow + run) narrow->resize(2 * (count_narrow + run));
      std::int32_t *out_wide = wide.data() + count_wide;
      std::int32_t *out_narrow = narrow ? narrow->data() + count_narrow : nullptr;
      std::size_t kept_wide = 0, kept_narrow = 0;
      for (std::int64_t s = s0; s < s1; ++s) {
        const std::int32_t j = m_sorted[s];
        const double r2 = norm2(m_sorted_position[s] - pi);
        const bool other = j != self;
        out_wide[kept_wide] = j;
        kept_wide += static_cast<std::size_t>(other & !(r2 >= wide2)); // a NaN distance is kept, as a neighbour
        if (out_narrow) {
          out_narrow[kept_narrow] = j;
          kept_narrow += static_cast<std::size_t>(other & (r2 < narrow2));
        }
      }
      count_wide += kept_wide;
      count_narrow += kept_narrow;
      return false;
    });
  }

  /// Where the particles whose rule is `rule` lie, for anyNear: per bin, how many bins up to it
  /// along its x line (inclusive) hold one (`line`: a run of bins [x0, x1] holds one if
  /// line(x1) - line(x0 - 1) > 0), and the same summed over y and z too (`volume`, a summed-volume
  /// table: a box of bins in 8 look-ups).
  struct Holding {
    std::vector<std::int32_t> line, volume;
  };
  Holding binsHolding(const std::vector<RowRule> &rules, RowRule rule) const {
    Holding h;
    h.line.assign(m_start.size() - 1, 0);
    for (std::size_t i = 0; i < rules.size(); ++i)
      if (rules[i] == rule) h.line[m_cell_of[i]] = 1;
    const std::size_t nx = static_cast<std::size_t>(m_dims[0]), plane = nx * static_cast<std::size_t>(m_dims[1]);
    for (std::size_t line = 0; line < h.line.size(); line += nx)
      for (std::size_t x = 1; x < nx; ++x) h.line[line + x] += h.line[line + x - 1];
    h.volume = h.line;
    for (std::size_t z = 0; z < static_cast<std::size_t>(m_dims[2]); ++z)
      for (std::size_t k = z * plane + nx; k < (z + 1) * plane; ++k) h.volume[k] += h.volume[k - nx];
    for (std::size_t k = plane; k < h.volume.size(); ++k) h.volume[k] += h.volume[k - plane];
    return h;
  }

  /// True when a bin that collectNear(c) visits holds one of the particles `holding` counts:
  /// none in the cube of bins around c (8 look-ups) settles most, else one look-up per run of bins.
  bool anyNear(const std::array<int, 3> &c, const Holding &holding) const {
    const int reach = m_reach;
    if (countInBox(holding.volume, {c[0] - reach, c[1] - reach, c[2] - reach}, {c[0] + reach, c[1] + reach, c[2] + reach}) == 0)
      return false; // the runs lie inside the cube
    return forEachRun(c, [&](int x0, int x1, int y, int z) {
      const std::int32_t before = x0 > 0 ? holding.line[flat({x0 - 1, y, z})] : 0;
      return holding.line[flat({x1, y, z})] > before;
    });
  }

  /// Particles counted in the bins [lo, hi] (clipped to the grid), from a summed-volume table.
  std::int32_t countInBox(const std::vector<std::int32_t> &volume, std::array<int, 3> lo, std::array<int, 3> hi) const {
    for (int d = 0; d < 3; ++d) {
      lo[d] = std::max(lo[d], 0);
      hi[d] = std::min(hi[d], m_dims[d] - 1);
      if (lo[d] > hi[d]) return 0;
    }
    const auto at = [&](int x, int y, int z) -> std::int32_t {
      return x < 0 || y < 0 || z < 0 ? 0 : volume[flat({x, y, z})];
    };
    const int x0 = lo[0] - 1, y0 = lo[1] - 1, z0 = lo[2] - 1, x1 = hi[0], y1 = hi[1], z1 = hi[2];
    return at(x1, y1, z1) - at(x0, y1, z1) - at(x1, y0, z1) - at(x1, y1, z0) + at(x0, y0, z1) + at(x0, y1, z0) +
           at(x1, y0, z0) - at(x0, y0, z0);
  }

private:
  double m_size;
  int m_reach; ///< bins searched out from the centre bin: radius / m_size, rounded up
  CellGrid m_grid;
  int m_x_reach[2 * kMaxReach + 1][2 * kMaxReach + 1] = {};
  std::array<int, 3> m_lo{};   ///< the box's first bin, in the grid's cells
  std::array<int, 3> m_dims{}; ///< the box's bins along x, y, z
  std::vector<std::int64_t> m_start;
  std::vector<std::size_t> m_cell_of;
  std::vector<std::int32_t> m_sorted;
  std::vector<Vec3> m_sorted_position;
};

} // namespace

void buildNeighborList(const std::vector<Vec3> &positions, std::size_t owned_count, double wide_radius,
                       double narrow_radius, const std::function<bool(std::size_t)> &needs_row, NeighborList &out) {
  std::vector<RowRule> rules(positions.size(), RowRule::Never);
  for (std::size_t i = 0; i < owned_count; ++i) rules[i] = !needs_row || needs_row(i) ? RowRule::Always : RowRule::Never;
  buildNeighborList(positions, owned_count, wide_radius, narrow_radius, rules, out);
}

namespace {
void buildRows(const std::vector<Vec3> &positions, std::size_t owned_count, double wide_radius, double narrow_radius,
               const std::vector<RowRule> &rules, const CellBins &bins, NeighborList &out) {
  if (positions.size() > static_cast<std::size_t>(std::numeric_limits<std::int32_t>::max()))
    throw std::runtime_error("buildNeighborList: more particles on one rank than 32-bit indices hold");
  if (rules.size() != positions.size()) throw std::invalid_argument("buildNeighborList: one rule per position");
  const CellBins::Holding anchored = bins.binsHolding(rules, RowRule::Always);
  const double wide2 = wide_radius * wide_radius, narrow2 = narrow_radius * narrow_radius;
  NeighborRows &wide = out.wide, &narrow = out.narrow_rows;
  wide.offset.assign(1, 0);
  narrow.offset.assign(1, 0);
  out.has_row.assign(owned_count, 0);
  // at equal radii (the default's 2.1 l0 for both) the narrow list is the wide one: written once
  const bool same = narrow_radius >= wide_radius;
  // the index arrays serve as buffers up to the counts: the last build's sizes and a quarter
  std::size_t count_wide = 0, count_narrow = 0;
  wide.index.resize(wide.index.size() + wide.index.size() / 4 + 64);
  if (!same) narrow.index.resize(narrow.index.size() + narrow.index.size() / 4 + 64);
  std::vector<std::int32_t> *narrow_buffer = same ? nullptr : &narrow.index;
  for (std::size_t i = 0; i < owned_count; ++i) {
    const Vec3 &pi = positions[i];
    const auto cell = bins.cellOf(pi);
    const bool row = rules[i] == RowRule::Always || (rules[i] == RowRule::NearAlways && bins.anyNear(cell, anchored));
    if (row) {
      out.has_row[i] = 1;
      bins.collectNear(cell, i, pi, wide2, narrow2, wide.index, count_wide, narrow_buffer, count_narrow);
    }
    wide.offset.push_back(static_cast<std::int64_t>(count_wide));
    if (!same) narrow.offset.push_back(static_cast<std::int64_t>(count_narrow));
  }
  wide.index.resize(count_wide);
  if (!same) narrow.index.resize(count_narrow);
  out.narrow_is_wide = same;
  if (same) {
    narrow.offset.assign(1, 0); // the last build's narrow rows, if the radii differed then
    narrow.index = {};
  }
}

} // namespace

void buildNeighborList(const std::vector<Vec3> &positions, std::size_t owned_count, double wide_radius,
                       double narrow_radius, const std::vector<RowRule> &rules, NeighborList &out) {
  const CellBins bins(positions, wide_radius);
  buildRows(positions, owned_count, wide_radius, narrow_radius, rules, bins, out);
}

void buildNeighborList(const std::vector<Vec3> &positions, std::size_t owned_count, double wide_radius,
                       double narrow_radius, const std::vector<RowRule> &rules, const CellGrid &grid,
                       NeighborList &out) {
  if (grid.cellSize() * kMaxReach < wide_radius * (1 - 1e-12))
    throw std::invalid_argument("buildNeighborList: the grid's cells are narrower than the wide radius / kNeighborBinsPerRadius");
  const CellBins bins(positions, grid, wide_radius);
  buildRows(positions, owned_count, wide_radius, narrow_radius, rules, bins, out);
}

} // namespace mps
