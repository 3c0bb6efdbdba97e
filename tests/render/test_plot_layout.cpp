// The layout of a figure: a segment crosses a box exactly when it should (the legend test's
// geometry); the legend goes to the first place no curve crosses, outside when there is none;
// ticks thin out on a narrow axis; the page is the figure's size in points, the PNG its pixels.
#include <gtest/gtest.h>

#include <cmath>

#include "render/plot.h"
#include "render/plot_layout.h"

namespace {

TEST(PlotLayout, SegmentCrossesABoxOnlyThroughIt) {
  const render::Rect r{10, 10, 20, 20};
  EXPECT_TRUE(render::segment_crosses(r, 0, 15, 30, 15));   // straight through
  EXPECT_TRUE(render::segment_crosses(r, 12, 12, 13, 13));  // inside
  EXPECT_TRUE(render::segment_crosses(r, 0, 0, 30, 30));    // the diagonal
  EXPECT_FALSE(render::segment_crosses(r, 0, 0, 9, 30));    // passes by on the left
  EXPECT_FALSE(render::segment_crosses(r, 0, 25, 30, 21));  // below it
  EXPECT_FALSE(render::segment_crosses(r, 0, 0, 30, -5));   // above it
  EXPECT_FALSE(render::segment_crosses(r, 21, 0, 21, 30));  // vertical, to the right
  EXPECT_TRUE(render::segment_crosses(r, 15, 0, 15, 30));   // vertical, through
  EXPECT_FALSE(render::segment_crosses(r, 0, 0, 25, 5.1));  // clips the corner's outside
  EXPECT_TRUE(render::segment_crosses(r, 0, 5, 20, 15));    // enters through the left edge
}

// A panel of two labelled curves; `where` says which part of the frame they fill.
render::Figure figure_with_curves(const std::string& where) {
  render::Figure f;
  render::Panel p;
  render::Series a, b;
  a.label = "first", b.label = "second";
  for (int k = 0; k <= 100; ++k) {
    const double x = k / 100.0;
    a.x.push_back(x), b.x.push_back(x);
    if (where == "rising") a.y.push_back(x), b.y.push_back(x * x);           // fills top right
    else if (where == "falling") a.y.push_back(1 - x), b.y.push_back(1 - x * x);  // fills top left
    else a.y.push_back(std::fmod(7.3 * x, 1.0)), b.y.push_back(std::fmod(3.1 * x + 0.5, 1.0));  // everywhere
  }
  p.series = {a, b};
  p.y.lo = 0.0, p.y.hi = 1.0, p.x.lo = 0.0, p.x.hi = 1.0;
  f.panels = {p};
  return f;
}

TEST(PlotLayout, LegendGoesWhereNoCurveCrossesItOrOutside) {
  for (const char* where : {"rising", "falling", "everywhere"}) {
    const render::Figure f = figure_with_curves(where);
    const render::PanelLayout l = render::layout_figure(f)[0];
    ASSERT_TRUE(l.legend) << where;
    EXPECT_EQ(l.entries.size(), 2u);
    EXPECT_EQ(render::curves_crossing(l.area, f.panels[0], *l.legend, 0), 0) << where;
    const bool inside = l.legend->x1 <= l.area.x1;
    const std::string w = where;
    EXPECT_EQ(inside, w != "everywhere") << where;
    const double middle = (l.area.x0 + l.area.x1) / 2;
    if (w == "rising") {
      EXPECT_LT(l.legend->x1, middle);  // top left
    }
    if (w == "falling") {
      EXPECT_GT(l.legend->x0, middle);  // top right
    }
  }
  // Fixed at the top right, it stays there whatever it covers.
  render::Figure f = figure_with_curves("rising");
  f.panels[0].legend_place = render::LegendPlace::TopRight;
  const render::PanelLayout l = render::layout_figure(f)[0];
  EXPECT_GT(render::curves_crossing(l.area, f.panels[0], *l.legend, 0), 0);
}

TEST(PlotLayout, AMoviesLegendStaysWhereItsFramesCrossItLeast) {
  // Each frame alone leaves the top right free, but not all of them: the rising curve's frame
  // fills it. The slot chosen for all is one that no frame's curve crosses.
  const render::Figure falling = figure_with_curves("falling"), rising = figure_with_curves("rising");
  std::vector<render::Panel> frames = {falling.panels[0], falling.panels[0], rising.panels[0]};
  const int slot = render::quietest_legend_slot(falling, frames);
  for (auto& p : frames) p.legend_place = render::LegendPlace::Slot, p.legend_slot = slot;
  EXPECT_NE(slot, 0);  // not the top right
  for (const auto& p : frames) {
    render::Figure f = falling;
    f.panels = {p};
    const render::PanelLayout l = render::layout_figure(f)[0];
    ASSERT_TRUE(l.legend);
    EXPECT_EQ(render::curves_crossing(l.area, p, *l.legend, 0), 0);
  }
}

TEST(PlotLayout, NarrowAxesGetFewerTicksAndThePageIsTheFiguresSize) {
  render::Figure wide = figure_with_curves("rising");
  wide.panels[0].legend = false;
  wide.panels[0].x.lo = 0.0, wide.panels[0].x.hi = 6000.0;
  for (auto& s : wide.panels[0].series)
    for (double& x : s.x) x *= 6000;
  render::Figure narrow = wide;
  narrow.width = 120;
  const auto lw = render::layout_figure(wide)[0], ln = render::layout_figure(narrow)[0];
  EXPECT_LT(ln.area.xt.major.size(), lw.area.xt.major.size());
  EXPECT_GE(ln.area.xt.major.size(), 2u);
  // Tick labels a font size apart at least: "6000" is about 2.4 font sizes wide.
  const double step = (ln.area.x1 - ln.area.x0) * (ln.area.xt.major[1] - ln.area.xt.major[0]) /
                      (ln.area.xt.hi - ln.area.xt.lo);
  EXPECT_GT(step, 2.4 * narrow.font);
  render::Figure f = wide;
  f.width = 244.8, f.height = 183.6, f.dpi = 300;
  EXPECT_EQ(f.pixel_width(), 1020);
  EXPECT_EQ(f.pixel_height(), 765);
  const render::Image img = render::rasterize(f);
  EXPECT_EQ(img.width, 1020);
  EXPECT_EQ(img.height, 765);
  const auto l = render::layout_figure(f)[0];
  EXPECT_GT(l.area.x0, 0);
  EXPECT_LT(l.area.x1, f.width);
  EXPECT_LT(l.area.y1, f.height);
}

TEST(PlotLayout, AFigureLegendTakesARowUnderThePanels) {
  render::Figure f = figure_with_curves("rising");
  f.panels[0].legend = false;
  const double bottom = render::layout_figure(f)[0].area.y1;
  EXPECT_FALSE(render::layout_figure(f)[0].legend);
  f.legend = {{"one", {1, 0, 0}, 1.6, {}}, {"two", {0, 0, 1}, 1.6, {5, 3}}};
  const render::FigureLegend l = render::layout_legend(f);
  EXPECT_GT(l.height, f.font);
  ASSERT_EQ(l.at.size(), 2u);
  EXPECT_EQ(l.at[0].second, l.at[1].second);  // one row
  EXPECT_LT(l.at[0].first, l.at[1].first);
  EXPECT_LT(render::layout_figure(f)[0].area.y1, bottom - 0.9 * l.height);  // the panel makes room
  EXPECT_GT(l.at[0].second, render::layout_figure(f)[0].area.y1);
  // Many entries wrap onto more rows.
  for (int k = 0; k < 20; ++k) f.legend.push_back({"entry " + std::to_string(k), {0, 0, 0}, 1.6, {}});
  EXPECT_GT(render::layout_legend(f).height, 2 * l.height);
}

}  // namespace
