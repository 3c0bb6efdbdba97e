// Axis ranges: --xlim / --ylim (xlim, ylim of [[plot]]) as parsed, refused and drawn; the figure
// table's log and one-quantity y axes agree with the figures drawn; log axes span the data's
// decades, linear ones end within a minor tick of the data.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <optional>
#include <set>
#include <string>
#include <vector>

#include "app/products/figures.h"
#include "app/scene/figure_names.h"
#include "app/scene/figure_style.h"
#include "render/plot.h"
#include "render/plot_layout.h"
#include "tests/app/products/figure_units_data.h"

namespace {

std::vector<app::RunData> runs_for(const std::string& name) {
  return std::vector<app::RunData>(app::figure_inputs(name), units_data::run(units_data::kA));
}

std::vector<render::Figure> frames_or_figure(const std::string& name, const app::FigureStyle& style) {
  const auto& movies = app::animated_figure_names();
  if (std::find(movies.begin(), movies.end(), name) != movies.end())
    return app::make_animation(name, units_data::run(units_data::kA), style);
  return {app::make_figure(name, runs_for(name), style)};
}

std::vector<std::string> every_figure() {
  std::vector<std::string> all = app::figure_names();
  for (const auto& n : app::animated_figure_names()) all.push_back(n);
  return all;
}

TEST(FigureLimits, ParseTakesBothEndsOrOne) {
  const auto both = app::parse_limits("-3:5.5");
  ASSERT_TRUE(both);
  EXPECT_EQ(*both->lo, -3.0);
  EXPECT_EQ(*both->hi, 5.5);
  const auto lo = app::parse_limits("1e-5:");
  ASSERT_TRUE(lo);
  EXPECT_EQ(*lo->lo, 1e-5);
  EXPECT_FALSE(lo->hi);
  const auto hi = app::parse_limits(":4");
  ASSERT_TRUE(hi);
  EXPECT_FALSE(hi->lo);
  EXPECT_EQ(*hi->hi, 4.0);
  for (const char* bad : {"", ":", "5", "5:3", "3:3", "a:b", "1:2:3", "1x:2", "nan:1", "1:inf", " 1:2", "1:2 "})
    EXPECT_FALSE(app::parse_limits(bad)) << '"' << bad << '"';
}

TEST(FigureLimits, RefusedWhereTheFigureCannotTakeThem) {
  const app::AxisLimits positive{1e-3, 1.0}, from_zero{0.0, 1.0}, negative{-1.0, 2.0};
  for (const char* several : {"fig6", "profiles", "rotation"}) {
    EXPECT_NE(app::limits_refused(several, true, positive), "") << several;
    EXPECT_EQ(app::limits_refused(several, false, negative), "") << several;
  }
  for (const char* log : {"fig4a", "fig5", "pdf_wx", "phase_pdf_vz"}) {
    EXPECT_NE(app::limits_refused(log, true, from_zero).find("logarithmic"), std::string::npos) << log;
    EXPECT_NE(app::limits_refused(log, true, app::AxisLimits{std::nullopt, -1.0}), "") << log;
    EXPECT_EQ(app::limits_refused(log, true, positive), "") << log;
    EXPECT_EQ(app::limits_refused(log, false, negative), "") << log;  // x is linear
  }
  for (const char* linear : {"fig3a", "fig3b", "fig4b", "fig4c", "phase_profiles"})
    EXPECT_EQ(app::limits_refused(linear, true, negative), "") << linear;
}

// The table behind those refusals says what the figures draw: log y exactly where a figure's
// panels are log, one quantity exactly where all its panels share a y label.
TEST(FigureLimits, TheFigureTableAgreesWithTheFiguresDrawn) {
  for (const auto& name : every_figure()) {
    const render::Figure f = frames_or_figure(name, {}).at(0);
    std::set<std::string> labels;
    for (const auto& p : f.panels) {
      EXPECT_EQ(p.y.log, app::figure_log_y(name)) << name;
      labels.insert(p.y.label);
    }
    EXPECT_EQ(labels.size() == 1, app::figure_one_y_quantity(name)) << name;
  }
}

// Every panel of every figure (and every frame of a movie) is drawn on the ranges given, at both
// ends; one end given, the other follows the data.
TEST(FigureLimits, EveryPanelIsDrawnOnTheRangesGiven) {
  for (const auto& name : every_figure()) {
    app::FigureStyle style;
    style.xlim = {0.5, 3.25};
    if (app::figure_one_y_quantity(name)) style.ylim = {app::figure_log_y(name) ? 2e-3 : 0.75, 7.5};
    for (const render::Figure& f : frames_or_figure(name, style))
      for (const render::PanelLayout& l : render::layout_figure(f)) {
        EXPECT_DOUBLE_EQ(l.area.xt.lo, 0.5) << name;
        EXPECT_DOUBLE_EQ(l.area.xt.hi, 3.25) << name;
        if (!style.ylim.lo) continue;
        EXPECT_DOUBLE_EQ(l.area.yt.lo, *style.ylim.lo) << name;
        EXPECT_DOUBLE_EQ(l.area.yt.hi, 7.5) << name;
      }
  }
  // fig4b's P+- of run kA along z: the values run 1.625 ... 7.625 (plotted(), errors included);
  // the upper end alone given, the lower follows them.
  app::FigureStyle top;
  top.ylim.hi = 20.0;
  const render::PanelLayout l = render::layout_figure(app::make_figure("fig4b", runs_for("fig4b"), top)).at(0);
  EXPECT_DOUBLE_EQ(l.area.yt.hi, 20.0);
  EXPECT_LE(l.area.yt.lo, 1.0 + 0.125 * 5 - 0.0625 - 0.015625 * 5);
  EXPECT_GT(l.area.yt.lo, 0.0);
}

// A figure's own fixed end on the wrong side of the user's: dropped, the data's taken instead
// (fig3a's s(t)/b is fixed to [-1.15, 1.15]).
TEST(FigureLimits, AFiguresOwnEndYieldsToTheUsersOther) {
  app::FigureStyle style;
  style.ylim.lo = 2.0;
  const render::PanelLayout l = render::layout_figure(app::make_figure("fig3a", runs_for("fig3a"), style)).at(0);
  EXPECT_DOUBLE_EQ(l.area.yt.lo, 2.0);
  EXPECT_GT(l.area.yt.hi, 2.0);
  style.ylim = {std::nullopt, -3.0};
  const render::PanelLayout m = render::layout_figure(app::make_figure("fig3a", runs_for("fig3a"), style)).at(0);
  EXPECT_DOUBLE_EQ(m.area.yt.hi, -3.0);
  EXPECT_LT(m.area.yt.lo, -3.0);
}

render::Panel log_panel(std::vector<double> y, std::vector<double> err) {
  render::Panel p;
  p.y.log = true;
  p.y.floor = 1e-4;
  render::Series s;
  for (size_t k = 0; k < y.size(); ++k) s.x.push_back(static_cast<double>(k));
  s.y = std::move(y);
  s.err = std::move(err);
  p.series.push_back(s);
  return p;
}

render::Ticks y_ticks(const render::Panel& p) {
  render::Figure f;
  f.panels = {p};
  return render::layout_figure(f).at(0).area.yt;
}

// A log axis spans the values (to 1, 2 or 5 times a decade): an error bar reaching past 1 adds
// no empty decade above, the lower end is the values', not below the floor.
TEST(FigureLimits, LogAxesSpanTheValues) {
  const render::Ticks t = y_ticks(log_panel({3.1e-3, 0.2, 0.9}, {1e-3, 0.05, 0.3}));
  EXPECT_DOUBLE_EQ(t.lo, 2e-3);
  EXPECT_DOUBLE_EQ(t.hi, 1.0);
  const render::Ticks deep = y_ticks(log_panel({2e-7, 0.05, 0.5}, {}));
  EXPECT_DOUBLE_EQ(deep.lo, 1e-4);  // the floor: below it, a few balls in a bin
  EXPECT_DOUBLE_EQ(deep.hi, 0.5);   // the peak itself, a 1-2-5 value
  // A linear axis keeps the bars: [0.1, 1.2] with errors up to 1.5, ending within a minor tick.
  render::Panel lin = log_panel({0.1, 0.6, 1.2}, {0.0, 0.1, 0.3});
  lin.y.log = false, lin.y.floor.reset();
  const render::Ticks l = y_ticks(lin);
  EXPECT_LE(l.hi - 1.5, 0.1 + 1e-12);
  EXPECT_GE(l.hi, 1.5);
  EXPECT_LE(0.1 - l.lo, 0.1 + 1e-12);
  EXPECT_LE(l.lo, 0.1);
}

// fig4a of hand-made pdf values (plotted_pdf: 0.1 ... 1.05 in 1 / V_e) ends within a factor 2.5
// of them on y, and within a minor tick of the speeds drawn on x: no empty decade, no empty step.
TEST(FigureLimits, Fig4aEndsWhereItsDataDo) {
  const render::Figure f = app::make_figure("fig4a", runs_for("fig4a"));
  const render::PlotArea a = render::layout_figure(f).at(0).area;
  const auto x = render::data_range(f.panels[0], false);
  const auto y = render::data_range(f.panels[0], true);
  EXPECT_LE(a.yt.lo, y.first);
  EXPECT_GE(a.yt.lo, y.first / 2.5);
  EXPECT_GE(a.yt.hi, y.second);
  EXPECT_LE(a.yt.hi, y.second * 2.5);
  const double minor = a.xt.major.size() > 1 ? (a.xt.major[1] - a.xt.major[0]) / 4 : 1.0;
  EXPECT_LE(x.first - a.xt.lo, minor + 1e-12);
  EXPECT_LE(a.xt.hi - x.second, minor + 1e-12);
}

}  // namespace
