// Snapshot times against the drive: the default spacing is no simple fraction of the period, and
// a spacing that is one is found with its denominator (the number of phases the snapshots see).
#include <gtest/gtest.h>

#include <cmath>

#include "sim/snapshot_times.h"

namespace {

// The smallest q <= max_q with |q x - p| < drift for some p, by trying every q.
int64_t smallest_locked_q(double x, int64_t max_q, double drift) {
  for (int64_t q = 1; q <= max_q; ++q)
    if (std::abs(q * x - std::round(q * x)) < drift) return q;
  return 0;
}

TEST(SnapshotTimes, DefaultIsNoSimpleFractionOfThePeriod) {
  const double period = 4.0, dt = sim::default_snapshot_dt(period);
  EXPECT_NEAR(period / dt, 9.618, 1e-3);
  EXPECT_FALSE(sim::locked_fraction(dt, period).has_value());
  // Every q up to 1000: q dt/T stays at least 4e-4 from an integer (about 1/(sqrt 5 q) for the
  // golden ratio's convergents); T/10 sits on 1/10 exactly.
  const double x = dt / period;
  double closest = 1.0;
  for (int q = 1; q <= 1000; ++q) closest = std::min(closest, std::abs(q * x - std::round(q * x)));
  EXPECT_GT(closest, 4e-4);
  EXPECT_EQ(smallest_locked_q(0.1, 1000, 1e-4), 10);
}

TEST(SnapshotTimes, CommensurateSpacingsAreFoundWithTheirPhases) {
  struct Case {
    double dt, period;
    int64_t p, q;
  } cases[] = {{0.4, 4.0, 1, 10},        {1.3, 4.0, 13, 40},       {4.0, 4.0, 1, 1},
               {8.0, 4.0, 2, 1},         {0.5, 4.0, 1, 8},         {5.2, 4.0, 13, 10},
               {0.4 + 1e-9, 4.0, 1, 10}, {4.0 / 997, 4.0, 1, 997}, {0.37, 4.0, 37, 400}};
  for (const Case& c : cases) {
    const auto f = sim::locked_fraction(c.dt, c.period);
    ASSERT_TRUE(f.has_value()) << c.dt;
    EXPECT_EQ(f->p, c.p) << c.dt;
    EXPECT_EQ(f->q, c.q) << c.dt;
    EXPECT_EQ(smallest_locked_q(c.dt / c.period, 1000, 1e-4), c.q) << c.dt;
  }
  // Not locked: pi/30, a denominator over 1000, 1/10 drifting by 1.2e-3 per snapshot.
  for (double dt : {0.1047197551, 4.0 / 1009, 0.4049}) {
    EXPECT_FALSE(sim::locked_fraction(dt, 4.0).has_value()) << dt;
    EXPECT_EQ(smallest_locked_q(dt / 4.0, 1000, 1e-4), 0) << dt;
  }
  EXPECT_EQ(sim::locked_fraction(0.41, 4.0, 1000, 1e-4)->q, 400);
  EXPECT_FALSE(sim::locked_fraction(0.41, 4.0, 100, 1e-4).has_value());
}

}  // namespace
