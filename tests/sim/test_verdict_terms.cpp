// The terms of the steady verdict (sim/stats.h, for_each_term) on snapshots built by hand: a
// bin's n, T+ or T- counts where every window saw at least min_count of its balls (n: all, T+:
// those going up, T-: those going down), exactly at the bound and not one short of it; n's
// series is the count per snapshot, and T+'s window mean is the window's sum of vz^2 over its
// count of rising balls, to 1e-12, as computed here.
#include <gtest/gtest.h>

#include <cmath>
#include <set>
#include <utility>
#include <vector>

#include "sim/convergence.h"
#include "sim/stats.h"

namespace {

using sim::Vec3;

TEST(VerdictTerms, ATermCountsAtMinCountBallsInEveryWindowAndItsSeriesAreTheWindowsRatios) {
  sim::StatsConfig config;
  config.height = 11.0;  // bins of width 5: [0.5, 5.5) and [5.5, 10.5)
  config.bins = 2;
  config.windows = 2;
  config.blocks = 2;
  sim::StatsAccumulator acc(config);
  // Bin 0: two balls up and one down in each of 8 snapshots (8 up and 4 down a window). Bin 1: two
  // balls up, but one of them missing from snapshot 2 (7 balls in window 1, 8 in window 2).
  std::vector<std::vector<double>> up_vz2(8);  // bin 0's rising balls' vz^2, per snapshot
  for (int k = 0; k < 8; ++k) {
    std::vector<Vec3> r{Vec3(1, 1, 1.0), Vec3(1, 3, 2.0), Vec3(1, 5, 3.0)}, v;
    const double a = 1.0 + 0.1 * k, b = 2.0 - 0.15 * k;
    v = {Vec3(0, 0, a), Vec3(0, 0, b), Vec3(0, 0, -1.0 - 0.2 * k)};
    up_vz2[k] = {a * a, b * b};
    r.emplace_back(1, 1, 7.0), v.emplace_back(0, 0, 0.5);
    if (k != 2) r.emplace_back(1, 3, 8.0), v.emplace_back(0, 0, 0.25 + k);
    sim::Frame f;
    f.time = k, f.phase = 0.125 * k, f.collisions = 10 * k;
    f.positions = r, f.velocities = v;
    acc.add(f);
  }
  sim::ConvergenceCriteria criteria;
  criteria.min_count = 8;
  std::set<std::pair<int, int>> visited;
  acc.for_each_term(8, criteria, [&](int q, int bin, std::span<const double> raw, std::span<const double>,
                                     const std::vector<int>& starts) {
    visited.insert({q, bin});
    ASSERT_EQ(starts, (std::vector<int>{0, 4, 8}));
    ASSERT_EQ(raw.size(), 8u);
    if (q == 0) {
      for (double x : raw) EXPECT_DOUBLE_EQ(x, 3.0);  // n: the balls in the bin, per snapshot
    } else if (q == 1) {
      for (int j = 0; j < 2; ++j) {
        double p = 0.0, mean = 0.0;
        for (int k = 4 * j; k < 4 * j + 4; ++k) p += up_vz2[k][0] + up_vz2[k][1], mean += raw[k] / 4.0;
        EXPECT_NEAR(mean, p / 8.0, 1e-12 * p) << "window " << j;  // T+ = sum vz^2 / N+
      }
    }
  });
  // n and T+ of bin 0 (12 and 8 balls a window); not its T- (4), nor bin 1 (7 in window 1).
  EXPECT_EQ(visited, (std::set<std::pair<int, int>>{{0, 0}, {1, 0}}));
}

// Collisions per ball of the first m snapshots, exactly: (collisions at m - 1 less at 0) / balls,
// none of no snapshot or of more than were taken; the shortest run with terms is 2 snapshots.
TEST(VerdictTerms, CollisionsPerBallAreExactAndTwoSnapshotsAreTheFewestWithTerms) {
  sim::StatsConfig config;
  config.height = 11.0;
  config.bins = 2;
  config.windows = 2;
  config.blocks = 2;
  sim::StatsAccumulator acc(config);
  sim::ConvergenceCriteria criteria;
  criteria.min_count = 5;
  auto terms = [&](int64_t m) {
    int visited = 0;
    acc.for_each_term(m, criteria, [&](int, int, std::span<const double>, std::span<const double>,
                                       const std::vector<int>&) { ++visited; });
    return visited;
  };
  EXPECT_EQ(acc.collisions_per_ball(0), 0.0);
  EXPECT_EQ(acc.collisions_per_ball(1), 0.0);
  const int balls = 5;
  for (int k = 0; k < 6; ++k) {
    std::vector<Vec3> r, v;
    for (int i = 0; i < balls; ++i) r.emplace_back(1, 1 + i, 2.0), v.emplace_back(0, 0, 1.0);
    sim::Frame f;
    f.time = k, f.phase = 0.25 * k - std::floor(0.25 * k), f.collisions = 7 + 10 * k + k * k;
    f.positions = r, f.velocities = v;
    acc.add(f);
  }
  for (int m = 1; m <= 6; ++m) {
    const int k = m - 1;
    EXPECT_DOUBLE_EQ(acc.collisions_per_ball(m), (10.0 * k + k * k) / balls) << m;
  }
  EXPECT_EQ(acc.collisions_per_ball(0), 0.0);
  EXPECT_EQ(acc.collisions_per_ball(7), 0.0);
  EXPECT_EQ(acc.collisions_per_ball(-1), 0.0);
  // n and T+ of bin 0 (5 balls, all rising, in every window); nothing of one snapshot.
  EXPECT_EQ(terms(1), 0);
  EXPECT_EQ(terms(2), 2);
  EXPECT_EQ(terms(6), 2);
}

}  // namespace
