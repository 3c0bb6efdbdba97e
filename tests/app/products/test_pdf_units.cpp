// The pdf and drive figures at units that are not the paper's (b = 1.5, T = 2.4, V_e = 2.5, a
// cell 42 high; and V_e = 1.25, 36 high): speeds plotted in V_e, densities in 1 / V_e, spins in
// V_e / D, at the positions the legend names as fractions of the run's own height; the drive as
// s / b against t / T. Compared to numbers written by hand, to 1e-12.
#include <gtest/gtest.h>

#include <cmath>
#include <string>

#include "app/products/figures.h"
#include "figure_units_data.h"
#include "render/plot.h"

namespace {

using namespace units_data;

// Series s is pdf position k of component comp in row `row`: x in V_e, y a density in 1 / V_e.
void expect_pdf(const render::Series& s, int comp, int row, int k) {
  ASSERT_EQ(s.x.size(), kSpeedsInVe.size()) << s.label;
  for (size_t b = 0; b < s.x.size(); ++b) {
    EXPECT_NEAR(s.x[b], kSpeedsInVe[b], 1e-12) << s.label << " bin " << b;
    EXPECT_NEAR(s.y[b], plotted_pdf(comp, row, k, static_cast<int>(b)), 1e-12) << s.label << " bin " << b;
  }
}

// Fig. 3's positions L/10, 3L/10, L/2, 7L/10, 9L/10 are pdf positions 1, 4, 7, 8, 9.
const int kFig3At[] = {1, 4, 7, 8, 9};

TEST(PdfUnits, Fig3PlotsSpeedsInVeAndDensitiesInOneOverVeAtFractionsOfTheHeight) {
  const app::RunData r = run(kA);
  for (const auto& [name, comp] : {std::pair<const char*, int>{"fig3b", 1}, {"fig3c", 0}}) {
    const render::Panel p = app::make_figure(name, {r}).panels.at(0);
    ASSERT_EQ(p.series.size(), 5u) << name;
    for (int i = 0; i < 5; ++i) expect_pdf(p.series[i], comp, 4, kFig3At[i]);
    EXPECT_EQ(p.series[0].label, "z = L/10");
  }
  const render::Panel c = app::make_figure("fig3c", {r}).panels.at(0);
  EXPECT_EQ(c.x.label, "V_z / V_e");
  EXPECT_EQ(c.y.label, "V_e p(V_z | z)");
  EXPECT_EQ(app::make_figure("fig3b", {r}).panels.at(0).x.label, "V_x / V_e");
}

TEST(PdfUnits, Fig4aPlotsInVeAndItsLegendSaysTheLossBeyondTheRangeInVe) {
  const app::RunData r = run(kA);
  const render::Panel p = app::make_figure("fig4a", {r}).panels.at(0);
  ASSERT_EQ(p.series.size(), 8u);
  for (int i = 0; i < 8; ++i) expect_pdf(p.series[i], 0, 4, i);
  // 10 of 50 balls at L/30 beyond the range, +-(1.8 + 0.6) V_e.
  EXPECT_EQ(p.series[0].label, "z = L/30 (20% beyond ±2.4 V_e)");
  EXPECT_EQ(p.series[1].label, "z = L/10");
}

TEST(PdfUnits, Fig5PlotsEachRunInItsOwnVeOnSharedAxes) {
  const app::RunData a = run(kA), b = run(kB);
  const render::Figure f = app::make_figure("fig5", {a, b});
  ASSERT_EQ(f.panels.size(), 2u);
  for (const auto& p : f.panels) {
    ASSERT_EQ(p.series.size(), 8u);
    for (int i = 0; i < 8; ++i) expect_pdf(p.series[i], 0, 4, i);
  }
  EXPECT_EQ(f.legend.at(0).label, "z = L/30 (20% beyond ±2.4 V_e)");
  EXPECT_EQ(*f.panels[0].x.lo, *f.panels[1].x.lo);
}

TEST(PdfUnits, PdfWxPlotsSpinsInVeOverDAndTheCentresGaussianInTheSameUnits) {
  const app::RunData r = run(kA);
  const render::Panel p = app::make_figure("pdf_wx", {r}).panels.at(0);
  ASSERT_EQ(p.series.size(), 6u);
  for (int i = 0; i < 5; ++i) expect_pdf(p.series[i], 3, 4, kFig3At[i]);
  EXPECT_EQ(p.x.label, "ω_x D / V_e");
  // 10 spins in each bin at L/2: <w^2> = (1.8^2 + 0.6^2) / 2 V_e^2 = 1.8 V_e^2, less the bins'
  // (1.2 V_e)^2 / 12 = 0.12 V_e^2: a Gaussian of variance 1.68 in (V_e / D)^2.
  const render::Series& g = p.series.back();
  ASSERT_EQ(g.x.size(), 4u);
  for (size_t b = 0; b < 4; ++b) {
    EXPECT_NEAR(g.x[b], kSpeedsInVe[b], 1e-12);
    const double x = kSpeedsInVe[b];
    EXPECT_NEAR(g.y[b], std::exp(-x * x / (2 * 1.68)) / std::sqrt(2 * M_PI * 1.68), 1e-12) << b;
  }
  EXPECT_NEAR(*p.x.hi, 1.8, 1e-12);
}

TEST(PdfUnits, PhasePdfFramesPlotInVeOnAxesOverTheWholeSpeedRange) {
  const app::RunData r = run(kA);
  const auto frames = app::make_animation("phase_pdf_vz", r);
  ASSERT_EQ(frames.size(), 2u);
  for (int j = 0; j < 2; ++j) {
    const render::Panel& p = frames[j].panels.at(0);
    ASSERT_EQ(p.series.size(), 8u);
    for (int i = 0; i < 8; ++i) expect_pdf(p.series[i], 0, j, i);
    EXPECT_NEAR(*p.x.lo, -1.8, 1e-12);
    EXPECT_NEAR(*p.x.hi, 1.8, 1e-12);
  }
  EXPECT_EQ(frames[1].panels[0].series[0].label, "z = L/30 (20% beyond ±2.4 V_e)");
}

// fig3a: s(t) / b against t / T, for b = 1.5 and T = 2.4; the symmetric saw-tooth a triangle
// from -1 at perigee to +1 at t = T / 2, the non-symmetric one (alpha = 0.25) rising in T / 4.
TEST(PdfUnits, Fig3aPlotsTheDriveAsSOverBAgainstTOverT) {
  const app::RunData r = run(kA);
  const render::Panel p = app::make_figure("fig3a", {r}).panels.at(0);
  EXPECT_EQ(p.title, "drive laws (b = 1.5 D, T = 2.4)");
  EXPECT_EQ(p.x.label, "t / T");
  EXPECT_EQ(p.y.label, "s(t) / b");
  ASSERT_EQ(p.series.size(), 5u);
  for (int k = 0; k <= 400; ++k) {
    const double u = k / 400.0;
    EXPECT_NEAR(p.series[0].x[k], u, 1e-12);
    EXPECT_NEAR(p.series[0].y[k], u <= 0.5 ? -1 + 4 * u : 3 - 4 * u, 1e-12) << u;  // ST Sym
    EXPECT_NEAR(p.series[1].y[k], u <= 0.25 ? -1 + 8 * u : 1 - (u - 0.25) * 8 / 3, 1e-12) << u;  // ST Nsym
    for (int s = 2; s < 4; ++s) EXPECT_LE(std::abs(p.series[s].y[k]), 1 + 1e-12) << s << " " << u;  // BP
    EXPECT_EQ(p.series[4].y[k], 0.0);  // static walls
  }
  EXPECT_NEAR(p.series[2].y[200], 1.0, 1e-12);  // BP Sym's apogee at T / 2
  EXPECT_NEAR(p.series[2].y[0], -1.0, 1e-12);
  // The legend: the non-symmetric laws say their alpha, the symmetric ones and the walls none.
  const std::vector<std::string> labels = {"ST Sym", "ST Nsym (α = 0.25)", "BP Sym", "BP Nsym (α = 0.25)",
                                           "thermal (static walls)"};
  for (size_t k = 0; k < labels.size(); ++k) EXPECT_EQ(p.series[k].label, labels[k]);
}

}  // namespace
