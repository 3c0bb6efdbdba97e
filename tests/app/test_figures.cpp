// Figures from stored statistics: a pdf that lost balls beyond its speed range says how many in
// its legend, in the figures of the whole run and in each frame of the phase animation.
#include <gtest/gtest.h>

#include <string>

#include "app/figures.h"
#include "app/summary.h"
#include "sim/stats.h"

namespace {

using sim::Vec3;

// A run of 60 high with pdfs at L/30 = 2 and L/10 = 6: 3 balls at z = 2, one of them at 10 V_e.
app::RunData run_with_a_fast_ball() {
  sim::StatsConfig c;
  c.pdf_z = {2.0, 6.0};
  c.phase_bins = 2;
  sim::StatsAccumulator acc(c);
  const std::vector<Vec3> r = {Vec3(5, 5, 2.0), Vec3(6, 5, 2.1), Vec3(7, 5, 2.2), Vec3(5, 5, 6.0)};
  const std::vector<Vec3> v = {Vec3(0, 0, 10.0), Vec3(0, 0, 1.0), Vec3(0, 0, -1.0),
                               Vec3(0, 0, 0.5)};
  for (int t = 0; t < 8; ++t) {
    sim::Frame f;
    f.time = t, f.phase = 0.1;
    f.positions = r, f.velocities = v;
    acc.add(f);
    acc.add_phase(f);
  }
  app::RunData run;
  run.stats = acc.result();
  run.meta.v_e = 1.0;
  run.title = "test";
  return run;
}

TEST(Figures, APdfWithOverflowSaysSoInItsLegend) {
  const app::RunData run = run_with_a_fast_ball();
  const render::Figure f = app::make_figure("fig4a", {run});
  ASSERT_EQ(f.panels.size(), 1u);
  ASSERT_GE(f.panels[0].series.size(), 2u);
  EXPECT_EQ(f.panels[0].series[0].label, "z = L/30 (33% beyond ±5 V_e)");
  EXPECT_EQ(f.panels[0].series[1].label, "z = L/10");  // nothing lost there
  const auto frames = app::make_animation("phase_pdf_vz", run);
  ASSERT_EQ(frames.size(), 2u);
  EXPECT_EQ(frames[0].panels[0].series.at(0).label, "z = L/30 (33% beyond ±5 V_e)");
  EXPECT_EQ(frames[1].panels[0].series.at(0).label, "z = L/30");  // no frame in that phase bin
  // The run's log and `vibrobox stats` name the worst position.
  EXPECT_EQ(app::pdf_overflow_line(run.stats).rfind(
                "pdfs: 33.3% of the balls at z = 2 have |vz| beyond 5", 0),
            0u)
      << app::pdf_overflow_line(run.stats);
}

}  // namespace
