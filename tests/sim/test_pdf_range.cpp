// The default speed range of the pdfs: the fastest wall speed of each law (against the law's own
// speed, sampled), and vmax = max(5 V_e, (1 + e_w) W_max + 5 sqrt(T_max)) with bins of 0.1 V_e.
#include <gtest/gtest.h>

#include <cmath>
#include <numbers>

#include "sim/drive.h"
#include "sim/pdf_range.h"

namespace {

TEST(PdfRange, FastestWallSpeedIsTheLawsOwn) {
  for (const char* law : {"sawtooth", "biparabolic", "sine", "static", "thermal"})
    for (double alpha : {0.5, 0.25, 0.8}) {
      sim::DriveParams d;
      d.law = sim::law_from_name(law), d.asymmetry = alpha, d.amplitude = 1.5, d.period = 3.0;
      const auto w = sim::make_wall_law(d, 60.0);
      double fastest = 0;
      for (int k = 0; k < 100000; ++k)
        fastest = std::max(fastest, std::abs(w->speed(d.period * (k + 0.5) / 100000)));
      // Sampled every 1e-5 T: the bi-parabola's peak is missed by at most Γ T 1e-5 / 2 = 4e-5 V /
      // α.
      EXPECT_NEAR(sim::max_wall_speed(d), fastest, 2e-4 * (1 + fastest)) << law << " " << alpha;
      EXPECT_LE(fastest, sim::max_wall_speed(d) * (1 + 1e-12)) << law << " " << alpha;
    }
}

TEST(PdfRange, CoversABallOffTheFastestWallAndTheHottestGas) {
  sim::DriveParams d;  // b = 1, T = 4: V_e = 1
  d.law = sim::Law::Sawtooth;
  EXPECT_DOUBLE_EQ(sim::default_pdf_vmax(d, 1.0), 2 * 1 + 5);  // W_max = V_e
  d.asymmetry = 0.25;
  EXPECT_DOUBLE_EQ(sim::default_pdf_vmax(d, 1.0), 2 * 2 + 5);  // the fast leg: 2b/(T/4) = 2
  d.law = sim::Law::Biparabolic;
  EXPECT_DOUBLE_EQ(sim::default_pdf_vmax(d, 1.0), 2 * 2 + 5);  // peak 8b/T = 2 V_e
  d.e_wall = 0.5;
  EXPECT_DOUBLE_EQ(sim::default_pdf_vmax(d, 4.0), 1.5 * 2 + 10);
  d.law = sim::Law::Sine, d.e_wall = 1;
  EXPECT_DOUBLE_EQ(sim::default_pdf_vmax(d, 1.0), 2 * std::numbers::pi / 2 + 5);
  d.law = sim::Law::Thermal, d.t_lower = 1, d.t_upper = 2;
  EXPECT_DOUBLE_EQ(sim::default_pdf_vmax(d, 1.0), 5 * std::sqrt(2.0));  // the hotter wall
  d.law = sim::Law::Static;
  EXPECT_DOUBLE_EQ(sim::default_pdf_vmax(d, 0.25), 5.0);  // never below 5 V_e
  d.amplitude = 2;                                        // V_e = 2
  EXPECT_DOUBLE_EQ(sim::default_pdf_vmax(d, 0.25), 10.0);
  // Bins of 0.1 V_e: 100 over the old ±5 V_e, 180 over ±9; at least 100, at most 2000.
  EXPECT_EQ(sim::default_pdf_bins(5.0, 1.0), 100);
  EXPECT_EQ(sim::default_pdf_bins(9.0, 1.0), 180);
  EXPECT_EQ(sim::default_pdf_bins(18.0, 2.0), 180);
  EXPECT_EQ(sim::default_pdf_bins(1.0, 1.0), 100);
  EXPECT_EQ(sim::default_pdf_bins(1e4, 1.0), 2000);
}

}  // namespace
