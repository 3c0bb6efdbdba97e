// A movie's frame times, exactly: "time" frames every time_per_second / fps from the start;
// stroboscopic ones a period apart at the movie's phase, the first at or after the start.
#include <gtest/gtest.h>

#include <cmath>
#include <vector>

#include "app/products/movies.h"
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

}  // namespace
