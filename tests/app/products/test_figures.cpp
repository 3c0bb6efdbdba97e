// The paper's figures hold the data where the data put them: for fig4a the pdfs of the eight
// Fig. 4a positions, whole run, in the paper's colour order; for fig4c T+ and T- of each window;
// and the drawn curves pass through the plot area's image of their points. A figure without its
// data says so instead of drawing an empty frame; a pdf that lost balls beyond its speed range
// says how many in its legend, in the figures of the whole run and in each frame of the phase
// animation.
#include <gtest/gtest.h>

#include <algorithm>
#include <array>

#include <cmath>
#include <string>
#include <map>
#include <memory>
#include <optional>

#include "app/products/figure_panels.h"
#include "app/products/figures.h"
#include "app/products/summary.h"
#include "render/plot.h"
#include "render/plot_layout.h"
#include "sim/drive.h"
#include "sim/kernel.h"
#include "sim/stats.h"

namespace {

const std::vector<double> kFig4 = {1.0 / 30, 1.0 / 10, 1.0 / 6, 7.0 / 30, 3.0 / 10, 11.0 / 30, 13.0 / 30, 0.5};

// ST Sym, N = 1200, e = 0.8: the paper's case, short, with pdfs at the Fig. 4a positions.
app::RunData make_run(bool pdfs, bool rough = false) {
  sim::GasParams gas;
  gas.seed = 3;
  gas.e = 0.8;
  if (rough) gas.rough.beta = 0.5;
  sim::DriveParams drive;
  sim::Kernel k(gas, sim::make_wall_law(drive, 60.0));
  k.run({24000});
  sim::StatsConfig c;
  if (pdfs)
    for (double f : kFig4) c.pdf_z.push_back(f * 60.0);
  if (rough) {
    c.inertia = gas.rough.inertia();
    for (double f : {0.1, 0.3, 0.7, 0.9}) c.pdf_z.push_back(f * 60.0);  // fig3's, for pdf_wx
  }
  sim::StatsAccumulator acc(c);
  k.subscribe(sim::SamplingRule::collisions(120), [&](const sim::Frame& f) { acc.add(f); });
  k.run({60000});
  app::RunData r;
  r.title = "ST Sym, N = 1200, e = 0.8";
  r.stats = acc.result();
  r.meta.v_e = drive.v_scale();
  r.drive = drive;
  return r;
}

const app::RunData& paper_run() {
  static const app::RunData r = make_run(true);
  return r;
}

// The same case with rough balls (beta = 0.5, solid spheres).
const app::RunData& rough_run() {
  static const app::RunData r = make_run(true, true);
  return r;
}

// Whether a pixel near (x, y) has the colour c (antialiased lines: a 5x5 neighbourhood).
bool drawn_near(const render::Image& img, double x, double y, const render::Rgb& c) {
  for (int dy = -2; dy <= 2; ++dy)
    for (int dx = -2; dx <= 2; ++dx) {
      const int px = static_cast<int>(std::lround(x)) + dx, py = static_cast<int>(std::lround(y)) + dy;
      if (px < 0 || py < 0 || px >= img.width || py >= img.height) continue;
      const uint8_t* p = img.pixel(px, py);
      bool near = true;
      for (int k = 0; k < 3; ++k) near &= std::abs(p[k] - std::lround(c[k] * 255)) <= 40;
      if (near) return true;
    }
  return false;
}

// The fraction of a series' points (inside the axes) whose image shows the series' colour.
double fraction_drawn(const render::Figure& f, const render::Image& img, const render::Series& s) {
  const render::PlotArea a = render::plot_area(f, 0);
  int inside = 0, drawn = 0;
  for (size_t i = 0; i < s.x.size(); ++i) {
    if (!std::isfinite(s.y[i]) || (a.ylog && s.y[i] <= 0)) continue;
    const double x = a.map_x(s.x[i]), y = a.map_y(s.y[i]);
    if (x < a.x0 + 3 || x > a.x1 - 3 || y < a.y0 + 3 || y > a.y1 - 3) continue;
    ++inside;
    drawn += drawn_near(img, x, y, s.color);
  }
  return inside ? double(drawn) / inside : 0.0;
}

TEST(Figures, Fig4aDrawsThePdfsOfTheEightPositionsInThePapersColours) {
  const app::RunData& r = paper_run();
  render::Figure f = app::make_figure("fig4a", {r});
  f.dpi = 72;  // a pixel per point: the plot area's coordinates are the image's
  ASSERT_EQ(f.panels.size(), 1u);
  const render::Panel& panel = f.panels[0];
  EXPECT_TRUE(panel.y.log);
  ASSERT_EQ(panel.series.size(), 8u);
  // Red, blue, blue-green, black, grey, green, purple, yellow (PHYSICS.md).
  const render::Rgb hues[] = {{0.85f, 0.10f, 0.10f}, {0.10f, 0.25f, 0.85f}, {0.00f, 0.60f, 0.60f},
                              {0.00f, 0.00f, 0.00f}, {0.55f, 0.55f, 0.55f}, {0.10f, 0.60f, 0.10f},
                              {0.55f, 0.10f, 0.65f}, {0.85f, 0.70f, 0.00f}};
  const sim::PdfTable& pdf = r.stats.pdf[0];
  for (int i = 0; i < 8; ++i) {
    const render::Series& s = panel.series[i];
    EXPECT_EQ(s.color, hues[i]) << i;
    // Position i's pdf of the whole run (row 4), v in units of V_e.
    int k = -1;
    for (size_t j = 0; j < pdf.z.size(); ++j)
      if (std::abs(pdf.z[j] - kFig4[i] * 60.0) < 0.6) k = static_cast<int>(j);
    ASSERT_GE(k, 0);
    ASSERT_EQ(s.y.size(), static_cast<size_t>(pdf.bins));
    for (int b = 0; b < pdf.bins; ++b) {
      EXPECT_DOUBLE_EQ(s.x[b], pdf.v[b] / r.meta.v_e);
      EXPECT_DOUBLE_EQ(s.y[b], pdf.at(4, k, b) * r.meta.v_e);
    }
  }
  // Drawn where the plot area maps the points: the last curve (on top) everywhere, the others
  // mostly (later curves cover parts of them).
  const render::Image img = render::rasterize(f);
  EXPECT_GT(fraction_drawn(f, img, panel.series[7]), 0.9);
  for (int i = 0; i < 7; ++i) EXPECT_GT(fraction_drawn(f, img, panel.series[i]), 0.3) << i;
}

TEST(Figures, Fig4cDrawsTPlusAndTMinusOfEachWindow) {
  const app::RunData& r = paper_run();
  render::Figure f = app::make_figure("fig4c", {r});
  f.dpi = 72;
  const render::Panel& panel = f.panels.at(0);
  const double v2 = r.meta.v_e * r.meta.v_e;  // T in units of m V_e^2
  ASSERT_EQ(panel.series.size(), 8u);
  for (int sign = 0; sign < 2; ++sign)
    for (int w = 0; w < 4; ++w) {
      const render::Series& s = panel.series[sign * 4 + w];
      const sim::Table& t = r.stats.pairs.at(sign == 0 ? "T_plus" : "T_minus");
      ASSERT_EQ(s.y.size(), static_cast<size_t>(t.cols));
      for (int c = 0; c < t.cols; ++c) {
        EXPECT_DOUBLE_EQ(s.x[c], r.stats.z_pair[c]);
        if (std::isfinite(t.at(w, c))) {
          EXPECT_DOUBLE_EQ(s.y[c], t.at(w, c) / v2) << sign << " " << w << " " << c;
          EXPECT_DOUBLE_EQ(s.err[c], t.err(w, c) / v2) << sign << " " << w << " " << c;
        }
      }
      EXPECT_EQ(s.dash.empty(), w == 0);  // window 1 solid, the others dashed
      EXPECT_TRUE(s.band);
    }
  // T+ (red) and T- (blue) curves of window 1 drawn where their points map.
  const render::Image img = render::rasterize(f);
  EXPECT_GT(fraction_drawn(f, img, panel.series[0]), 0.3);
  EXPECT_GT(fraction_drawn(f, img, panel.series[4]), 0.3);
}

TEST(Figures, APdfFigureWithoutPdfsSaysSo) {
  const app::RunData r = make_run(false);
  const render::Figure f = app::make_figure("fig4a", {r});
  EXPECT_FALSE(render::has_data(f.panels.at(0)));
  EXPECT_FALSE(f.panels[0].note.empty());
}

// The message a wrong number of data files gets, exactly: one file is "1 data file".
TEST(Figures, AFigureGivenTheWrongNumberOfRunsSaysHowManyItTakes) {
  const app::RunData r = make_run(false);
  auto message = [](const std::string& name, const std::vector<app::RunData>& runs) {
    try {
      app::make_figure(name, runs);
    } catch (const std::runtime_error& e) {
      return std::string(e.what());
    }
    return std::string("no error");
  };
  EXPECT_EQ(message("fig4a", {r, r}), "figure fig4a takes 1 data file, got 2");
  EXPECT_EQ(message("fig4c", {}), "figure fig4c takes 1 data file, got 0");
  EXPECT_EQ(message("fig6", {r}), "figure fig6 takes 2 data files, got 1");
  EXPECT_EQ(message("fig6", {r, r, r}), "figure fig6 takes 2 data files, got 3");
}

}  // namespace

namespace {

using sim::Vec3;

// A run of 60 high with pdfs at L/30 = 2 and L/10 = 6: 3 balls at z = 2, one of them at 10 V_e.
// One ball of three at z = 2 beyond the pdfs' range (10 > 5 V_e), along the axis given (2: z).
app::RunData run_with_a_fast_ball(int axis = 2) {
  sim::StatsConfig c;
  c.pdf_z = {2.0, 6.0};
  c.phase_bins = 2;
  sim::StatsAccumulator acc(c);
  const std::vector<Vec3> r = {Vec3(5, 5, 2.0), Vec3(6, 5, 2.1), Vec3(7, 5, 2.2), Vec3(5, 5, 6.0)};
  std::vector<Vec3> v = {Vec3(0, 0, 1.0), Vec3(0, 0, 1.0), Vec3(0, 0, -1.0), Vec3(0, 0, 0.5)};
  v[0][axis] = 10.0;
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

TEST(Figures, TheOverflowLineNamesTheWorstComponentWhicheverItIs) {
  const char* names[3] = {"|vx|", "|vy|", "|vz|"};
  for (int axis = 0; axis < 3; ++axis) {
    const std::string line = app::pdf_overflow_line(run_with_a_fast_ball(axis).stats);
    EXPECT_EQ(line.rfind(std::string("pdfs: 33.3% of the balls at z = 2 have ") + names[axis] + " beyond 5", 0), 0u)
        << line;
  }
}

}  // namespace

namespace {

// Every figure at every style: a legend inside a panel crosses none of its curves (outside the
// plot area it cannot); the page is the style's; the axes say their units.
TEST(Figures, LegendsCoverNoCurveAtEveryStyle) {
  for (const auto& name : app::figure_names()) {
    const app::RunData& r = app::figure_needs_rough(name) ? rough_run() : paper_run();
    const std::vector<app::RunData> runs(app::figure_inputs(name), r);
    for (const auto preset : {app::FigurePreset::Column, app::FigurePreset::Page, app::FigurePreset::Slide}) {
      const render::Figure f = app::make_figure(name, runs, app::style_of(preset));
      const auto layout = render::layout_figure(f);
      for (size_t i = 0; i < f.panels.size(); ++i) {
        const auto& l = layout[i];
        if (!l.legend || l.legend->x0 >= l.area.x1 || l.legend->y0 >= l.area.y1) continue;  // outside
        EXPECT_EQ(render::curves_crossing(l.area, f.panels[i], *l.legend, 0), 0)
            << name << " " << app::figure_preset_names().name(preset) << " panel " << i;
      }
    }
  }
  const app::RunData& r = paper_run();
  const double widths[] = {3.4 * 72, 7.0 * 72, 10.0 * 72};
  int k = 0;
  for (const auto preset : {app::FigurePreset::Column, app::FigurePreset::Page, app::FigurePreset::Slide})
    EXPECT_DOUBLE_EQ(app::make_figure("fig4a", {r}, app::style_of(preset)).width, widths[k++]);
  app::FigureStyle custom;
  custom.width = 300, custom.height = 200, custom.font = 7, custom.title = false;
  const render::Figure f = app::make_figure("fig4c", {r}, custom);
  EXPECT_EQ(f.width, 300);
  EXPECT_EQ(f.height, 200);
  EXPECT_EQ(f.font, 7);
  EXPECT_FALSE(f.titles);
}

// Every figure at every style: each legend lies inside the page, clear of its edges by its
// frame's width at least, and takes at most a quarter of the page (a panel's, or the figure's own
// legend under the panels); each plot area keeps room for its curves.
TEST(Figures, LegendsLieInsideThePageAndTakeAtMostAQuarterOfItAtEveryStyle) {
  for (const auto& name : app::figure_names()) {
    const app::RunData& r = app::figure_needs_rough(name) ? rough_run() : paper_run();
    const std::vector<app::RunData> runs(app::figure_inputs(name), r);
    for (const auto preset : {app::FigurePreset::Column, app::FigurePreset::Page, app::FigurePreset::Slide}) {
      const render::Figure f = app::make_figure(name, runs, app::style_of(preset));
      const std::string where = name + " " + app::figure_preset_names().name(preset);
      const double page = f.width * f.height, edge = 0.06 * f.font;
      const auto layout = render::layout_figure(f);
      for (size_t i = 0; i < f.panels.size(); ++i) {
        const auto& a = layout[i].area;
        EXPECT_GT((a.x1 - a.x0) * (a.y1 - a.y0), 0.3 * page / f.panels.size()) << where << " panel " << i;
        if (!layout[i].legend) continue;
        const render::Rect& l = *layout[i].legend;
        EXPECT_GE(l.x0, edge) << where << " panel " << i;
        EXPECT_GE(l.y0, edge) << where << " panel " << i;
        EXPECT_LE(l.x1, f.width - edge) << where << " panel " << i;
        EXPECT_LE(l.y1, f.height - edge) << where << " panel " << i;
        EXPECT_LE((l.x1 - l.x0) * (l.y1 - l.y0), 0.25 * page) << where << " panel " << i;
      }
      const render::FigureLegend band = render::layout_legend(f);
      EXPECT_LE(band.height, 0.25 * f.height) << where;
    }
  }
}

// Every figure: two curves of a panel that its legend names differently are drawn differently
// (colour or dash), so that a reader tells each from the legend.
TEST(Figures, CurvesNamedApartAreDrawnApart) {
  for (const auto& name : app::figure_names()) {
    const app::RunData& r = app::figure_needs_rough(name) ? rough_run() : paper_run();
    const std::vector<app::RunData> runs(app::figure_inputs(name), r);
    const render::Figure f = app::make_figure(name, runs, app::style_of(app::FigurePreset::Page));
    for (size_t i = 0; i < f.panels.size(); ++i) {
      const auto& series = f.panels[i].series;
      for (size_t a = 0; a < series.size(); ++a)
        for (size_t b = a + 1; b < series.size(); ++b) {
          if (series[a].label.empty() || series[b].label.empty() || series[a].label == series[b].label) continue;
          EXPECT_TRUE(series[a].color != series[b].color || series[a].dash != series[b].dash)
              << name << " panel " << i << ": " << series[a].label << " and " << series[b].label;
        }
    }
  }
}

// The same run said to have V_e = 2: its speeds in V_e are halved, its T and P quartered.
app::RunData fast_run(const app::RunData& r) {
  app::RunData fast = r;
  fast.meta.v_e = 2.0;
  return fast;
}

// A figure of several panels has each tagged (a), (b), ... row by row; a figure of two runs heads
// its columns with their names, drawn with or without titles, and no title repeats; fig6 draws
// a row's quantity on one scale in both columns, whatever the runs' ranges.
TEST(Figures, PanelsAreTaggedColumnsHeadedByTheirRunsAndFig6sRowsShareAScale) {
  app::RunData a = paper_run(), b = fast_run(paper_run());
  b.title = "thermal, N = 1200, e = 0.8";
  for (const bool titles : {true, false}) {
    app::FigureStyle style = app::style_of(app::FigurePreset::Column);
    style.title = titles;
    const render::Figure f6 = app::make_figure("fig6", {a, b}, style);
    ASSERT_EQ(f6.panels.size(), 6u);
    EXPECT_EQ(f6.titles, titles);
    const char* tags[] = {"(a)", "(b)", "(c)", "(d)", "(e)", "(f)"};
    for (int i = 0; i < 6; ++i) {
      const render::Panel& p = f6.panels[i];
      EXPECT_EQ(p.tag, tags[i]);
      EXPECT_EQ(p.title, i == 0 ? a.title : (i == 1 ? b.title : "")) << i;
      EXPECT_EQ(render::title_shown(f6, p), i < 2) << i;
    }
    for (int row = 0; row < 3; ++row) {
      const render::Panel &l = f6.panels[2 * row], &r = f6.panels[2 * row + 1];
      ASSERT_TRUE(l.y.lo && l.y.hi && r.y.lo && r.y.hi) << row;
      EXPECT_EQ(*l.y.lo, *r.y.lo) << row;
      EXPECT_EQ(*l.y.hi, *r.y.hi) << row;
      // The union of both columns' data (b's T and P are a's over 4: the scale is a's).
      EXPECT_LE(*l.y.lo, std::min(render::data_range(l, true).first, render::data_range(r, true).first));
      EXPECT_GE(*l.y.hi, std::max(render::data_range(l, true).second, render::data_range(r, true).second));
    }
  }
  // One run's stacked rows: its name once, over the first panel (and not without titles).
  const render::Figure p = app::make_figure("profiles", {a});
  ASSERT_EQ(p.panels.size(), 3u);
  for (int i = 0; i < 3; ++i) {
    EXPECT_EQ(p.panels[i].tag, std::string("(") + char('a' + i) + ")");
    EXPECT_EQ(p.panels[i].title, i == 0 ? a.title : "");
    EXPECT_FALSE(p.panels[i].heading);
  }
  // A figure of one panel has no tag; letters off, none has, and the column headings stay.
  EXPECT_EQ(app::make_figure("fig4a", {a}).panels.at(0).tag, "");
  app::FigureStyle plain = app::style_of(app::FigurePreset::Column);
  plain.letters = false, plain.title = false;
  const render::Figure bare = app::make_figure("fig6", {a, b}, plain);
  for (const render::Panel& q : bare.panels) EXPECT_EQ(q.tag, "");
  EXPECT_TRUE(render::title_shown(bare, bare.panels[0]));
  EXPECT_EQ(bare.panels[1].title, b.title);
}

TEST(Figures, ProfilesHaveUnitsAndErrorBandsAndFig6ItsFourWindows) {
  const app::RunData& r = paper_run();
  const render::Figure f6 = app::make_figure("fig6", {r, r});
  ASSERT_EQ(f6.panels.size(), 6u);
  // Row by row: N, N+, N- | T+, T- | P+, P-, each in 4 windows.
  const size_t per_row[] = {12, 8, 8};
  const char* units[] = {"balls per bin", "m V_e^{2}", "m V_e^{2} per bin"};
  for (int i = 0; i < 6; ++i) {
    const render::Panel& p = f6.panels[i];
    EXPECT_EQ(p.series.size(), per_row[i / 2]) << i;
    EXPECT_NE(p.y.label.find(units[i / 2]), std::string::npos) << p.y.label;
    EXPECT_EQ(p.x.label, "z / D");
    EXPECT_FALSE(p.legend);  // the figure's legend, under the panels
    for (size_t s = 0; s < p.series.size(); ++s) EXPECT_EQ(p.series[s].dash, app::window_dash(static_cast<int>(s % 4)));
  }
  EXPECT_EQ(f6.legend.size(), 7u);  // N, +, -, windows 1-4
  for (const char* name : {"fig4b", "fig4c", "fig6", "profiles"}) {
    const render::Figure f = app::make_figure(name, std::vector<app::RunData>(app::figure_inputs(name), r));
    for (const auto& p : f.panels)
      for (const auto& s : p.series) {
        EXPECT_TRUE(s.band) << name;
        int finite = 0;
        for (double e : s.err) finite += std::isfinite(e) && e > 0;
        EXPECT_GT(finite, static_cast<int>(s.err.size()) / 2) << name << " " << s.label;
      }
  }
  // fig5 compares on one pair of axes, whatever the two runs' ranges.
  const render::Figure f5 = app::make_figure("fig5", {r, fast_run(r)});
  ASSERT_EQ(f5.panels.size(), 2u);
  ASSERT_TRUE(f5.panels[0].x.lo && f5.panels[0].x.hi && f5.panels[0].y.lo && f5.panels[0].y.hi);
  EXPECT_EQ(f5.panels[0].x.lo, f5.panels[1].x.lo);
  EXPECT_EQ(f5.panels[0].x.hi, f5.panels[1].x.hi);
  EXPECT_EQ(f5.panels[0].y.hi, f5.panels[1].y.hi);
  EXPECT_LE(*f5.panels[0].x.lo, render::data_range(f5.panels[0], false).first);
  EXPECT_GE(*f5.panels[1].x.hi, render::data_range(f5.panels[0], false).second);
  // T and P in units of m V_e^2: the same run with V_e twice as large has a quarter the T.
  app::RunData fast = r;
  fast.meta.v_e = 2.0;
  const render::Panel slow_t = app::make_figure("fig4c", {r}).panels[0];
  const render::Panel fast_t = app::make_figure("fig4c", {fast}).panels[0];
  for (size_t c = 0; c < slow_t.series[0].y.size(); ++c)
    if (std::isfinite(slow_t.series[0].y[c])) {
      EXPECT_DOUBLE_EQ(fast_t.series[0].y[c], slow_t.series[0].y[c] / 4);
    }
}

}  // namespace

namespace {

TEST(Figures, RotationDrawsTtrTrotAndTheirRatioInEachWindowAndTheAxesOverTheRun) {
  const app::RunData& r = rough_run();
  const double v2 = r.meta.v_e * r.meta.v_e;
  const render::Figure f = app::make_figure("rotation", {r});
  ASSERT_EQ(f.panels.size(), 3u);
  // Panel 1: T_tr, then T_rot, 4 windows each, in m V_e^2; panel 2: R, unscaled; panel 3: the
  // axes and the split, whole run.
  ASSERT_EQ(f.panels[0].series.size(), 8u);
  ASSERT_EQ(f.panels[1].series.size(), 4u);
  ASSERT_EQ(f.panels[2].series.size(), 5u);
  const char* first[] = {"T_tr", "T_rot"};
  for (int q = 0; q < 2; ++q)
    for (int w = 0; w < 4; ++w) {
      const render::Series& s = f.panels[0].series[q * 4 + w];
      const sim::Table& t = r.stats.pairs.at(first[q]);
      for (int c = 0; c < t.cols; ++c)
        if (std::isfinite(t.at(w, c))) EXPECT_DOUBLE_EQ(s.y[c], t.at(w, c) / v2) << first[q] << " " << w << " " << c;
    }
  const sim::Table& R = r.stats.pairs.at("R");
  for (int w = 0; w < 4; ++w)
    for (int c = 0; c < R.cols; ++c)
      if (std::isfinite(R.at(w, c))) EXPECT_DOUBLE_EQ(f.panels[1].series[w].y[c], R.at(w, c));
  const char* last[] = {"Trot_x", "Trot_y", "Trot_z", "T_rot_plus", "T_rot_minus"};
  for (int q = 0; q < 5; ++q) {
    const sim::Table& t = r.stats.pairs.at(last[q]);
    const int c = t.cols / 2;
    EXPECT_DOUBLE_EQ(f.panels[2].series[q].y[c], t.at(t.rows - 1, c) / v2) << last[q];
  }
  // A driven rough gas spins less than it moves (smooth walls feed translation only): R < 1.
  for (int c = 0; c < R.cols; ++c)
    if (std::isfinite(R.at(4, c))) EXPECT_LT(R.at(4, c), 1.0) << c;
  // A smooth gas's file is refused, by name.
  try {
    app::make_figure("rotation", {paper_run()});
    ADD_FAILURE() << "a smooth run drew the rotation figure";
  } catch (const std::runtime_error& e) {
    EXPECT_NE(std::string(e.what()).find("smooth gas"), std::string::npos) << e.what();
  }
  EXPECT_THROW(app::make_figure("pdf_wx", {paper_run()}), std::runtime_error);
}

// The colours docs/figures.md names: N and T_tr black, the + quantities and T_rot red, the -
// ones blue, R green, T_rot's axes teal, yellow and purple; in every window of every profile figure.
TEST(Figures, EveryCurveHasTheColourTheDocsName) {
  const render::Rgb black{0.0f, 0.0f, 0.0f}, red{0.85f, 0.10f, 0.10f}, blue{0.10f, 0.25f, 0.85f},
      green{0.10f, 0.60f, 0.10f}, teal{0.00f, 0.60f, 0.60f}, yellow{0.85f, 0.70f, 0.00f},
      purple{0.55f, 0.10f, 0.65f};
  auto named = [&](const std::string& label) -> std::optional<render::Rgb> {
    auto starts = [&](const char* s) { return label.rfind(s, 0) == 0; };
    if (starts("N window") || label == "N" || starts("T_{tr}")) return black;
    if (label.find("_{+}") != std::string::npos || label.find(",+}") != std::string::npos) return red;
    if (label.find("_{−}") != std::string::npos || label.find(",−}") != std::string::npos) return blue;
    if (starts("T_{rot} window")) return red;
    if (starts("R window")) return green;
    if (label == "T_{rot,x}") return teal;
    if (label == "T_{rot,y}") return yellow;
    if (label == "T_{rot,z}") return purple;
    return std::nullopt;
  };
  int checked = 0;
  for (const char* name : {"fig4b", "fig4c", "fig6", "profiles", "rotation"}) {
    const app::RunData& r = app::figure_needs_rough(name) ? rough_run() : paper_run();
    const render::Figure f = app::make_figure(name, std::vector<app::RunData>(app::figure_inputs(name), r));
    for (const auto& p : f.panels)
      for (const auto& s : p.series)
        if (const auto c = named(s.label)) {
          // Window k (1-based) of a curve: its colour mixed with white, 60%, 40%, 20%, 0%.
          const size_t at = s.label.find(" window ");
          const float white = at == std::string::npos ? 0.0f : std::array{0.6f, 0.4f, 0.2f, 0.0f}.at(std::stoi(s.label.substr(at + 8)) - 1);
          for (int k = 0; k < 3; ++k)
            EXPECT_FLOAT_EQ(s.color[k], (*c)[k] + white * (1.0f - (*c)[k])) << name << ": " << s.label;
          ++checked;
        }
  }
  EXPECT_GE(checked, 8 + 8 + 2 * 28 + 7 + 17);
}

// Relative luminance (sRGB components taken as linear: a ranking, not a colorimeter).
double luminance(const render::Rgb& c) { return 0.2126 * c[0] + 0.7152 * c[1] + 0.0722 * c[2]; }

// At a column's size the four windows are told apart by lightness as well as dash: in every
// window figure each quantity's windows differ in dash and step in luminance by at least 0.1
// (window 1 the lightest, the last the colour itself), and the legend's window lines show the same
// dash and shade order.
TEST(Figures, WindowsDifferInLightnessAsWellAsDash) {
  int checked = 0;
  for (const char* name : {"fig4b", "fig4c", "fig6", "rotation"}) {
    const app::RunData& r = app::figure_needs_rough(name) ? rough_run() : paper_run();
    const render::Figure f = app::make_figure(name, std::vector<app::RunData>(app::figure_inputs(name), r));
    for (const auto& p : f.panels) {
      std::map<std::string, std::vector<const render::Series*>> by_quantity;
      for (const auto& s : p.series) {
        const size_t at = s.label.find(" window ");
        if (at != std::string::npos) by_quantity[s.label.substr(0, at)].push_back(&s);
      }
      for (const auto& [q, windows] : by_quantity) {
        ASSERT_EQ(windows.size(), 4u) << name << " " << q;
        for (size_t w = 1; w < windows.size(); ++w) {
          EXPECT_LE(luminance(windows[w]->color), luminance(windows[w - 1]->color) - 0.1) << name << " " << q << " " << w;
          for (size_t v = 0; v < w; ++v) EXPECT_NE(windows[w]->dash, windows[v]->dash) << name << " " << q;
        }
        ++checked;
      }
    }
    // The legend's window lines: one per window, in the series' dashes, lightest first.
    std::vector<render::LegendEntry> legend = f.legend;
    for (const auto& p : f.panels) legend.insert(legend.end(), p.legend_entries.begin(), p.legend_entries.end());
    std::vector<const render::LegendEntry*> lines;
    for (const auto& e : legend)
      if (e.label.rfind("window ", 0) == 0) lines.push_back(&e);
    ASSERT_GE(lines.size(), 4u) << name;
    for (size_t w = 0; w < 4; ++w) {
      EXPECT_EQ(lines[w]->label, "window " + std::to_string(w + 1));
      EXPECT_EQ(lines[w]->dash, app::window_dash(static_cast<int>(w)));
      if (w) EXPECT_LE(luminance(lines[w]->color), luminance(lines[w - 1]->color) - 0.1) << name;
    }
  }
  EXPECT_GE(checked, 2 + 2 + 2 * 5 + 3);
}

// A pdf figure takes each of its positions from the table's position within half a bin of it
// (a file's positions are bin centres): 0.4 of a bin off, every curve is drawn; 0.6 off, none.
TEST(Figures, PdfFiguresFindTheirPositionsWithinHalfABin) {
  for (const char* name : {"fig4a", "fig3b", "pdf_wx"}) {
    const bool spin = std::string(name) == "pdf_wx";
    const app::RunData& r = spin ? rough_run() : paper_run();
    const double bin = r.stats.z[1] - r.stats.z[0];
    const size_t drawn = app::make_figure(name, {r}).panels.at(0).series.size();
    EXPECT_GE(drawn, 3u) << name;
    for (const double off : {0.4, -0.4, 0.6, -0.6}) {
      app::RunData moved = r;
      for (sim::PdfTable* p : {&moved.stats.pdf[0], &moved.stats.pdf[1], &moved.stats.pdf_wx})
        for (double& z : p->z) z += off * bin;
      const render::Panel panel = app::make_figure(name, {moved}).panels.at(0);
      EXPECT_EQ(panel.series.size(), std::abs(off) < 0.5 ? drawn : 0u) << name << " " << off;
    }
  }
}

// pdf_wx says "no data" exactly when it has no spin pdf to draw (a file without its positions).
TEST(Figures, PdfWxSaysSoWhenItHasNoSpinPdfAndOnlyThen) {
  const render::Figure f = app::make_figure("pdf_wx", {rough_run()});
  EXPECT_TRUE(render::has_data(f.panels.at(0)));
  EXPECT_EQ(f.panels[0].note, "");
  app::RunData none = rough_run();
  none.stats.pdf_wx = sim::PdfTable{};
  const render::Figure g = app::make_figure("pdf_wx", {none});
  EXPECT_FALSE(render::has_data(g.panels.at(0)));
  EXPECT_EQ(g.panels[0].note, "no omega_x pdf at these z in this file");
}

TEST(Figures, PdfWxDrawsTheSpinPdfsAtFig3sPositionsAndTheCentresGaussian) {
  const app::RunData& r = rough_run();
  const render::Figure f = app::make_figure("pdf_wx", {r});
  const render::Panel& panel = f.panels.at(0);
  ASSERT_EQ(panel.series.size(), 6u);  // L/10, 3L/10, L/2, 7L/10, 9L/10 and the Gaussian
  EXPECT_TRUE(panel.y.log);
  EXPECT_NE(panel.x.label.find("ω_x"), std::string::npos);
  const sim::PdfTable& p = r.stats.pdf_wx;
  const double ve = r.meta.v_e;
  // L/2 is position 7 (kFig4's last): its curve is the table's row of the whole run, in V_e / D.
  const render::Series& centre = panel.series[2];
  int matched = 0;
  for (size_t i = 0; i < centre.x.size(); ++i)
    for (int b = 0; b < p.bins; ++b)
      if (std::abs(p.v[b] / ve - centre.x[i]) < 1e-12) {
        EXPECT_DOUBLE_EQ(centre.y[i], p.at(p.rows - 1, 7, b) * ve);
        ++matched;
      }
  EXPECT_EQ(matched, static_cast<int>(centre.x.size()));
  // The Gaussian's peak: 1 / sqrt(2 pi var), var = <w_x^2> at L/2 = Trot_x / I there, to the
  // statistics of a short run (5%).
  const render::Series& g = panel.series.back();
  double peak = 0;
  for (double y : g.y) peak = std::max(peak, y);
  const int bin = static_cast<int>(r.stats.z.size()) / 2;
  const double var = r.stats.profiles.at("Trot_x").at(4, bin) / 0.1;
  EXPECT_NEAR(peak / ve, 1.0 / std::sqrt(2 * M_PI * var), 0.05 / std::sqrt(2 * M_PI * var));
  EXPECT_DOUBLE_EQ(*panel.x.lo, -*panel.x.hi);
}

}  // namespace

namespace {

// Every figure: each swatch of a legend (the figure's, or a panel's own entries) is one that some
// curve of the figure is drawn with: its dash is a curve's, and its colour too unless it is a
// window's line-style swatch. A legend cannot name a colour or a line style nothing is drawn in.
TEST(Figures, EveryLegendSwatchIsTheColourOrDashOfACurveDrawn) {
  for (const auto& name : app::figure_names()) {
    const app::RunData& r = app::figure_needs_rough(name) ? rough_run() : paper_run();
    const render::Figure f = app::make_figure(name, std::vector<app::RunData>(app::figure_inputs(name), r));
    std::vector<render::Rgb> colours;
    std::vector<std::vector<double>> dashes;
    for (const auto& p : f.panels)
      for (const auto& s : p.series) colours.push_back(s.color), dashes.push_back(s.dash);
    auto check = [&](const std::vector<render::LegendEntry>& legend, const std::string& where) {
      for (const auto& e : legend) {
        const bool colour_drawn = std::find(colours.begin(), colours.end(), e.color) != colours.end();
        const bool dash_drawn = std::find(dashes.begin(), dashes.end(), e.dash) != dashes.end();
        EXPECT_TRUE(dash_drawn) << name << " " << where << ": " << e.label << " shows a dash no curve has";
        // A window's swatch shows its line style in a neutral colour; every other its curve's colour.
        if (e.label.rfind("window", 0) != 0)
          EXPECT_TRUE(colour_drawn) << name << " " << where << ": " << e.label << " shows a colour no curve has";
      }
    };
    check(f.legend, "figure legend");
    for (size_t i = 0; i < f.panels.size(); ++i) check(f.panels[i].legend_entries, "panel " + std::to_string(i));
  }
}

}  // namespace

namespace {

// A run between thermal walls at one temperature under gravity, with a hand-made n profile.
app::RunData thermal_run(double g, double t0, double t1) {
  app::RunData r;
  r.title = "thermal";
  r.n = 30;
  r.height = 60.0;
  r.gravity = g;
  r.drive.law = sim::Law::Thermal;
  r.drive.t_lower = t0, r.drive.t_upper = t1;
  const int bins = 59;
  for (int i = 0; i < bins; ++i) r.stats.z.push_back(0.5 + (i + 0.5));
  r.stats.profiles["n"] = sim::Table{1, bins, std::vector<double>(bins, 0.5), std::vector<double>(bins, 0.01)};
  return r;
}

}  // namespace

// The barometric law of the density figure: N balls in all (a sum rule), each bin e^{-|g| w / T}
// of the one below it (w the bin's width; of the one above for g > 0), and drawn only where it
// applies: thermal walls at one temperature under gravity, without jitter.
TEST(Figures, TheDensityFiguresBarometricLawHoldsItsBallsAndItsScaleHeight) {
  const double g = -0.05, t = 2.0, k = 0.05 / 2.0;
  const std::vector<double> law = app::barometric_counts(thermal_run(g, t, t));
  ASSERT_EQ(law.size(), 59u);
  double sum = 0.0;
  for (double n : law) sum += n;
  EXPECT_NEAR(sum, 30.0, 1e-12);
  for (size_t i = 1; i < law.size(); ++i) EXPECT_NEAR(law[i] / law[i - 1], std::exp(-k * 1.0), 1e-12) << i;
  const std::vector<double> up = app::barometric_counts(thermal_run(-g, t, t));  // pulled to the top
  for (size_t i = 0; i < law.size(); ++i) EXPECT_NEAR(up[i], law[law.size() - 1 - i], 1e-12) << i;
  EXPECT_TRUE(app::barometric_counts(thermal_run(g, t, 2 * t)).empty());   // two temperatures
  EXPECT_TRUE(app::barometric_counts(thermal_run(0.0, t, t)).empty());     // no gravity
  app::RunData jittered = thermal_run(g, t, t);
  jittered.jitter = true;
  EXPECT_TRUE(app::barometric_counts(jittered).empty());
  const render::Figure f = app::make_figure("density", {thermal_run(g, t, t)});
  ASSERT_EQ(f.panels.size(), 1u);
  EXPECT_TRUE(f.panels[0].y.log);
  ASSERT_EQ(f.panels[0].series.size(), 2u);
  EXPECT_EQ(f.panels[0].series[0].y, std::vector<double>(59, 0.5));  // the run's own profile
  EXPECT_EQ(f.panels[0].series[1].y, law);
  EXPECT_EQ(app::make_figure("density", {thermal_run(g, t, 2 * t)}).panels[0].series.size(), 1u);
}
