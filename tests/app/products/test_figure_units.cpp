// The profile figures at units that are not the paper's (b = 1.5, T = 2.4, V_e = 2.5, a cell
// 42 high; and V_e = 1.25, 36 high): every plotted point, and every error band's half-width, is
// the datum in the units its axis names (z / D; T, P in m V_e^2; N in balls; R as it is),
// compared to the number written by hand in figure_units_data.h, to 1e-12.
#include <gtest/gtest.h>

#include <cmath>
#include <string>

#include "app/products/figures.h"
#include "figure_units_data.h"
#include "render/plot.h"

namespace {

using namespace units_data;

// Series s plots quantity `name`'s row w at the run's pair centres, with errors in its units.
void expect_z_series(const render::Series& s, const std::string& name, int w, const app::RunData& r) {
  const int q = index_of(name);
  ASSERT_GE(q, 0) << name;
  ASSERT_EQ(s.x.size(), r.stats.z_pair.size()) << name;
  ASSERT_EQ(s.err.size(), s.x.size()) << name;
  const double dz = r.height / 7;
  for (size_t c = 0; c < s.x.size(); ++c) {
    EXPECT_NEAR(s.x[c], (c + 1) * dz, 1e-12) << name << " pair " << c;  // z / D, D = 1
    EXPECT_NEAR(s.y[c], plotted(q, w, static_cast<int>(c)), 1e-12) << name << " row " << w << " pair " << c;
    EXPECT_NEAR(s.err[c], plotted_err(q, w, static_cast<int>(c)), 1e-12) << name << " row " << w << " pair " << c;
  }
  EXPECT_TRUE(s.band) << name;
}

// A panel of the 4 windows: for each quantity in turn, its windows 1-4.
void expect_windows(const render::Panel& p, const std::vector<std::string>& names, const app::RunData& r) {
  ASSERT_EQ(p.series.size(), 4 * names.size()) << p.y.label;
  for (size_t k = 0; k < names.size(); ++k)
    for (int w = 0; w < 4; ++w) expect_z_series(p.series[4 * k + w], names[k], w, r);
  EXPECT_EQ(p.x.label, "z / D");
}

TEST(FigureUnits, WindowFiguresPlotTAndPAndTheirErrorBandsInMVe2) {
  const app::RunData r = run(kA);
  const render::Figure b = app::make_figure("fig4b", {r});
  expect_windows(b.panels.at(0), {"P_plus", "P_minus"}, r);
  EXPECT_EQ(b.panels[0].y.label, "P_{±} / m V_e^{2} per bin");
  const render::Figure c = app::make_figure("fig4c", {r});
  expect_windows(c.panels.at(0), {"T_plus", "T_minus"}, r);
  EXPECT_EQ(c.panels[0].y.label, "T_{±} / m V_e^{2}");
}

TEST(FigureUnits, Fig6PlotsEachRunInItsOwnVeAndCountsUnscaled) {
  const app::RunData a = run(kA), b = run(kB);
  const render::Figure f = app::make_figure("fig6", {a, b});
  ASSERT_EQ(f.panels.size(), 6u);
  const std::vector<std::string> rows[] = {{"n", "N_plus", "N_minus"}, {"T_plus", "T_minus"}, {"P_plus", "P_minus"}};
  for (int row = 0; row < 3; ++row) {
    expect_windows(f.panels[2 * row], rows[row], a);
    expect_windows(f.panels[2 * row + 1], rows[row], b);
  }
}

TEST(FigureUnits, ProfilesPlotTheWholeRunInMVe2WithItsErrors) {
  const app::RunData r = run(kA);
  const render::Figure f = app::make_figure("profiles", {r});
  ASSERT_EQ(f.panels.size(), 3u);
  const std::vector<std::string> rows[] = {{"n", "N_plus", "N_minus"}, {"T_plus", "T_minus"}, {"P_plus", "P_minus"}};
  const char* labels[] = {"N, N_{±} (balls per bin)", "T_{±} / m V_e^{2}", "P_{±} / m V_e^{2} per bin"};
  for (int row = 0; row < 3; ++row) {
    const render::Panel& p = f.panels[row];
    EXPECT_EQ(p.y.label, labels[row]);
    ASSERT_EQ(p.series.size(), rows[row].size());
    for (size_t k = 0; k < rows[row].size(); ++k) expect_z_series(p.series[k], rows[row][k], 4, r);
  }
}

TEST(FigureUnits, RotationPlotsTemperaturesInMVe2AndRAsItIs) {
  const app::RunData r = run(kA);
  const render::Figure f = app::make_figure("rotation", {r});
  ASSERT_EQ(f.panels.size(), 3u);
  expect_windows(f.panels[0], {"T_tr", "T_rot"}, r);
  EXPECT_EQ(f.panels[0].y.label, "T / m V_e^{2}");
  expect_windows(f.panels[1], {"R"}, r);
  const std::vector<std::string> axes = {"Trot_x", "Trot_y", "Trot_z", "T_rot_plus", "T_rot_minus"};
  ASSERT_EQ(f.panels[2].series.size(), axes.size());
  for (size_t k = 0; k < axes.size(); ++k) expect_z_series(f.panels[2].series[k], axes[k], 4, r);
  EXPECT_EQ(f.panels[2].y.label, "T_{rot} / m V_e^{2}");
}

// What the band of a drawn figure spans, through its plot area: the plotted value less and plus
// the plotted error, both in m V_e^2.
TEST(FigureUnits, ErrorBandsOfADrawnFigureSpanTheErrorInAxisUnits) {
  const app::RunData r = run(kA);
  const render::Figure f = app::make_figure("fig4c", {r});
  const render::PlotArea area = render::plot_area(f, 0);
  const int q = index_of("T_minus");
  for (int w = 0; w < 4; ++w) {
    const render::Series& s = f.panels[0].series.at(4 + w);
    const render::ErrorBand band = render::error_band(area, f.panels[0], s);
    ASSERT_EQ(band.upper.size(), 6u);
    for (int c = 0; c < 6; ++c) {
      EXPECT_NEAR(band.upper[c].second, area.map_y(plotted(q, w, c) + plotted_err(q, w, c)), 1e-9) << w << c;
      EXPECT_NEAR(band.lower[c].second, area.map_y(plotted(q, w, c) - plotted_err(q, w, c)), 1e-9) << w << c;
    }
  }
}

// phase_profiles: n as it is, 10 T+ and 10 T- in m V_e^2, at the bins' centres, without errors, on
// a y range that holds every frame.
TEST(FigureUnits, PhaseProfilesPlotNAndTenTInMVe2AtTheBinCentres) {
  const app::RunData r = run(kA);
  const auto frames = app::make_animation("phase_profiles", r);
  ASSERT_EQ(frames.size(), 2u);
  const double dz = kA.height / 7;
  double top = 0;
  for (int j = 0; j < 2; ++j)
    for (int c = 0; c < 7; ++c)
      top = std::max({top, plotted(index_of("n"), j, c), 10 * plotted(index_of("T_minus"), j, c)});
  for (int j = 0; j < 2; ++j) {
    const render::Panel& p = frames[j].panels.at(0);
    ASSERT_EQ(p.series.size(), 3u);
    const char* names[] = {"n", "T_plus", "T_minus"};
    for (int k = 0; k < 3; ++k) {
      const render::Series& s = p.series[k];
      const double factor = k == 0 ? 1.0 : 10.0;
      ASSERT_EQ(s.x.size(), 7u);
      for (int c = 0; c < 7; ++c) {
        EXPECT_NEAR(s.x[c], (c + 0.5) * dz, 1e-12);
        EXPECT_NEAR(s.y[c], factor * plotted(index_of(names[k]), j, c), 1e-12) << names[k] << j << c;
        EXPECT_TRUE(std::isnan(s.err[c]));
      }
    }
    EXPECT_NEAR(*p.y.hi, 1.05 * top, 1e-12);
    EXPECT_EQ(p.x.label, "z / D");
  }
}

}  // namespace
