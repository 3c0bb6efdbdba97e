// The paper's figures from stored statistics (PHYSICS.md gives the positions and colours):
// fig3a (the drive laws over a period), fig3b / fig3c (linear p(Vx), p(Vz) at five z), fig4a
// (log-linear p(Vz) at eight z), fig4b / fig4c (P+- and T+- along z for the 4 windows), fig5
// (log-linear p(Vz) of two runs, e.g. BP Sym and thermal), fig6 (N, N+-, T+-, P+- of two runs
// side by side).
#pragma once

#include <string>
#include <vector>

#include "app/scene/figure_names.h"
#include "app/scene/figure_style.h"
#include "render/plot.h"
#include "sim/drive.h"
#include "io/stats_tables.h"

namespace app {

// A run as the plots need it: its statistics, and its drive as the data file says.
struct RunData {
  std::string path, title;  // title: "ST Sym, N = 1200, e = 0.8"
  sim::StatsResult stats;
  io::StatsMeta meta;
  sim::DriveParams drive;
  double height = 60.0;  // Lz
  int n = 0;             // N
  double gravity = 0.0;  // g along z (0 without)
  bool jitter = false;   // under g-jitter
};

// Throws std::runtime_error when the runs do not fit the figure (how many, what they hold).
// The figure at the style's size (default: a page, 7 in wide, 10 pt text).
render::Figure make_figure(const std::string& name, const std::vector<RunData>& runs, const FigureStyle& style = {});

// Animated figures over the drive phase, from /stats/phase (scenes with stats.phase_bins > 0):
// "phase_pdf_vz" (log-linear p(Vz) at the Fig. 4a positions) and "phase_profiles" (n, T+, T-
// along z). frame k of n shows phase bin k; the axes stay fixed over the movie.
// style: the frames' size (a slide gives 1920 x 1080 pixels).
std::vector<render::Figure> make_animation(const std::string& name, const RunData& run,
                                           const FigureStyle& style = style_of(FigurePreset::Slide));

// Says on stderr which panels of a figure have nothing to draw (the figure says "no data" too).
void warn_if_empty(const render::Figure& figure, const std::string& name);

// Reads a data file's statistics and drive; throws with a clear message when it is broken.
RunData read_run_data(const std::string& path);

}  // namespace app
