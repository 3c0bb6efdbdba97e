// The figures vibrobox draws, by name, said once: [[plot]] and `vibrobox plot` accept these,
// app/products/figures.cpp draws them (README, "Figures", says what each shows).
#pragma once

#include <string>
#include <vector>

namespace app {

// fig3a, fig3b, fig3c, fig4a, fig4b, fig4c, fig5, fig6, profiles, rotation, pdf_wx, density.
const std::vector<std::string>& figure_names();
// How many runs (data files) the figure takes: 2 for the comparisons fig5 and fig6, else 1.
int figure_inputs(const std::string& name);
// Whether the figure's y axes are logarithmic (fig4a, fig5, pdf_wx, phase_pdf_vz).
bool figure_log_y(const std::string& name);
// Whether all its panels plot one quantity on y, so that one y range fits them all: not fig6,
// profiles, rotation (their rows are N, T, P or T, R, T_rot).
bool figure_one_y_quantity(const std::string& name);
// Whether the figure draws a rough gas's spins (rotation, pdf_wx): smooth runs have none.
bool figure_needs_rough(const std::string& name);
// Animated over the drive phase (MP4 only): phase_pdf_vz, phase_profiles.
const std::vector<std::string>& animated_figure_names();

}  // namespace app
