#include "app/products/thumbs.h"

#include "app/control/warmup.h"

#include "app/scene/text.h"

#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <optional>

#include "io/data_file.h"
#include "io/output_file.h"
#include "app/products/picture.h"
#include "app/products/thumb_sheet.h"
#include "app/scene/drive_reader.h"
#include "app/scene/kernel_setup.h"
#include "app/scene/param_reader.h"
#include "app/scene/scene.h"
#include "render/renderer.h"
#include "io/hdf5.h"
#include "sim/drive.h"
#include "vibrobox/version.h"

namespace app {
namespace {


// "ST Sym, N = 1200, e = 0.8"; for several cells, each cell's drive.
std::string cells_caption(const Scene& scene) {
  const CellScene& c = scene.cells[0];
  if (scene.cells.size() == 1)
    return paper_drive_name(c.drive) + ", N = " + std::to_string(c.gas.n) + ", e = " + fmt("%g", c.gas.e);
  std::string out = std::to_string(scene.cells.size()) + " cells:";
  for (size_t i = 0; i < scene.cells.size(); ++i) {
    const CellScene& ci = scene.cells[i];  // its label where it has one, else its drive
    out += (i ? ", " : " ") + (ci.label.empty() ? paper_drive_name(ci.drive) : ci.label);
  }
  return out;
}

// The same from a data file's /parameters.
std::string data_caption(hid_t params) {
  sim::DriveParams d;
  d.law = sim::law_from_name(h5::read_string_attribute(params, "drive.law"));
  if (h5::has_attribute(params, "drive.asymmetry")) d.asymmetry = h5::read_double_attribute(params, "drive.asymmetry");
  const int n = static_cast<int>(h5::read_double_attribute(params, "gas.N"));
  return paper_drive_name(d) + ", N = " + std::to_string(n) + ", e = " + fmt("%g", h5::read_double_attribute(params, "gas.e"));
}

ImageSpec thumb_look(const ThumbOptions& o) {
  ImageSpec look;
  look.width = o.width, look.height = o.height;
  look.camera.preset = o.camera;  // auto: as images are framed, lying in a wide thumbnail
  look.labels = look.legend = look.overlay = false;
  return look;
}

// A phase as the captions say it: two decimals, 0.999... said 0.00.
std::string phase_text(double phase, const char* format = "%.2f") {
  const std::string s = fmt(format, phase);
  return std::stod(s) >= 1.0 ? fmt(format, 0.0) : s;
}

// What a thumbnail shows, for its caption, its log line and its PNG's text.
struct Drawn {
  std::string moment;  // the caption's second line
  std::string log;     // said after the file written
};

bool is_scene(const std::string& input) { return std::filesystem::path(input).extension() == ".toml"; }

// A scene: warm up every cell, run to the next asked phase (perigee unless asked), draw.
render::Image scene_thumb(const Scene& scene, render::Renderer& renderer, const ThumbOptions& o,
                          render::TextChunks& text, std::vector<std::string>& caption, Drawn& drawn) {
  std::vector<sim::Kernel> kernels;
  std::vector<sim::Kernel*> ptrs;
  kernels.reserve(scene.cells.size());
  double t0 = 0;
  uint64_t warmed = 0;
  for (const CellScene& c : scene.cells) {
    kernels.push_back(make_kernel(c));
    warm_up_kernel(kernels.back(), c, [] { return false; }, [](uint64_t) {});
    warmed += kernels.back().collisions();
    t0 = std::max(t0, kernels.back().time());
  }
  const Moment asked = o.phase.value_or(Moment::Perigee);
  const sim::WallLaw& law = kernels[0].law();
  const double phase = asked == Moment::Apogee ? law.apogee_phase() : 0.0;
  double t = (std::floor(t0 / law.period()) + phase) * law.period();
  if (t < t0) t += law.period();
  std::vector<sim::Frame> frames;
  for (auto& k : kernels) {
    k.run({UINT64_MAX, t - k.time()});
    ptrs.push_back(&k);
  }
  for (auto& k : kernels) frames.push_back(k.frame());
  // The moment shown, as the images of a run say it (cell 1's).
  text.push_back({"time", fmt("%.17g", frames[0].time)});
  text.push_back({"phase", fmt("%.17g", frames[0].phase)});
  caption.push_back(cells_caption(scene));
  const bool phased = sim::moves(scene.cells[0].drive.law);
  const std::string when = phased ? moment_names().name(asked) + ", phase " + phase_text(frames[0].phase)
                                  : sim::law_name(scene.cells[0].drive.law) + " walls, no phase";
  drawn.moment = when + ", t = " + fmt("%.4g", frames[0].time) + (warmed == 0 ? " (no warm-up)" : "");
  drawn.log = (phased ? moment_names().name(asked) + ", phase " + phase_text(frames[0].phase, "%.3f")
                      : sim::law_name(scene.cells[0].drive.law) + " walls (no drive phase)") +
              ", t = " + fmt("%.6g", frames[0].time) + ", after " + std::to_string(warmed) + " warm-up collisions" +
              (warmed == 0 ? " (none: the gas as it starts; --set run.warmup=N settles it first)" : "");
  caption.push_back(drawn.moment);
  ImageSpec look = thumb_look(o);
  // Rough balls carry their marking, as in the scene's own pictures.
  for (const auto& c : scene.cells)
    if (c.gas.rough.any()) look.marking = true;
  return renderer.render(picture_of(scene, look, ptrs, frames, phased ? moment_names().name(asked) : ""));
}

}  // namespace

double phase_distance(double a, double b) {
  const double d = std::fmod(std::fabs(a - b), 1.0);
  return std::min(d, 1.0 - d);
}

SnapshotPick pick_snapshot(const std::vector<double>& phases, double phase) {
  SnapshotPick p;
  for (size_t i = 0; i < phases.size(); ++i) {
    if (!std::isfinite(phases[i])) continue;
    const double d = phase_distance(phases[i], phase);
    if (!p.nearest || d < p.distance) p.nearest = i, p.distance = d;
  }
  if (!p.nearest || p.distance > kSnapshotTolerance) return p;
  for (size_t i = phases.size(); i-- > 0;)
    if (std::isfinite(phases[i]) && phase_distance(phases[i], phase) <= p.distance + kSnapshotBand) {
      p.index = i;
      break;
    }
  return p;
}

namespace {

// The phase a data file's law calls apogee (the saw-tooth's α, else 1/2), from its /parameters.
double data_apogee_phase(hid_t params, double lz) {
  sim::DriveParams d;
  d.law = sim::law_from_name(h5::read_string_attribute(params, "drive.law"));
  d.amplitude = h5::read_double_attribute(params, "drive.amplitude");
  d.period = h5::read_double_attribute(params, "drive.period");
  if (h5::has_attribute(params, "drive.asymmetry")) d.asymmetry = h5::read_double_attribute(params, "drive.asymmetry");
  return sim::make_wall_law(d, lz)->apogee_phase();
}

// Which snapshot of a data file a thumbnail draws: the last, or with --phase the one nearest
// that phase (thrown when none is within kSnapshotTolerance); `moment` and `said` for the
// caption and the log.
struct SnapshotChoice {
  size_t index = 0;
  std::string moment = "last snapshot", said;
};
SnapshotChoice choose_snapshot(hid_t file, hid_t params, sim::Law law, size_t count, const ThumbOptions& o) {
  SnapshotChoice out;
  out.index = count - 1;
  if (o.phase && !sim::moves(law)) {
    out.moment = "last snapshot, no phase";
    out.said = "last snapshot (--phase " + moment_names().name(*o.phase) + ": " + sim::law_name(law) +
               " walls have no drive phase)";
  } else if (o.phase) {
    const auto box = h5::read_record(file, "/particles/all/box/edges/value", -1, nullptr);
    if (box.size() != 3) throw std::runtime_error("box edges malformed");
    const double target = *o.phase == Moment::Apogee ? data_apogee_phase(params, box[2]) : 0.0;
    const std::string asked = moment_names().name(*o.phase);
    const std::vector<double> phases = h5::read_doubles(file, "/observables/drive_phase/value", nullptr);
    if (phases.size() != count)
      throw std::runtime_error("/observables/drive_phase has " + std::to_string(phases.size()) + " values for " +
                               std::to_string(count) + " snapshots");
    const SnapshotPick pick = pick_snapshot(phases, target);
    if (!pick.nearest) throw std::runtime_error("--phase " + asked + ": no snapshot has a finite drive phase");
    if (!pick.index) {
      const auto t = h5::read_record(file, "/particles/all/position/time", static_cast<long>(*pick.nearest), nullptr);
      throw std::runtime_error(
          "--phase " + asked + ": no snapshot within " + fmt("%g", kSnapshotTolerance) + " of a period of " + asked +
          " (phase " + phase_text(target, "%.3g") + "); the nearest is snapshot " + std::to_string(*pick.nearest + 1) +
          " of " + std::to_string(count) + ", at phase " + phase_text(phases[*pick.nearest], "%.3f") + " (t = " +
          fmt("%.6g", t.empty() ? NAN : t[0]) +
          "): leave --phase out to draw the last snapshot, or run the scene again with snapshots at more phases "
          "of the drive (a smaller run.snapshot_every, or run.sampling = \"time\" with its default snapshot_dt)");
    }
    out.index = *pick.index;
    out.moment = asked;
  }
  return out;
}

// One stored snapshot's balls: positions (finite), velocities, and a rough gas's orientations.
struct StoredBalls {
  std::vector<sim::Vec3> positions, velocities;
  std::vector<Eigen::Quaterniond> orientations;
};
StoredBalls read_balls(hid_t file, long at) {
  std::vector<hsize_t> shape;
  const auto r = h5::read_record(file, "/particles/all/position/value", at, &shape);
  if (shape.size() != 2 || shape[1] != 3) throw std::runtime_error("positions are not [N][3]");
  const auto v = h5::read_record(file, "/particles/all/velocity/value", at, &shape);
  if (v.size() != r.size()) throw std::runtime_error("velocities do not match positions");
  for (double x : r)
    if (!std::isfinite(x)) throw std::runtime_error("positions hold NaN or infinite values");
  StoredBalls b;
  for (size_t i = 0; i < r.size() / 3; ++i) {
    b.positions.emplace_back(r[3 * i], r[3 * i + 1], r[3 * i + 2]);
    b.velocities.emplace_back(v[3 * i], v[3 * i + 1], v[3 * i + 2]);
  }
  // A rough gas's file: the orientations too (w x y z), for the marking.
  if (h5::exists(file, "particles/all/orientation")) {
    const auto q = h5::read_record(file, "/particles/all/orientation/value", at, &shape);
    if (shape.size() != 2 || shape[1] != 4 || q.size() / 4 != b.positions.size())
      throw std::runtime_error("orientations are not [N][4]");
    for (size_t i = 0; i < b.positions.size(); ++i) b.orientations.push_back(stored_orientation(&q[4 * i], "an orientation"));
  }
  return b;
}

// A data file: one snapshot (the last, or the one nearest the asked phase), drawn where the cell
// was then.
render::Image data_thumb(const std::string& path, render::Renderer& renderer, const ThumbOptions& o,
                         render::TextChunks& text, std::vector<std::string>& caption, Drawn& drawn) {
  h5::Handle f = io::open_data_file(path);
  if (!h5::exists(f.id(), "particles/all/position"))
    throw std::runtime_error("no trajectory in this file (its scene had data.trajectory = false): nothing to draw; "
                             "thumbnail the scene instead, or run it with data.trajectory = true");
  const h5::RecordReader snapshots(f.id(), "/particles/all/position/value");
  const size_t count = snapshots.size();
  if (count == 0) throw std::runtime_error("no snapshot stored");
  h5::Handle params = h5::open_group(f.id(), "parameters");
  const sim::Law law = sim::law_from_name(h5::read_string_attribute(params.id(), "drive.law"));
  const SnapshotChoice choice = choose_snapshot(f.id(), params.id(), law, count, o);
  const size_t index = choice.index;
  const std::string& moment = choice.moment;
  const std::string& said = choice.said;
  const long at = static_cast<long>(index);
  const StoredBalls b = read_balls(f.id(), at);
  const auto offset = h5::read_record(f.id(), "/observables/wall_offset/value", at, nullptr);
  const auto edges = h5::read_record(f.id(), "/particles/all/box/edges/value", at, nullptr);
  if (offset.size() != 1 || edges.size() != 3) throw std::runtime_error("wall offset or box edges malformed");
  caption.push_back(data_caption(params.id()));
  const auto times = h5::read_record(f.id(), "/particles/all/position/time", at, nullptr);
  const auto phases = h5::read_record(f.id(), "/observables/drive_phase/value", at, nullptr);
  const double time = times.empty() ? NAN : times[0], phase = phases.size() == 1 ? phases[0] : NAN;
  const bool phased = sim::moves(law) && std::isfinite(phase);
  drawn.moment = moment + (phased ? ", phase " + phase_text(phase) : "") + ", t = " + fmt("%.4g", time);
  drawn.log = (said.empty() ? moment : said) + (phased ? ", phase " + phase_text(phase, "%.3f") : "") + ", t = " + fmt("%.6g", time) +
              " (snapshot " + std::to_string(index + 1) + " of " + std::to_string(count) + ")";
  caption.push_back(drawn.moment);
  text.push_back({"time", fmt("%.17g", time)});
  text.push_back({"phase", fmt("%.17g", phase)});
  text.push_back({"snapshot", std::to_string(index)});  // 0-based, along the file's first axis
  double reach = 0.0;
  if (sim::moves(law)) reach = h5::read_double_attribute(params.id(), "drive.amplitude");
  const ImageSpec look = thumb_look(o);
  render::Picture p;
  p.width = look.width, p.height = look.height;
  p.camera = look.camera;
  p.style.labels = p.style.legend = false;
  render::CellView c;
  c.box = Eigen::Vector3d(edges[0], edges[1], edges[2]);
  c.wall_offset = offset[0];
  c.reach = reach;
  c.positions = b.positions;
  c.velocities = b.velocities;
  c.orientations = b.orientations;
  p.cells.push_back(c);
  return renderer.render(p);
}

// Every scene input read with the overrides, before anything is drawn. A scene broken without
// them stays a broken input (reported and skipped when its turn comes); one that reads well
// without them but not with them refuses the whole command, as `run` would, naming the --set.
std::vector<std::optional<Scene>> read_scenes(const std::vector<std::string>& inputs, const ThumbOptions& o) {
  std::vector<std::optional<Scene>> scenes(inputs.size());
  size_t data_files = 0;
  for (size_t i = 0; i < inputs.size(); ++i) {
    if (!is_scene(inputs[i])) {
      ++data_files;
      continue;
    }
    if (o.overrides.empty()) {
      try {
        scenes[i] = load_scene(inputs[i]);
      } catch (const std::exception&) {
        // read again in its turn, for its message
      }
      continue;
    }
    try {
      load_scene(inputs[i]);
    } catch (const std::exception&) {
      continue;
    }
    try {
      scenes[i] = load_scene(inputs[i], o.overrides);
    } catch (const SceneError& e) {
      const std::string what = e.what();
      throw SceneError(what.rfind(inputs[i], 0) == 0 ? what : inputs[i] + ": " + what);
    }
  }
  if (!o.overrides.empty() && data_files == inputs.size())
    throw SceneError("--set " + o.overrides[0] + ": --set applies to scenes (.toml), and every input is a data file "
                     "(already simulated: its stored snapshots are drawn as they are)");
  if (!o.overrides.empty() && data_files > 0 && !o.quiet)
    std::fprintf(stderr, "vibrobox thumbs: --set applies to the scenes only; the %zu data file%s drawn as stored\n",
                 data_files, data_files == 1 ? " is" : "s are");
  return scenes;
}

}  // namespace

int make_thumbnails(const std::vector<std::string>& inputs, const ThumbOptions& o) {
  const std::vector<std::optional<Scene>> scenes = read_scenes(inputs, o);
  std::filesystem::create_directories(o.out_dir);
  auto context = render::make_context(o.backend, o.device);
  render::Renderer renderer(*context);
  if (!o.quiet) render::log_context(*context);
  const std::vector<std::string> names = thumb_names(inputs);
  std::vector<Thumb> done;
  const auto start = std::chrono::steady_clock::now();
  for (size_t i = 0; i < inputs.size(); ++i) {
    const std::string& input = inputs[i];
    try {
      Thumb t{input, o.out_dir / names[i], {input}, {}};
      io::OutputFile file(t.file, o.force);
      render::TextChunks text = {{"Software", vibrobox::kSoftware}, {"source", input}};
      Drawn drawn;
      if (is_scene(input)) {
        const Scene scene = scenes[i] ? *scenes[i] : load_scene(input, o.overrides);
        t.image = scene_thumb(scene, renderer, o, text, t.caption, drawn);
      } else {
        t.image = data_thumb(input, renderer, o, text, t.caption, drawn);
      }
      render::write_png(file.temp_path().string(), t.image, text, 1);
      file.commit();
      if (!o.quiet) std::fprintf(stderr, "vibrobox thumbs: wrote %s: %s\n", t.file.c_str(), drawn.log.c_str());
      done.push_back(std::move(t));
    } catch (const std::exception& e) {
      const std::string what = e.what();
      std::fprintf(stderr, "vibrobox thumbs: %s (skipped)\n",
                   (what.rfind(input, 0) == 0 ? what : input + ": " + what).c_str());
    }
  }
  const size_t failed = inputs.size() - done.size();
  if (!o.sheet.empty() && !done.empty()) {
    write_sheet(done, o.sheet, o.force);
    if (!o.quiet) std::fprintf(stderr, "vibrobox thumbs: contact sheet %s (and .html)\n", o.sheet.c_str());
  }
  if (!o.quiet) {
    const double s = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
    std::fprintf(stderr, "vibrobox thumbs: %zu of %zu written to %s in %.2f s\n", done.size(), inputs.size(),
                 o.out_dir.c_str(), s);
  }
  return failed ? 1 : 0;
}

}  // namespace app
