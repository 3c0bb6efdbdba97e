// A movie's frame times, exactly: "time" frames every time_per_second / fps from the start;
// stroboscopic ones a period apart at the movie's phase, the first at or after the start.
#include <gtest/gtest.h>

#include <cmath>
#include <vector>

#include "app/products/movies.h"
#include "app/products/stored_render.h"
#include "sim/drive.h"

namespace {

std::unique_ptr<sim::WallLaw> law_of_period(double period) {
  sim::DriveParams d;
  d.law = sim::law_from_name("sawtooth");
  d.period = period;
  return sim::make_wall_law(d, 60.0);
}

TEST(MovieFrames, TimeFramesAreEvenlySpacedFromTheStart) {
  app::MovieSpec m;
  m.duration = 2.0, m.fps = 5, m.time_per_second = 3.0;  // 10 frames, 0.6 apart
  const auto law = law_of_period(4.0);
  const std::vector<double> t = app::frame_times(m, *law, 7.25);
  ASSERT_EQ(t.size(), 10u);
  for (size_t k = 0; k < t.size(); ++k) EXPECT_DOUBLE_EQ(t[k], 7.25 + 0.6 * k) << k;
}

TEST(MovieFrames, StroboscopicFramesComeAPeriodApartAtThePhaseFromTheFirstAtOrAfterTheStart) {
  app::MovieSpec m;
  m.frames = app::MovieFrames::Stroboscopic;
  m.duration = 1.0, m.fps = 4, m.phase = 0.25;  // 4 frames
  const double T = 2.5;
  const auto law = law_of_period(T);
  // (start, the first frame): within a period, before and after the phase, at it exactly, far on.
  const double cases[][2] = {{0.0, 0.625}, {0.5, 0.625}, {0.625, 0.625}, {0.7, 3.125}, {10.0, 10.625},
                             {11.0, 13.125}, {2500.3, 2500.625}};
  for (const auto& [t0, first] : cases) {
    const std::vector<double> t = app::frame_times(m, *law, t0);
    ASSERT_EQ(t.size(), 4u);
    for (size_t k = 0; k < t.size(); ++k) EXPECT_DOUBLE_EQ(t[k], first + k * T) << "start " << t0 << " frame " << k;
  }
}

// from replaces the start; to replaces the duration: every frame up to it, the one at it included
// (within the sums' rounding), none after.
TEST(MovieFrames, FromAndToSetTheRange) {
  const auto law = law_of_period(4.0);
  app::MovieSpec m;
  m.duration = 2.0, m.fps = 5, m.time_per_second = 3.0;  // frames 0.6 apart
  m.from = 10.0;
  std::vector<double> t = app::frame_times(m, *law, 7.25);
  ASSERT_EQ(t.size(), 10u);
  EXPECT_DOUBLE_EQ(t.front(), 10.0);
  m.to = 10.0 + 0.6 * 7;  // 8 frames, the duration ignored
  t = app::frame_times(m, *law, 7.25);
  ASSERT_EQ(t.size(), 8u);
  EXPECT_DOUBLE_EQ(t.back(), 10.0 + 0.6 * 7);
  m.to = 10.0 + 0.6 * 7 - 1e-3;  // just before the 8th: 7
  EXPECT_EQ(app::frame_times(m, *law, 7.25).size(), 7u);
  m.from.reset();  // from the start given, to the same end: (14.2 - 7.25) / 0.6 -> 12 frames
  m.to = 14.2 - 1e-3;
  EXPECT_EQ(app::frame_times(m, *law, 7.25).size(), 12u);
  // A to that the frames reach only within rounding: 0.1 + 6 x 0.1 = 0.7000000000000001 > 0.7.
  app::MovieSpec r;
  r.fps = 10, r.time_per_second = 1.0, r.from = 0.1, r.to = 0.7;
  t = app::frame_times(r, *law, 0.0);
  ASSERT_EQ(t.size(), 7u);
  EXPECT_GT(t.back(), 0.7);  // the rounding the bound forgives
  // Stroboscopic at phase 0.25 of T = 4 (t = 1, 5, 9, ...) from 10 up to to = 30: 13 ... 29, 5 frames.
  app::MovieSpec s;
  s.frames = app::MovieFrames::Stroboscopic;
  s.phase = 0.25, s.fps = 4, s.from = 10.0, s.to = 30.0;
  t = app::frame_times(s, *law, 0.0);
  ASSERT_EQ(t.size(), 5u);
  EXPECT_DOUBLE_EQ(t.front(), 13.0);
  EXPECT_DOUBLE_EQ(t.back(), 29.0);
}

// A stored snapshot matches an asked time within the tolerance, the nearer of two; none when
// both are farther; the spacing is the median step (an irregular one, a collision-sampled file).
TEST(StoredFrames, MatchTimesTakesTheNearestWithinTheTolerance) {
  const std::vector<double> stored = {0.1, 0.2, 0.30000000000000004, 0.4, 0.9};
  const auto m = app::match_times(stored, {0.3, 0.1, 0.35, 0.0, 0.9 + 1e-9, 2.0, 0.2 - 4e-7}, 1e-6 * 0.1);
  ASSERT_EQ(m.size(), 7u);
  EXPECT_EQ(m[0], 2u);
  EXPECT_EQ(m[1], 0u);
  EXPECT_FALSE(m[2]);  // between two
  EXPECT_FALSE(m[3]);  // before the first
  EXPECT_EQ(m[4], 4u);
  EXPECT_FALSE(m[5]);  // after the last
  EXPECT_FALSE(m[6]);  // 4e-7 off: farther than 1e-7
  EXPECT_EQ(app::match_times({1.0, 1.0 + 2e-8}, {1.0 + 1.5e-8}, 1e-7)[0], 1u);  // the nearer
  EXPECT_DOUBLE_EQ(app::stored_spacing(stored), 0.1);
  EXPECT_DOUBLE_EQ(app::stored_spacing({5.0}), 0.0);
  EXPECT_DOUBLE_EQ(app::stored_spacing({0.0, 1.0, 1.5, 3.5, 4.0}), 1.0);  // steps 1, 0.5, 2, 0.5: the upper median
}

}  // namespace
