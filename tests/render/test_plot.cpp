// Ticks, and figures drawn from known data: each curve's colour lies where its data map to.
#include <gtest/gtest.h>

#include <cmath>
#include <string>

#include "render/plot.h"
#include "render/render_error.h"
#include "render/ticks.h"

namespace {

TEST(Ticks, LinearNiceSteps) {
  const render::Ticks t = render::linear_ticks(0.0, 1.0);
  EXPECT_DOUBLE_EQ(t.lo, 0.0);
  EXPECT_DOUBLE_EQ(t.hi, 1.0);
  ASSERT_EQ(t.major.size(), 6u);  // step 0.2
  EXPECT_NEAR(t.major[1], 0.2, 1e-12);
  EXPECT_EQ(t.labels[1], "0.2");
  EXPECT_EQ(t.labels[0], "0.0");
  EXPECT_EQ(t.minor.size(), 5u * 3u);  // a step of 2x10^k is cut in 4: 3 minors between majors
}

TEST(Ticks, LinearRangeSnapsOutward) {
  const render::Ticks t = render::linear_ticks(-2.7, 5.3);
  EXPECT_LE(t.lo, -2.7);
  EXPECT_GE(t.hi, 5.3);
  // Step 2, cut in 4: the ends at the minor ticks just outside, the majors inside them.
  EXPECT_DOUBLE_EQ(t.lo, -3.0);
  EXPECT_DOUBLE_EQ(t.hi, 5.5);
  ASSERT_EQ(t.major.size(), 4u);
  EXPECT_DOUBLE_EQ(t.major.front(), -2.0);
  EXPECT_DOUBLE_EQ(t.major.back(), 4.0);
  EXPECT_EQ(t.labels.front(), "\u22122");
  EXPECT_EQ(t.minor.size(), 18u - 4u);  // -3, -2.5, ..., 5.5 but the majors
}

TEST(Ticks, TinyAndHugeRanges) {
  const render::Ticks tiny = render::linear_ticks(1.0, 1.0 + 3e-9);
  EXPECT_GE(tiny.major.size(), 3u);
  EXPECT_LE(tiny.major.size(), 12u);
  for (size_t k = 1; k < tiny.major.size(); ++k) EXPECT_GT(tiny.major[k], tiny.major[k - 1]);
  const render::Ticks huge = render::linear_ticks(0.0, 3e12);
  EXPECT_DOUBLE_EQ(huge.hi, 3e12);
  EXPECT_EQ(huge.labels.back(), "3e+12");
}

TEST(Ticks, SingleValueAndReversedAndNonFinite) {
  const render::Ticks one = render::linear_ticks(5.0, 5.0);
  EXPECT_LT(one.lo, 5.0);
  EXPECT_GT(one.hi, 5.0);
  const render::Ticks zero = render::linear_ticks(0.0, 0.0);
  EXPECT_LT(zero.lo, 0.0);
  EXPECT_GT(zero.hi, 0.0);
  const render::Ticks rev = render::linear_ticks(3.0, 1.0);
  EXPECT_LE(rev.lo, 1.0);
  EXPECT_GE(rev.hi, 3.0);
  const render::Ticks nan = render::linear_ticks(NAN, INFINITY);
  EXPECT_TRUE(std::isfinite(nan.lo) && std::isfinite(nan.hi));
}

TEST(Ticks, LogDecadesWithMinors) {
  // The lower end at 2e-4 (the 1-2-5 value just under 3e-4), the upper at the decade 1.
  const render::Ticks t = render::log_ticks(3e-4, 0.8);
  EXPECT_DOUBLE_EQ(t.lo, 2e-4);
  EXPECT_DOUBLE_EQ(t.hi, 1.0);
  ASSERT_EQ(t.major.size(), 4u);
  EXPECT_EQ(t.labels[0], "10^{\u22123}");  // a minus sign, not a hyphen
  EXPECT_EQ(t.labels.back(), "10^{0}");
  EXPECT_EQ(t.minor.size(), 4u * 8u);  // 2..9 in each decade, from 2e-4
  // A peak just over a decade ends at 2 times it, not at the next decade; 2.5 at 5.
  EXPECT_DOUBLE_EQ(render::log_ticks(1e-4, 1.02).hi, 2.0);
  EXPECT_DOUBLE_EQ(render::log_ticks(1e-4, 2.5).hi, 5.0);
  EXPECT_DOUBLE_EQ(render::log_ticks(1e-4, 6.0).hi, 10.0);
  EXPECT_DOUBLE_EQ(render::log_ticks(6e-4, 1.0).lo, 5e-4);
  // Where 1-2-5 ends would label one decade only, the ends are decades: [0.3, 0.8] on [0.1, 1].
  const render::Ticks narrow = render::log_ticks(0.3, 0.8);
  EXPECT_DOUBLE_EQ(narrow.lo, 0.1);
  EXPECT_DOUBLE_EQ(narrow.hi, 1.0);
  EXPECT_EQ(narrow.major.size(), 2u);
  // Many decades: labelled every few, no minor 2..9.
  const render::Ticks wide = render::log_ticks(1e-30, 1e10);
  EXPECT_LE(wide.major.size(), 9u);
  // A single value, zero or negative bounds: still a valid decade.
  const render::Ticks one = render::log_ticks(10.0, 10.0);
  EXPECT_LT(one.lo, one.hi);
  const render::Ticks bad = render::log_ticks(0.0, -1.0);
  EXPECT_GT(bad.lo, 0.0);
  EXPECT_LT(bad.lo, bad.hi);
}

bool has_colour_near(const render::Image& img, double x, double y, const render::Rgb& c, int radius = 2) {
  for (int dy = -radius; dy <= radius; ++dy)
    for (int dx = -radius; dx <= radius; ++dx) {
      const int px = static_cast<int>(std::lround(x)) + dx, py = static_cast<int>(std::lround(y)) + dy;
      if (px < 0 || py < 0 || px >= img.width || py >= img.height) continue;
      const uint8_t* p = img.pixel(px, py);
      bool close = true;
      for (int k = 0; k < 3; ++k) close = close && std::abs(p[k] - static_cast<int>(c[k] * 255)) < 40;
      if (close) return true;
    }
  return false;
}

TEST(Plot, CurvesLandWhereTheirDataMap) {
  render::Figure f;
  render::Panel p;
  p.x.label = "V_z";
  p.y.label = "p(V_z)";
  render::Series a, b;
  a.color = {0.85f, 0.1f, 0.1f};
  b.color = {0.1f, 0.25f, 0.85f};
  for (int k = 0; k <= 50; ++k) {
    const double x = -2 + 4.0 * k / 50;
    a.x.push_back(x), a.y.push_back(x * x);
    b.x.push_back(x), b.y.push_back(4 - x * x);
  }
  a.label = "x^{2}", b.label = "4 - x^{2}";
  p.series = {a, b};
  p.legend = false;
  f.panels = {p};
  f.width = 450, f.height = 300, f.dpi = 144;  // points; 2 pixels each
  const render::Image img = render::rasterize(f);
  EXPECT_EQ(img.width, 900);
  EXPECT_EQ(img.height, 600);
  const render::PlotArea area = render::plot_area(f, 0);  // in points
  auto px_x = [&](double x) { return 2 * area.map_x(x); };
  auto px_y = [&](double y) { return 2 * area.map_y(y); };
  for (double x : {-1.5, -0.7, 0.3, 1.1}) {
    EXPECT_TRUE(has_colour_near(img, px_x(x), px_y(x * x), a.color)) << x;
    EXPECT_TRUE(has_colour_near(img, px_x(x), px_y(4 - x * x), b.color)) << x;
    // And not elsewhere: midway between the two curves is background.
    const double mid = 0.5 * (x * x + 4 - x * x);
    if (std::abs(x * x - 2) > 0.6) {
      const uint8_t* px = img.pixel(int(px_x(x)), int(px_y(mid)));
      EXPECT_GT(px[0] + px[1] + px[2], 3 * 240) << x;
    }
  }
}

// An error band spans value - err to value + err in the axis's units, whatever the data's scale:
// its edges are those values through the plot area, the band is shaded between them and the
// background lies beyond.
TEST(Plot, ErrorBandSpansValueLessErrorToValuePlusError) {
  render::Figure f;
  render::Panel p;
  render::Series s;
  s.color = {0.85f, 0.1f, 0.1f};
  s.band = true;
  for (int k = 0; k <= 20; ++k) {
    s.x.push_back(30 + 2.0 * k);  // z from 30 to 70
    s.y.push_back(250.0 + 5.0 * k);
    s.err.push_back(40.0 + k);
  }
  p.series = {s};
  p.legend = false;
  p.y.lo = 100.0, p.y.hi = 450.0;
  f.panels = {p};
  f.width = 400, f.height = 300, f.dpi = 72;  // a pixel per point
  const render::PlotArea area = render::plot_area(f, 0);
  const render::ErrorBand band = render::error_band(area, f.panels[0], s);
  ASSERT_EQ(band.lower.size(), s.x.size());
  ASSERT_EQ(band.upper.size(), s.x.size());
  for (size_t k = 0; k < s.x.size(); ++k) {
    EXPECT_NEAR(band.upper[k].first, area.map_x(s.x[k]), 1e-12);
    EXPECT_NEAR(band.upper[k].second, area.map_y(290.0 + 6.0 * k), 1e-9) << k;  // y + err
    EXPECT_NEAR(band.lower[k].second, area.map_y(210.0 + 4.0 * k), 1e-9) << k;  // y - err
  }
  const render::Image img = render::rasterize(f);
  for (int k : {3, 10, 16}) {
    const int x = static_cast<int>(std::lround(area.map_x(s.x[k])));
    const double y = s.y[k], e = s.err[k];
    for (double inside : {y - 0.6 * e, y + 0.6 * e}) {
      const uint8_t* px = img.pixel(x, static_cast<int>(std::lround(area.map_y(inside))));
      EXPECT_GT(px[0], px[2] + 10) << k << " " << inside;  // the red band's shade
    }
    for (double outside : {y - 1.3 * e, y + 1.3 * e}) {
      const uint8_t* px = img.pixel(x, static_cast<int>(std::lround(area.map_y(outside))));
      EXPECT_GT(px[0] + px[1] + px[2], 3 * 245) << k << " " << outside;  // background
    }
  }
}

TEST(Plot, LogAxisSkipsZerosAndNaNsAndEmptyPanelsSayNoData) {
  render::Figure f;
  render::Panel p;
  p.y.log = true;
  render::Series s;
  s.x = {0, 1, 2, 3, 4};
  s.y = {1e-3, 0.0, NAN, -1.0, 1e-1};
  p.series = {s};
  f.panels = {p};
  EXPECT_TRUE(render::has_data(p));
  EXPECT_NO_THROW(render::rasterize(f));
  render::Panel empty;
  empty.y.log = true;
  render::Series z;
  z.x = {1, 2};
  z.y = {0, 0};
  empty.series = {z};
  EXPECT_FALSE(render::has_data(empty));
  f.panels = {empty};
  EXPECT_NO_THROW(render::rasterize(f));
}

}  // namespace

namespace {

// The plot area maps its tick range onto its rectangle: linearly, or by decades on a log axis
// (y down on screen), independently of how the curves use it.
TEST(Plot, AxesMapTheirRangeLinearlyOrByDecades) {
  render::Figure f;
  render::Panel p;
  render::Series s;
  s.x = {-3, 1, 5}, s.y = {1e-3, 1e-1, 10};
  p.series = {s};
  p.y.log = true;
  f.panels = {p};
  const render::PlotArea a = render::plot_area(f, 0);
  ASSERT_TRUE(a.ylog);
  ASSERT_FALSE(a.xlog);
  EXPECT_NEAR(a.map_x(a.xt.lo), a.x0, 1e-9);
  EXPECT_NEAR(a.map_x(a.xt.hi), a.x1, 1e-9);
  EXPECT_NEAR(a.map_x(0.5 * (a.xt.lo + a.xt.hi)), 0.5 * (a.x0 + a.x1), 1e-9);
  EXPECT_NEAR(a.map_y(a.yt.lo), a.y1, 1e-9);  // the bottom
  EXPECT_NEAR(a.map_y(a.yt.hi), a.y0, 1e-9);
  EXPECT_NEAR(a.map_y(std::sqrt(a.yt.lo * a.yt.hi)), 0.5 * (a.y0 + a.y1), 1e-9);  // decades evenly
  EXPECT_LE(a.yt.lo, 1e-3);
  EXPECT_GE(a.yt.hi, 10.0);
  EXPECT_LT(a.x0, a.x1);
  EXPECT_LT(a.y0, a.y1);
}

}  // namespace

// cairo's failures reach the caller as RenderError, never as a read of a broken surface: an
// image beyond cairo's 32767-pixel limit, a PDF or PNG in a folder that does not exist.
TEST(Plot, CairoFailuresBecomeRenderErrors) {
  render::Figure huge;
  huge.width = 40000, huge.height = 16;
  huge.panels.emplace_back();
  EXPECT_THROW(render::rasterize(huge), render::RenderError);
  render::Figure f;
  f.panels.emplace_back();
  for (const char* format : {"png", "pdf", "svg", "csv"}) {
    try {
      render::save_figure(f, "/nonexistent-vibrobox-folder/figure." + std::string(format), format);
      ADD_FAILURE() << format << ": no error";
    } catch (const render::RenderError& e) {
      EXPECT_NE(std::string(e.what()).find("nonexistent-vibrobox-folder"), std::string::npos) << e.what();
    }
  }
  EXPECT_NO_THROW(render::rasterize(f));
}
