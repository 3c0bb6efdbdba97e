#include "app/products/stored_render.h"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <limits>
#include <stdexcept>

#include "app/control/progress.h"
#include "app/control/stop_signal.h"
#include "app/products/movies.h"
#include "app/products/stored_run.h"
#include "app/products/thumbs.h"
#include "app/scene/param_reader.h"
#include "app/scene/text.h"
#include "io/output_file.h"
#include "render/renderer.h"
#include "render/video.h"
#include "vibrobox/version.h"

namespace app {
namespace {

namespace fs = std::filesystem;

// --from / --to on every movie (the scene's, or the one added): a time or drive periods of the
// first cell's drive; --to ends a movie instead of its duration.
void set_range(const RenderRequest& r, Scene& scene) {
  const double period = scene.cells.at(0).drive.period;
  auto instant = [&](const char* option, const std::string& text) {
    const auto t = parse_instant(text, period);
    if (!t) throw SceneError(std::string(option) + " " + text + ": expected a simulated time >= 0 (12.5) or drive periods (10T)");
    return *t;
  };
  const std::optional<double> from = r.from ? std::optional(instant("--from", *r.from)) : std::nullopt;
  const std::optional<double> to = r.to ? std::optional(instant("--to", *r.to)) : std::nullopt;
  for (MovieSpec& m : scene.movies) {
    if (from) m.from = from;
    if (to) m.to = to;
    if (m.from && m.to && !(*m.to > *m.from))
      throw SceneError("--to " + *r.to + ": movie " + m.name + " starts at from = " + fmt("%g", *m.from) + ", after it");
  }
}

bool overridden(const std::vector<std::string>& overrides, const std::string& key) {
  return std::any_of(overrides.begin(), overrides.end(), [&](const std::string& o) { return o.rfind(key + "=", 0) == 0; });
}

// The times of a movie of one frame per stored snapshot (--snapshots, or a movie the scene did not
// have): every snapshot of the first file from the movie's from to its to (its duration's frames
// at most where the command line set one).
std::vector<double> snapshot_frames(const MovieSpec& m, size_t k, const std::vector<double>& times,
                                    const std::vector<std::string>& overrides) {
  const double tol = 1e-6 * stored_spacing(times);
  const int64_t most = overridden(overrides, "movie." + std::to_string(k + 1) + ".duration")
                           ? m.frame_count() : std::numeric_limits<int64_t>::max();
  std::vector<double> out;
  for (double t : times)
    if ((!m.from || t >= *m.from - tol) && (!m.to || t <= *m.to + tol) && static_cast<int64_t>(out.size()) < most)
      out.push_back(t);
  if (most != std::numeric_limits<int64_t>::max() && static_cast<int64_t>(out.size()) < most)
    throw std::runtime_error("movie " + m.name + " of one frame per snapshot asks " + std::to_string(most) +
                             " frames (duration x fps), and the file holds " + std::to_string(out.size()) +
                             " in its range: movie." + std::to_string(k + 1) + ".duration = " +
                             fmt("%.6g", out.size() / double(m.fps)) + " at most, a --to instead, or a longer run");
  return out;
}

// Why the asked frames and the stored snapshots do not meet, with the keys that make them.
[[noreturn]] void no_snapshot(const std::string& file, const MovieSpec& m, size_t k, const std::vector<double>& asked,
                              const std::vector<double>& stored, size_t first_missing) {
  const std::string key = "movie." + std::to_string(k + 1) + ".";
  const double t = asked[first_missing], dt = asked.size() > 1 ? asked[1] - asked[0] : 0.0;
  const std::string holds = file + " holds " + std::to_string(stored.size()) + " snapshots from t = " +
                            fmt("%.6g", stored.front()) + " to " + fmt("%.6g", stored.back()) + ", one every " +
                            fmt("%.6g", stored_spacing(stored));
  if (t > stored.back())
    throw std::runtime_error(holds + "; movie " + m.name + " asks " + std::to_string(asked.size()) +
                             " frames, to t = " + fmt("%.6g", asked.back()) + ": it has " +
                             std::to_string(first_missing) + " (" + key + "duration = " +
                             fmt("%.6g", first_missing / double(m.fps)) + " or --to " + fmt("%.6g", stored.back()) +
                             "), or run the scene longer");
  if (t < stored.front())
    throw std::runtime_error(holds + "; movie " + m.name + " starts at t = " + fmt("%.6g", t) +
                             ", before the first: a later --from (or " + key + "from)");
  const auto after = std::lower_bound(stored.begin(), stored.end(), t);
  const double spacing = stored_spacing(stored);
  throw std::runtime_error(holds + "; movie " + m.name + " asks one at t = " + fmt("%.6g", t) + " (one every " +
                           fmt("%.6g", dt) + "), between the snapshots at " + fmt("%.6g", *(after - 1)) + " and " +
                           fmt("%.6g", *after) + ": frames are drawn only where a snapshot is; --snapshots draws one frame per snapshot, or start at one (--from " +
                           fmt("%.6g", *(after - 1)) + ") with " + key + "time_per_second a multiple of fps x " +
                           fmt("%.6g", spacing) + " = " + fmt("%.6g", m.fps * spacing) +
                           ", or run the scene again with run.sampling = \"time\" and run.snapshot_dt = " + fmt("%.6g", dt));
}

// For each frame of movie k (at its frame times, or at the snapshots), each cell's snapshot index.
std::vector<std::vector<size_t>> movie_frames(StoredRun& run, const MovieSpec& m, size_t k, bool by_snapshot,
                                              const std::vector<std::string>& overrides) {
  const std::vector<double> asked = by_snapshot ? snapshot_frames(m, k, run.times(), overrides)
                                                : frame_times(m, *run.laws()[0], run.times().front());
  if (asked.empty()) throw std::runtime_error("movie " + m.name + ": no frame between its from and its to");
  const double step = asked.size() > 1 ? asked[1] - asked[0] : run.laws()[0]->period();
  std::vector<std::vector<size_t>> frames(asked.size());
  for (size_t c = 0; c < run.cells(); ++c) {
    const auto& stored = run.reader(c).times();
    const auto match = match_times(stored, asked, 1e-6 * step);
    for (size_t j = 0; j < asked.size(); ++j) {
      if (!match[j]) no_snapshot(run.files()[c], m, k, asked, stored, j);
      frames[j].push_back(*match[j]);
    }
  }
  return frames;
}

// The moment drawn, per cell, as an image's PNG says it.
render::TextChunks moment_chunks(const Scene& scene, const std::vector<CellState>& cells) {
  render::TextChunks chunks = {{"Software", vibrobox::kSoftware}, {"scene", scene.resolved_toml()}};
  std::string times, phases, offsets;
  for (const CellState& c : cells) {
    const std::string sep = times.empty() ? "" : ",";
    times += sep + fmt("%.17g", c.time), phases += sep + fmt("%.17g", c.phase), offsets += sep + fmt("%.17g", c.offset);
  }
  chunks.insert(chunks.end(), {{"time", times}, {"phase", phases}, {"wall_offset", offsets}});
  return chunks;
}

void write_picture(StoredRun& run, render::Renderer& renderer, const ImageSpec& look, const std::vector<size_t>& at,
                   const std::string& moment, const fs::path& path, const RenderRequest& r) {
  const std::vector<CellState> cells = run.states(at);
  io::OutputFile file(path, r.force);
  render::write_png(file.temp_path().string(), renderer.render(picture_of(run.scene(), look, run.laws(), cells, moment)),
                    moment_chunks(run.scene(), cells));
  file.commit();
  if (!r.quiet) std::fprintf(stderr, "vibrobox: wrote %s (t = %.6g)\n", path.string().c_str(), cells[0].time);
}

// Returns false when stopped by a signal (the movie's temporary file removed).
bool write_movie(StoredRun& run, render::Renderer& renderer, const MovieSpec& m, size_t k, const RenderRequest& r) {
  const auto frames = movie_frames(run, m, k, r.snapshots || run.added(), r.overrides);
  if (r.preview) {
    if (*r.preview < 1 || *r.preview > static_cast<int64_t>(frames.size()))
      throw SceneError("--preview " + std::to_string(*r.preview) + ": movie " + m.name + " has " +
                       std::to_string(frames.size()) + " frames (1 to " + std::to_string(frames.size()) + ")");
    write_picture(run, renderer, m.look, frames[*r.preview - 1], "", r.out_dir / (m.name + "-frame" + std::to_string(*r.preview) + ".png"), r);
    return true;
  }
  io::OutputFile file(r.out_dir / (m.name + ".mp4"), r.force);
  render::VideoEncoder video(file.temp_path().string(), {m.look.width, m.look.height, m.fps, m.crf, m.preset});
  Progress progress("movie", static_cast<double>(frames.size()), r.quiet);
  for (size_t j = 0; j < frames.size(); ++j) {
    if (StopSignalGuard::stopped()) return false;
    video.add(renderer.render(picture_of(run.scene(), m.look, run.laws(), run.states(frames[j]), "")));
    progress.update(static_cast<double>(j + 1));
  }
  video.finish();
  progress.finish();
  file.commit();
  if (!r.quiet)
    std::fprintf(stderr, "vibrobox: wrote %s (%zu frame%s, t = %.6g to %.6g)\n", file.final_path().string().c_str(),
                 frames.size(), frames.size() == 1 ? "" : "s", run.times()[frames.front()[0]], run.times()[frames.back()[0]]);
  return true;
}

// The snapshot an image's phase draws: the first (after = "warmup") or last (after = "run") whose
// drive phase is within kSnapshotTolerance of a period of it.
size_t phase_snapshot(StoredRun& run, size_t cell, const ImageSpec& im, double phase, const std::string& moment) {
  const std::vector<double> phases = run.reader(cell).phases();
  std::optional<size_t> pick;
  for (size_t i = 0; i < phases.size(); ++i)
    if (phase_distance(phases[i], phase) <= kSnapshotTolerance && (!pick || im.after_run)) pick = i;
  if (!pick)
    throw std::runtime_error(run.files()[cell] + ": no snapshot within " + fmt("%g", kSnapshotTolerance) +
                             " of a period of " + moment + " (phase " + fmt("%.3g", phase) + ") for image " + im.name +
                             ": draw it at a time the file holds (image.K.times), or run the scene again with snapshots "
                             "at more phases of the drive (run.sampling = \"time\", a smaller run.snapshot_dt)");
  return *pick;
}

// An image's moments: at a phase, each cell's own snapshot nearest it (cells simulated apart
// sample apart); at a time, every cell's snapshot at that time.
void write_images(StoredRun& run, render::Renderer& renderer, const RenderRequest& r) {
  for (const ImageSpec& im : run.scene().images) {
    std::vector<std::pair<std::string, std::vector<size_t>>> moments;
    for (const Moment p : im.phases) {
      const std::string name = moment_names().name(p);
      std::vector<size_t> at;
      for (size_t c = 0; c < run.cells(); ++c)
        at.push_back(phase_snapshot(run, c, im, p == Moment::Perigee ? 0.0 : run.laws()[c]->apogee_phase(), name));
      moments.emplace_back(name, at);
    }
    for (double t : im.times) {
      std::vector<size_t> at;
      for (size_t c = 0; c < run.cells(); ++c) {
        const auto& stored = run.reader(c).times();
        const auto m = match_times(stored, {t}, 1e-6 * std::max(stored_spacing(stored), 1e-300));
        if (!m[0])
          throw std::runtime_error(run.files()[c] + ": no snapshot at t = " + fmt("%.6g", t) + " for image " + im.name +
                                   " (it holds " + std::to_string(stored.size()) + " from t = " + fmt("%.6g", stored.front()) +
                                   " to " + fmt("%.6g", stored.back()) + ", one every " + fmt("%.6g", stored_spacing(stored)) +
                                   "): a time it holds in image.K.times");
        at.push_back(*m[0]);
      }
      moments.emplace_back("t" + fmt("%g", t), at);
    }
    for (const auto& [moment, at] : moments)
      write_picture(run, renderer, im, at, moment, r.out_dir / (im.name + "-" + moment + ".png"), r);
  }
}

}  // namespace

std::vector<std::optional<size_t>> match_times(const std::vector<double>& stored, const std::vector<double>& asked,
                                               double tol) {
  std::vector<std::optional<size_t>> out;
  for (double t : asked) {
    // The stored times either side of t: the nearer, if within tol.
    const auto it = std::lower_bound(stored.begin(), stored.end(), t);
    std::optional<size_t> best;
    for (auto c : {it, it == stored.begin() ? stored.end() : it - 1})
      if (c != stored.end() && std::abs(*c - t) <= tol && (!best || std::abs(*c - t) < std::abs(stored[*best] - t)))
        best = static_cast<size_t>(c - stored.begin());
    out.push_back(best);
  }
  return out;
}

double stored_spacing(const std::vector<double>& stored) {
  if (stored.size() < 2) return 0.0;
  std::vector<double> steps;
  for (size_t i = 1; i < stored.size(); ++i) steps.push_back(stored[i] - stored[i - 1]);
  std::nth_element(steps.begin(), steps.begin() + steps.size() / 2, steps.end());
  return steps[steps.size() / 2];
}

int render_stored(const RenderRequest& request) {
  RenderRequest r = request;
  if (r.out_dir.empty()) r.out_dir = fs::path(r.files.at(0)).parent_path() / "render";
  if (r.images && (r.from || r.to || r.preview || r.snapshots))
    throw SceneError(std::string(r.from ? "--from" : r.to ? "--to" : r.preview ? "--preview" : "--snapshots") +
                     " applies to movies, not to --image (an image's moments are image.K.times and phases)");
  StoredRun run(r.files, r.overrides, r.images ? "image" : "movie");
  Scene& scene = run.scene();
  if (r.from || r.to) set_range(r, scene);
  fs::create_directories(r.out_dir);
  StopSignalGuard guard;
  auto context = render::make_context(scene.render.backend, scene.render.device);
  render::Renderer renderer(*context);
  if (!r.quiet) render::log_context(*context);
  if (r.images) {
    write_images(run, renderer, r);
    return 0;
  }
  for (size_t k = 0; k < scene.movies.size(); ++k)
    if (!write_movie(run, renderer, scene.movies[k], k, r)) {
      if (!r.quiet) std::fprintf(stderr, "\nvibrobox: stopped; the movie being made is not kept\n");
      return StopSignalGuard::exit_code();
    }
  return 0;
}

}  // namespace app
