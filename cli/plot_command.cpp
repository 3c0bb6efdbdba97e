// `vibrobox plot FILE... --figure NAME`: a figure from data files, without simulating; the phase
// animations as MP4.
#include <algorithm>
#include <cstdio>
#include <filesystem>
#include <map>
#include <memory>
#include <optional>
#include <stdexcept>
#include <string>
#include <utility>
#include <vector>

#include "app/products/figures.h"
#include "app/scene/param_reader.h"
#include "app/scene/text.h"
#include "cli/commands.h"
#include "io/output_file.h"
#include "render/video.h"

namespace cli {
namespace {

namespace fs = std::filesystem;

struct PlotArgs {
  std::vector<std::string> files;
  std::string figure, format = "png", out_dir;
  int cycles = 4, fps = 12;
  bool force = false;
  // The figure's style as given; absent: the preset's (a page; a slide for the movies).
  std::string style, width, height, xlim, ylim;
  std::optional<double> font, dpi;
  bool no_title = false, no_letters = false;
  bool data = false;  // the plotted numbers beside the figure, as CSV
};

// A --width or --height: a positive length with its unit.
std::optional<double> length_option(const std::string& option, const std::string& text) {
  if (text.empty()) return std::nullopt;
  const auto v = app::parse_length(text);
  if (!v || *v > 100 * 72)
    throw app::SceneError(option + " " + text + ": expected " + app::length_units() + ", at most 100in");
  return v;
}

// A --xlim or --ylim: "A:B", that the figure can take.
app::AxisLimits limits_option(const std::string& option, const std::string& text, const std::string& figure) {
  if (text.empty()) return {};
  const auto l = app::parse_limits(text);
  if (!l) throw app::SceneError(option + " " + text + ": expected " + app::limits_form());
  const std::string refused = app::limits_refused(figure, option == "--ylim", *l);
  if (!refused.empty()) throw app::SceneError(option + " " + text + ": " + refused);
  return *l;
}

app::FigureStyle figure_style(const PlotArgs& a, bool animated) {
  app::FigureStyle s;
  s.preset = animated ? app::FigurePreset::Slide : app::FigurePreset::Page;
  if (!a.style.empty()) s.preset = app::figure_preset_names().value(a.style);
  s.width = length_option("--width", a.width);
  s.height = length_option("--height", a.height);
  s.font = a.font;
  if (a.dpi && a.format != "png" && a.format != "mp4")
    throw app::SceneError("--dpi applies to --format png and mp4 only, not to " + a.format);
  s.dpi = a.dpi;
  s.title = !a.no_title;
  s.letters = !a.no_letters;
  s.xlim = limits_option("--xlim", a.xlim, a.figure);
  s.ylim = limits_option("--ylim", a.ylim, a.figure);
  return s;
}

// A PNG or a movie frame is drawn on one cairo image: at most 32767 pixels a side.
void check_raster_size(const PlotArgs& a, int width, int height) {
  constexpr int kMost = 32767;
  if (a.format == "pdf" || a.format == "svg" || a.format == "csv" || (width <= kMost && height <= kMost)) return;
  throw app::SceneError("--width " + (a.width.empty() ? "(the style's)" : a.width) + " at --dpi " +
                        (a.dpi ? app::fmt("%g", *a.dpi) : "(the style's)") + ": " + std::to_string(width) + " x " +
                        std::to_string(height) + " pixels, over the 32767 a side an image can have: lower --dpi, "
                        "--width or --height, or use --format pdf or svg");
}

bool is_animated(const std::string& figure) {
  const auto& names = app::animated_figure_names();
  return std::find(names.begin(), names.end(), figure) != names.end();
}

// The folder the figure goes to (default: the first file's), made.
fs::path out_dir(const PlotArgs& a) {
  const fs::path dir = a.out_dir.empty() ? fs::path(a.files[0]).parent_path() : fs::path(a.out_dir);
  if (!dir.empty()) fs::create_directories(dir);
  return dir;
}

// The phase animation, its cycle repeated --cycles times, to stem.mp4.
void plot_animation(const PlotArgs& a, const std::vector<app::RunData>& runs, const std::string& stem) {
  if (runs.size() != 1) throw std::runtime_error("figure " + a.figure + " takes 1 data file, got " + std::to_string(runs.size()));
  const auto frames = app::make_animation(a.figure, runs[0], figure_style(a, true));
  const int w = frames[0].pixel_width(), h = frames[0].pixel_height();
  check_raster_size(a, w, h);
  if (w % 2 || h % 2)
    throw app::SceneError("--format mp4: the frames are " + std::to_string(w) + " x " + std::to_string(h) +
                          " pixels; H.264 needs an even width and height (change --width, --height or --dpi)");
  io::OutputFile file(out_dir(a) / (stem + ".mp4"), a.force);
  render::VideoEncoder video(file.temp_path().string(), {w, h, a.fps, 20, "veryfast"});
  for (int c = 0; c < a.cycles; ++c)
    for (const auto& f : frames) video.add(render::rasterize(f));
  video.finish();
  file.commit();
  std::printf("%s\n", file.final_path().string().c_str());
}

// The figure names, still and animated.
std::vector<std::string> all_figures() {
  std::vector<std::string> all = app::figure_names();
  for (const auto& n : app::animated_figure_names()) all.push_back(n);
  return all;
}

// A figure name not in the list is refused as a scene key is: the nearest name, and exit 2.
void check_figure(const std::string& figure) {
  const std::vector<std::string> all = all_figures();
  if (std::find(all.begin(), all.end(), figure) != all.end()) return;
  const auto hint = app::nearest(figure, all);
  throw app::SceneError("--figure " + figure + ": no such figure" + (hint ? " (did you mean " + *hint + "?)" : "") +
                        "; the figures: " + app::join(all, ", "));
}

// The figure of a.files to stem.<format> in out_dir(a).
void draw(const PlotArgs& a, const std::string& stem) {
  std::vector<app::RunData> runs;
  for (const auto& f : a.files) runs.push_back(app::read_run_data(f));
  const bool animated = is_animated(a.figure);
  if (animated != (a.format == "mp4"))
    throw std::runtime_error(animated ? "figure " + a.figure + " is a movie: use --format mp4"
                                      : "--format mp4 is for the phase animations (" +
                                            app::join(app::animated_figure_names(), ", ") + ")");
  if (animated) return plot_animation(a, runs, stem);
  const render::Figure fig = app::make_figure(a.figure, runs, figure_style(a, false));  // refuses unfit inputs first
  app::warn_if_empty(fig, a.figure);
  check_raster_size(a, fig.pixel_width(), fig.pixel_height());
  for (const std::string& format : a.data ? std::vector<std::string>{a.format, "csv"} : std::vector<std::string>{a.format}) {
    io::OutputFile file(out_dir(a) / (stem + "." + format), a.force);
    render::save_figure(fig, file.temp_path().string(), format);
    file.commit();
    std::printf("%s\n", file.final_path().string().c_str());
  }
}

// A figure of one run given several files: one for each, <file's stem>-<figure>, beside its file
// (or in --out). Two that would write one file, or one that exists without --force, are refused
// before any is drawn.
void draw_each(const PlotArgs& a) {
  std::map<fs::path, std::string> target;
  std::vector<std::pair<PlotArgs, std::string>> each;  // one file's arguments, and its figure's stem
  for (const auto& f : a.files) {
    PlotArgs one = a;
    one.files = {f};
    const std::string stem = fs::path(f).stem().string() + "-" + a.figure;
    const fs::path dir = one.out_dir.empty() ? fs::path(f).parent_path() : fs::path(one.out_dir);
    const fs::path to = dir / (stem + "." + a.format);
    if (target.count(to))
      throw app::SceneError(target[to] + " and " + f + " would both write " + to.string() +
                            ": give them other names, or plot them apart with --out");
    if (!a.force && fs::exists(to)) throw std::runtime_error(to.string() + " exists; use --force to overwrite it");
    target[to] = f;
    each.emplace_back(one, stem);
  }
  for (const auto& [one, stem] : each) draw(one, stem);
}

int plot(const PlotArgs& a) {
  check_figure(a.figure);
  figure_style(a, is_animated(a.figure));  // its options refused before any file is read
  if (a.data && (a.format == "csv" || a.format == "mp4"))
    throw app::SceneError("--data writes a still figure's numbers beside it: with --format " + a.format +
                          (a.format == "csv" ? ", the figure is its numbers already" : ", there is no still figure"));
  for (const auto& f : a.files) check_data_input(f);
  check_out_folder("--out", a.out_dir);
  if (app::figure_inputs(a.figure) == 1 && a.files.size() > 1) draw_each(a);
  else draw(a, a.figure);
  return 0;
}

}  // namespace

Command add_plot(CLI::App& root) {
  auto a = std::make_shared<PlotArgs>();
  CLI::App* c = root.add_subcommand("plot", "draw a figure from data files, without simulating");
  c->add_option("files", a->files, "data files (.h5); several for a figure of one run: one figure each")->required();
  c->add_option("--figure", a->figure, "figure: " + app::join(all_figures(), ", "))->required();
  c->add_option("--format", a->format, "png, pdf, svg; csv: the plotted numbers, for another tool; mp4 for the phase animations")
      ->check(CLI::IsMember({"png", "pdf", "svg", "csv", "mp4"}));
  c->add_option("--cycles", a->cycles, "mp4: drive cycles shown")->check(CLI::Range(1, 1000));
  c->add_option("--fps", a->fps, "mp4: frames per second")->check(CLI::Range(1, 120));
  c->add_option("--out", a->out_dir, "output folder (default: the first file's)");
  c->add_flag("--force", a->force, "overwrite an existing figure");
  c->add_option("--style", a->style, "size and type for: column (3.4 in, 8 pt), page (7 in, 10 pt; the default), "
                                     "slide (10 in x 5.6 in, 16 pt; the default of the movies)")
      ->check(CLI::IsMember(app::figure_preset_names().names()));
  c->add_option("--width", a->width, "the figure's width, e.g. 3.4in, 8.6cm, 86mm, 245pt (default: the style's)");
  c->add_option("--height", a->height, "the figure's height (default: from the style's aspect)");
  c->add_option("--font-size", a->font, "text size in points (default: the style's)")->check(between(4, 72));
  c->add_option("--dpi", a->dpi, "png, mp4: pixels per inch (default: 300 for a column, 200 for a page, 192 for a slide)")->check(between(30, 1200));
  c->add_option("--xlim", a->xlim, "every panel's x range, A:B (A: or :B leaves an end to the data)");
  c->add_option("--ylim", a->ylim, "every panel's y range, A:B (> 0 on a log axis; not for fig6, profiles, rotation)");
  c->add_flag("--no-title", a->no_title, "no titles over the panels (for a caption instead)");
  c->add_flag("--no-letters", a->no_letters, "no (a), (b), ... on the panels of a figure of several");
  c->add_flag("--data", a->data, "also write the plotted numbers beside the figure, as <name>.csv (a row per point)");
  return {c, [a] { return plot(*a); }};
}

}  // namespace cli
