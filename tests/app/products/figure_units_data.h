// Hand-made statistics of runs whose units are not the paper's: drive amplitude b = 1.5 and
// period T = 2.4 (so V_e = 4b/T = 2.5), a cell 12 x 10 x 42 (7 bins of 6 along z); and a second
// run with b = 0.5, T = 1.6 (V_e = 1.25) in a cell 36 high, for the figures of two runs. D = 1
// is fixed by the model (PHYSICS.md), so z / D is z.
//
// Every table is filled from the number a figure must plot times the quantity's unit (m V_e^2
// for T and P, 1 for counts and R; densities in 1 / V_e, speeds in V_e), so that a test compares
// the plotted values to those numbers, written here by hand, and not to the code's own formula.
#pragma once

#include <cmath>
#include <map>
#include <string>
#include <vector>

#include "app/products/figures.h"
#include "sim/drive.h"
#include "sim/stats.h"

namespace units_data {

// The Fig. 3 and Fig. 4a positions, as fractions of the cell's height.
inline const std::vector<double> kFig3 = {1.0 / 10, 3.0 / 10, 1.0 / 2, 7.0 / 10, 9.0 / 10};
inline const std::vector<double> kFig4 = {1.0 / 30, 1.0 / 10, 1.0 / 6, 7.0 / 30,
                                          3.0 / 10, 11.0 / 30, 13.0 / 30, 1.0 / 2};

// The profiles, each with its index q (so that two quantities never plot the same numbers) and
// the power of V_e its unit carries.
struct Quantity {
  const char* name;
  int q, power;
};
inline const std::vector<Quantity> kQuantities = {
    {"n", 0, 0},       {"N_plus", 1, 0},     {"N_minus", 2, 0},     {"T_plus", 3, 2},     {"T_minus", 4, 2},
    {"P_plus", 5, 2},  {"P_minus", 6, 2},    {"T_tr", 7, 2},        {"T_rot", 8, 2},      {"R", 9, 0},
    {"Trot_x", 10, 2}, {"Trot_y", 11, 2},    {"Trot_z", 12, 2},     {"T_rot_plus", 13, 2}, {"T_rot_minus", 14, 2}};

inline int index_of(const std::string& name) {
  for (const auto& k : kQuantities)
    if (name == k.name) return k.q;
  return -1;
}

// What a z figure must plot for quantity q in row w (0-3 the windows, 4 the run) at pair c, and
// the half-width of its error band, in the axis's units.
inline double plotted(int q, int w, int c) { return 1.0 + c + 0.25 * w + 0.125 * q; }
inline double plotted_err(int q, int w, int c) { return 0.0625 * (1 + c) + 0.03125 * w + 0.015625 * q; }

// What a pdf figure must plot at pdf position p, speed bin b, row r (a density in 1 / V_e).
inline double plotted_pdf(int comp, int r, int p, int b) { return 0.1 * (p + 1) + 0.05 * b + 0.01 * r + 0.2 * comp; }

// The speed bins: centres +-0.6 and +-1.8 in V_e (bins of 1.2 V_e, the range +-2.4 V_e).
inline const std::vector<double> kSpeedsInVe = {-1.8, -0.6, 0.6, 1.8};

struct Units {
  double b, period, v_e, height;
};
inline const Units kA = {1.5, 2.4, 2.5, 42.0};
inline const Units kB = {0.5, 1.6, 1.25, 36.0};

inline sim::Table table(int q, int power, double v_e, int rows, int cols) {
  sim::Table t{rows, cols, {}, {}};
  const double unit = std::pow(v_e, power);
  for (int w = 0; w < rows; ++w)
    for (int c = 0; c < cols; ++c) {
      t.value.push_back(plotted(q, w, c) * unit);
      t.error.push_back(plotted_err(q, w, c) * unit);
    }
  return t;
}

// A pdf table of `rows` rows at the given positions; 10 balls in every bin, and at the first
// position of the last row 5 below and 5 above the range (20% lost).
inline sim::PdfTable pdf_table(int comp, const Units& u, int rows, const std::vector<double>& z) {
  sim::PdfTable p;
  p.rows = rows, p.positions = static_cast<int>(z.size()), p.bins = 4;
  p.z = z;
  for (double v : kSpeedsInVe) p.v.push_back(v * u.v_e);
  for (int r = 0; r < rows; ++r)
    for (int k = 0; k < p.positions; ++k) {
      for (int b = 0; b < p.bins; ++b) {
        p.value.push_back(plotted_pdf(comp, r, k, b) / u.v_e);
        p.count.push_back(10.0);
      }
      const double lost = r == rows - 1 && k == 0 ? 5.0 : 0.0;
      p.overflow.push_back(lost), p.overflow.push_back(lost);
    }
  return p;
}

// The pdf positions: every Fig. 3 and Fig. 4a position of this cell, in increasing z.
inline std::vector<double> pdf_positions(const Units& u) {
  std::vector<double> z;
  for (double f : kFig4) z.push_back(f * u.height);
  for (double f : {7.0 / 10, 9.0 / 10}) z.push_back(f * u.height);  // Fig. 3's beyond L/2
  return z;
}

// The run of units u: ST Sym, 7 bins of height / 7, every profile, pdfs, spins and 2 phase bins.
inline app::RunData run(const Units& u) {
  app::RunData r;
  r.path = "hand-made.h5";
  r.title = "hand-made";
  r.height = u.height;
  r.meta.v_e = u.v_e;
  r.drive.law = sim::Law::Sawtooth;
  r.drive.amplitude = u.b, r.drive.period = u.period;
  const int bins = 7;
  const double dz = u.height / bins;
  for (int k = 0; k < bins; ++k) r.stats.z.push_back((k + 0.5) * dz);
  for (int k = 0; k + 1 < bins; ++k) r.stats.z_pair.push_back((k + 1) * dz);
  for (const auto& k : kQuantities) {
    r.stats.pairs[k.name] = table(k.q, k.power, u.v_e, 5, bins - 1);
    r.stats.profiles[k.name] = table(k.q, k.power, u.v_e, 5, bins);
  }
  const std::vector<double> z = pdf_positions(u);
  for (int c = 0; c < 3; ++c) r.stats.pdf[c] = pdf_table(c, u, 5, z);
  r.stats.pdf_wx = pdf_table(3, u, 5, z);  // spins in V_e / D
  r.stats.phase = {0.25, 0.75};
  for (const char* name : {"n", "T_plus", "T_minus"}) {
    sim::Table t = table(index_of(name), name[0] == 'n' ? 0 : 2, u.v_e, 2, bins);
    t.error.assign(t.error.size(), NAN);  // phase profiles have no errors
    r.stats.phase_profiles[name] = t;
  }
  r.stats.phase_pdf_vz = pdf_table(0, u, 2, z);
  return r;
}

}  // namespace units_data
