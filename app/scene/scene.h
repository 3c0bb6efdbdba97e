// A scene: everything one `vibrobox run` needs, read from TOML, validated and resolved (every
// default filled in). scenes/README.md documents each key with its default and range.
#pragma once

#include <cmath>
#include <cstdint>
#include <optional>
#include <string>
#include <vector>

#include "app/scene/figure_style.h"
#include "app/scene/jitter_reader.h"
#include "app/scene/setting_names.h"
#include "render/camera.h"
#include "sim/drive.h"
#include "io/h5md.h"
#include "sim/kernel.h"

namespace app {

struct RunSettings {
  uint64_t collisions = 0;         // ball-ball collisions after warm-up (0: none, run on time)
  std::optional<double> time;      // simulated time after warm-up, an alternative stop
  uint64_t warmup = 0;             // ball-ball collisions before anything is recorded
  // run.warmup = "auto" (the default of a driven cell): warm up until the transient is over
  // (app/control/warmup.h), at most warmup_cap collisions per ball; `warmup` is then unused.
  bool warmup_auto = false;
  uint64_t warmup_cap = 1000;
  uint64_t snapshot_every = 1;     // collisions between snapshots (sampling = "collisions")
  std::optional<double> snapshot_dt;  // time between snapshots (sampling = "time")
  Sampling sampling = Sampling::Collisions;
  std::optional<double> until_converged;  // stop once the convergence number is below this

  bool operator==(const RunSettings&) const = default;
};

// [stats]: bins, pdf_z, pdf_bins and pdf_vmax are each cell's (by default from its height and its
// drive; a [[cell]] may set its own in its stats table); phase_bins, blocks, frame the scene's.
struct StatsSettings {
  int bins = 59;
  std::vector<double> pdf_z;  // cell-frame positions of the local pdfs
  int pdf_bins = 100;
  double pdf_vmax = 5.0;
  int phase_bins = 0;
  int blocks = 10;
  VelocityFrame frame = VelocityFrame::Lab;

  bool operator==(const StatsSettings&) const = default;
};

// How a run protects itself ([checkpoint]): not what it computes, so not part of the resolved
// scene (nor of /parameters, nor of a sweep case's hash).
struct CheckpointSettings {
  uint64_t every = 0;    // ball-ball collisions (over all cells) between checkpoints; 0: none
  double minutes = 10;   // wall-clock minutes between checkpoints; 0: none
  bool enabled() const { return every > 0 || minutes > 0; }

  bool operator==(const CheckpointSettings&) const = default;
};

// Which OpenGL backend draws ([render]): how, not what (the pixels agree to the driver's rounding),
// so, as [checkpoint], not part of the resolved scene.
struct RenderSettings {
  render::Backend backend = render::Backend::Auto;
  render::DeviceRequest device;  // render.device; none asked: VIBROBOX_EGL_DEVICE, else CUDA's first

  bool operator==(const RenderSettings&) const = default;
};

struct DataSettings {
  bool trajectory = true;
  bool stats = true;

  bool operator==(const DataSettings&) const = default;
};

// One cell of a scene: its own gas, drive and run (a scene of several cells, [[cell]], inherits
// [gas], [drive] and [run] and overrides them per cell).
struct CellScene {
  std::string label;  // shown above the cell in images
  sim::GasParams gas;
  sim::DriveParams drive;
  RunSettings run;
  StatsSettings stats;  // this cell's binning, with the scene's other [stats] keys
  std::vector<JitterEntry> jitter;  // [[gravity.jitter]], each band's seed resolved; gas.jitter holds their tones

  bool operator==(const CellScene&) const = default;
};

// An image the scene asks for ([[image]]): one PNG per phase or time.
struct ImageSpec {
  std::string name;                 // file stem; the phase or time is appended
  std::vector<Moment> phases;
  bool after_run = false;           // phases: the first after every cell's run, not its warm-up
  std::vector<double> times;        // absolute times
  int width = 1280, height = 720;
  render::CameraSpec camera;
  render::ColorBy color = render::ColorBy::Vz;
  double color_range = 2.0;
  int samples = 1;  // 1: analytic edge antialiasing; 2-4: multisampling
  bool lighting = true, labels = true, legend = true, overlay = true;
  bool scale_bar = false;  // a bar of a round length in D at each cell's lower left (orthographic)
  // Rough gases only (none for smooth ones): whether the balls carry their turning marking.
  std::optional<bool> marking;

  bool operator==(const ImageSpec&) const = default;
};

// A movie the scene asks for ([[movie]]), streamed from the kernels through the renderer into
// the encoder.
struct MovieSpec {
  std::string name;
  double duration = 10.0;        // seconds of video
  int fps = 30;
  MovieFrames frames = MovieFrames::Time;
  double time_per_second = 4.0;  // simulated time per second of video ("time" frames); default T
  double phase = 0.0;            // drive phase of the stroboscopic frames
  // The movie's time range (simulated time; "12T" in a scene is 12 drive periods): from its
  // first frame (default: the end of the warm-up, or a stored run's first snapshot) to its last
  // (`to`, instead of a duration: as many frames as fit).
  std::optional<double> from, to;
  ImageSpec look;                // size, camera, colours, overlays (its phases/times unused)
  int crf = 23;
  std::string preset = "veryfast";
  int64_t frame_count() const { return static_cast<int64_t>(std::llround(duration * fps)); }

  bool operator==(const MovieSpec&) const = default;
};

// A figure the scene asks for ([[plot]]), drawn from the run's statistics when it ends.
struct PlotSpec {
  std::string figure;
  std::string format = "png";
  std::string name;  // file stem, default the figure's name
  FigureStyle style;  // style (a preset), width, height, font_size, dpi (PNG), title, letters, xlim, ylim

  bool operator==(const PlotSpec&) const = default;
};

struct Scene {
  std::string name;
  std::string file;  // where it was read from
  // The first cell's, for scenes of one cell.
  sim::GasParams gas;
  sim::DriveParams drive;
  std::string mode = "rigid";
  RunSettings run;
  std::vector<CellScene> cells;  // at least one
  std::vector<ImageSpec> images;
  std::vector<MovieSpec> movies;
  std::vector<PlotSpec> plots;
  std::string quality = "draft";  // run.quality: presets for movies and run length
  bool multi_cell = false;       // written as [[cell]]
  StatsSettings stats;           // the first cell's
  DataSettings data;
  CheckpointSettings checkpoint;
  RenderSettings render;
  // What the scene allows but should know (e.g. snapshots locked to the drive), one located
  // message each: `check` and `run` print them; they never stop a run.
  std::vector<std::string> warnings;

  // The resolved scene as TOML text, and flattened ("gas.N" -> 1200), for the data file.
  std::string resolved_toml() const;
  std::vector<std::pair<std::string, io::ParamValue>> flattened() const;

  bool operator==(const Scene&) const = default;
};

// Reads and validates a scene; overrides are "dotted.key=VALUE" (VALUE in TOML syntax, or a bare
// word taken as a string). Throws SceneError with file:line:column, key, value, what is allowed.
Scene load_scene(const std::string& path, const std::vector<std::string>& overrides = {});
Scene parse_scene(const std::string& text, const std::string& file,
                  const std::vector<std::string>& overrides = {});

}  // namespace app
