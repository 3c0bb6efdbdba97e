// A data file's snapshot for a phase (`vibrobox thumbs --phase` on a data file): the nearest on
// the circle of one period, the latest of the near-equal ones, none beyond the tolerance.
#include <gtest/gtest.h>

#include <cmath>
#include <vector>

#include "app/products/thumbs.h"

namespace {

TEST(ThumbSnapshot, DistanceIsOnTheCircle) {
  EXPECT_NEAR(app::phase_distance(0.98, 0.0), 0.02, 1e-12);
  EXPECT_NEAR(app::phase_distance(0.02, 0.98), 0.04, 1e-12);
  EXPECT_NEAR(app::phase_distance(0.25, 0.75), 0.5, 1e-12);
  EXPECT_NEAR(app::phase_distance(0.3, 0.3), 0.0, 1e-12);
}

TEST(ThumbSnapshot, NearestAcrossPerigee) {
  // 0.995 is nearer perigee than 0.03.
  const auto p = app::pick_snapshot({0.4, 0.03, 0.7, 0.995, 0.5}, 0.0);
  ASSERT_TRUE(p.index);
  EXPECT_EQ(*p.index, 3u);
  EXPECT_NEAR(p.distance, 0.005, 1e-12);
}

TEST(ThumbSnapshot, LatestOfTheNearEqualOnes) {
  // 0.501 is the nearest, early in the run; 0.508 is within the band of it, later: the settled gas.
  const auto p = app::pick_snapshot({0.501, 0.2, 0.508, 0.9, 0.53, 0.1}, 0.5);
  ASSERT_TRUE(p.index);
  EXPECT_EQ(*p.index, 2u);
  EXPECT_EQ(*p.nearest, 0u);
  // Beyond the band (0.53 is 0.029 off, the nearest 0.001): not taken although later.
  EXPECT_GT(app::phase_distance(0.53, 0.5), 0.001 + app::kSnapshotBand);
}

TEST(ThumbSnapshot, NoneBeyondTheTolerance) {
  // Every snapshot at perigee (a stroboscopic file): none near apogee; the nearest is said.
  const auto p = app::pick_snapshot({0.0, 0.0, 0.0}, 0.5);
  EXPECT_FALSE(p.index);
  ASSERT_TRUE(p.nearest);
  EXPECT_NEAR(p.distance, 0.5, 1e-12);
  const auto q = app::pick_snapshot({0.0, 0.0, 0.0}, 0.0);  // and the latest of equal ones
  ASSERT_TRUE(q.index);
  EXPECT_EQ(*q.index, 2u);
  EXPECT_FALSE(app::pick_snapshot({0.3, 0.7}, 0.0).index);  // 0.3 off: beyond 0.05
  EXPECT_TRUE(app::pick_snapshot({0.3, 0.05 - 1e-9}, 0.0).index);
}

TEST(ThumbSnapshot, NonFinitePhasesAreNeverPicked) {
  const auto p = app::pick_snapshot({0.01, NAN, INFINITY}, 0.0);
  ASSERT_TRUE(p.index);
  EXPECT_EQ(*p.index, 0u);
  EXPECT_FALSE(app::pick_snapshot({NAN}, 0.0).nearest);
  EXPECT_FALSE(app::pick_snapshot({}, 0.0).nearest);
}

}  // namespace
