// The panels the paper's figures are made of, from a run's statistics, in the model's units:
// z / D, V / V_e, T / m V_e^2, P / m V_e^2 per bin, N in balls per bin. Colours and positions are
// PHYSICS.md's; every curve that has errors draws them as a band.
#pragma once

#include <string>
#include <vector>

#include "app/products/figures.h"
#include "render/plot.h"

namespace app {

// The paper's curve colours, in order: red, blue, blue-green, black, grey, green, purple, yellow.
const render::Rgb& paper_colour(int k);
// The line styles of the 4 windows: solid, dashed, dotted, dash-dot.
const std::vector<double>& window_dash(int w);
// Window w's shade of a colour: the earlier the window, the lighter (mixed 60%, 40%, 20% with
// white; the last window the colour itself), so that the windows are told apart by lightness
// as well as dash where a column's dashes are short.
render::Rgb window_colour(const render::Rgb& colour, int w);
// Window w's line in a legend: its dash, in black's shade for that window.
render::LegendEntry window_entry(int w);

// A quantity drawn along z: its /stats name, its legend label and its colour.
struct Quantity {
  std::string name, label;
  int colour;
};

// p(V | z) at the given positions (fractions of L), whole run; component 0: z, 1: x, 2: y.
render::Panel pdf_panel(const RunData& r, int component, const std::vector<double>& fractions,
                        const std::vector<std::string>& names, bool log);
// p(omega_x | z) of a rough gas at the given positions, whole run, log-linear, in V_e / D; with
// the Gaussian of the variance at L/2 dashed.
render::Panel spin_pdf_panel(const RunData& r, const std::vector<double>& fractions,
                             const std::vector<std::string>& names);
// The quantities along z for each of the 4 windows: colour by quantity, line style by window,
// each with its window's error band. scale: divides the values (V_e^2 for T and P).
render::Panel window_panel(const RunData& r, const std::vector<Quantity>& quantities, const std::string& ylabel,
                           double scale);
// The quantities along z over the whole run, with error bands.
render::Panel profile_panel(const RunData& r, const std::vector<Quantity>& quantities, const std::string& ylabel,
                            double scale);
// N along z over the whole run on a log scale (bins of the file's binning, with errors), and where
// it applies (thermal walls at one temperature T under a constant g, no jitter) the barometric law
// n(z) ~ exp(-|g| z / T) of an elastic dilute gas, normalised to the run's N: not fitted.
render::Panel density_panel(const RunData& r);
// Whether the barometric law applies to the run, and its balls per bin there (empty if not).
std::vector<double> barometric_counts(const RunData& r);
// The drive laws over a period (fig3a).
render::Panel drive_panel(const RunData& r);

// The three rows of fig6 and `profiles`: N, T, P along z.
std::vector<Quantity> number_quantities();       // N, N+, N-
std::vector<Quantity> temperature_quantities();  // T+, T-
std::vector<Quantity> pressure_quantities();     // P+, P-
extern const char* const kNumberLabel;           // "N, N_{±} (balls per bin)"
extern const char* const kTemperatureLabel;      // "T_{±} / m V_e^{2}"
extern const char* const kPressureLabel;         // "P_{±} / m V_e^{2} per bin"
extern const char* const kZLabel;                // "z / D"

// V_e of the run (1 when the file has none), and its square for T and P.
double speed_unit(const RunData& r);

}  // namespace app
