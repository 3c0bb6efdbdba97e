// The cell lists (sim/cell_grid.h) by their properties, in a box that is neither cubic nor
// a whole number of cells: cells at least min_size wide that tile the extent; every point in the
// cell whose edges hold it, a point beyond the box in the outermost real cell (never the ghost
// layer); the 27 neighbours and the 9 new ones after a move, as sets of cells; the crossing slabs
// open at the outer cells; the lists as balls are inserted and removed.
#include <gtest/gtest.h>

#include <algorithm>
#include <iterator>
#include <set>
#include <vector>

#include "sim/cell_grid.h"

namespace {

using sim::Vec3;

const Vec3 kOrigin(-2.0, 0.5, -7.25), kExtent(5.0, 7.7, 13.0);
constexpr double kMinSize = 1.3;

// The cell at real indices (i, j, k), 1-based, through the strides.
int cell_at(const sim::CellGrid& g, int i, int j, int k) { return i * g.stride(0) + j * g.stride(1) + k * g.stride(2); }

TEST(CellGrid, CellsAtLeastMinSizeTileTheExtent) {
  const sim::CellGrid g(kOrigin, kExtent, kMinSize);
  const int expected[3] = {3, 5, 10};  // floor(extent / 1.3)
  for (int a = 0; a < 3; ++a) {
    EXPECT_EQ(g.real_cells(a), expected[a]) << a;
    EXPECT_GE(g.size(a), kMinSize) << a;
    EXPECT_NEAR(g.size(a) * g.real_cells(a), kExtent[a], 1e-12) << a;
    EXPECT_DOUBLE_EQ(g.lower_edge(a, 1), kOrigin[a]) << a;
  }
  EXPECT_EQ(g.count(), 5 * 7 * 12);  // with a ghost layer on each side
  // A box thinner than one cell still has one.
  const sim::CellGrid thin(kOrigin, Vec3(0.5, 7.7, 13.0), kMinSize);
  EXPECT_EQ(thin.real_cells(0), 1);
}

TEST(CellGrid, EveryPointIsInTheCellWhoseEdgesHoldItAndPointsBeyondInTheOutermost) {
  const sim::CellGrid g(kOrigin, kExtent, kMinSize);
  for (int a = 0; a < 3; ++a)
    for (int i = 1; i <= g.real_cells(a); ++i)
      for (const double f : {1e-9, 0.5, 0.999}) {
        Vec3 r = kOrigin + 0.5 * kExtent;
        r[a] = g.lower_edge(a, i) + f * g.size(a);
        EXPECT_EQ(g.index(g.cell_of(r), a), i) << "axis " << a << " cell " << i << " at " << f;
      }
  for (int a = 0; a < 3; ++a)
    for (const double beyond : {-1e6, -0.01, 0.0}) {
      Vec3 lo = kOrigin + 0.5 * kExtent, hi = lo;
      lo[a] = kOrigin[a] + beyond;
      hi[a] = kOrigin[a] + kExtent[a] - beyond;
      EXPECT_EQ(g.index(g.cell_of(lo), a), 1) << a << " " << beyond;
      EXPECT_EQ(g.index(g.cell_of(hi), a), g.real_cells(a)) << a << " " << beyond;
      EXPECT_LT(g.cell_of(hi), g.count());
    }
  // A point's cell through the strides, every axis at once: 2.6 / (5 / 3), 3.6 / 1.54, 6 / 1.3.
  EXPECT_EQ(g.cell_of(kOrigin + Vec3(2.6, 3.6, 6.0)), cell_at(g, 2, 3, 5));
}

TEST(CellGrid, NeighboursAreThe27AroundAndAMoveBringsExactlyTheNewLayer) {
  const sim::CellGrid g(kOrigin, kExtent, kMinSize);
  const int c = cell_at(g, 2, 3, 5);
  auto around = [&](int cell) {
    std::set<int> s;
    for (int o : g.neighbours()) s.insert(cell + o);
    return s;
  };
  std::set<int> expected;
  for (int k = 4; k <= 6; ++k)
    for (int j = 2; j <= 4; ++j)
      for (int i = 1; i <= 3; ++i) expected.insert(cell_at(g, i, j, k));
  EXPECT_EQ(around(c), expected);
  for (int a = 0; a < 3; ++a)
    for (const int dir : {-1, 1}) {
      const int moved = c + dir * g.stride(a);
      std::set<int> fresh, layer;
      const std::set<int> before = around(c), after = around(moved);
      std::set_difference(after.begin(), after.end(), before.begin(), before.end(),
                          std::inserter(fresh, fresh.begin()));
      for (int o : g.new_layer(a, dir)) layer.insert(moved + o);  // offsets from the new cell
      EXPECT_EQ(layer, fresh) << "axis " << a << " dir " << dir;
    }
}

TEST(CellGrid, CrossingSlabsAreTheEdgesAndOpenAtTheOuterCells) {
  const sim::CellGrid g(kOrigin, kExtent, kMinSize);
  for (int a = 0; a < 3; ++a) {
    const int n = g.real_cells(a);
    EXPECT_EQ(g.crossing_lo(a, 1), -sim::kInf) << a;
    EXPECT_EQ(g.crossing_hi(a, n), sim::kInf) << a;
    for (int i = 2; i <= n; ++i) EXPECT_DOUBLE_EQ(g.crossing_lo(a, i), g.lower_edge(a, i)) << a << " " << i;
    for (int i = 1; i < n; ++i) EXPECT_DOUBLE_EQ(g.crossing_hi(a, i), g.lower_edge(a, i + 1)) << a << " " << i;
  }
}

TEST(CellGrid, ListsHoldWhatWasInsertedLessWhatWasRemoved) {
  sim::CellGrid g(kOrigin, kExtent, kMinSize);
  g.clear(6);
  const int c = cell_at(g, 1, 1, 1), d = cell_at(g, 3, 5, 10);
  for (int b : {0, 2, 4, 5}) g.insert(b, c);
  g.insert(1, d);
  auto balls = [&](int cell) {
    std::multiset<int> s;
    for (int b = g.head(cell); b >= 0; b = g.next(b)) s.insert(b);
    return s;
  };
  EXPECT_EQ(balls(c), (std::multiset<int>{0, 2, 4, 5}));
  EXPECT_EQ(balls(d), (std::multiset<int>{1}));
  g.remove(2);
  g.remove(5);
  g.remove(1);
  EXPECT_EQ(balls(c), (std::multiset<int>{0, 4}));
  EXPECT_EQ(balls(d), std::multiset<int>{});
  EXPECT_EQ(g.cell(4), c);
  g.insert(2, d);
  EXPECT_EQ(balls(d), (std::multiset<int>{2}));
  EXPECT_EQ(g.cell(2), d);
}

}  // namespace
