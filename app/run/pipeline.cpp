#include "app/run/pipeline.h"

#include <algorithm>
#include <atomic>
#include <cmath>
#include <csignal>
#include <cstdio>
#include <cstdlib>
#include <functional>
#include <memory>
#include <optional>

#include <unistd.h>

#include "app/run/cell_run.h"
#include "app/scene/kernel_setup.h"
#include "app/control/test_kill.h"
#include "app/run/checkpoints.h"
#include "io/data_file.h"
#include "app/products/figures.h"
#include "app/products/images.h"
#include "app/products/movies.h"
#include "io/output_file.h"
#include "app/control/progress.h"
#include "app/run/resources.h"
#include "app/run/resume.h"
#include "app/control/run_control.h"
#include "app/control/warmup.h"
#include "app/products/summary.h"
#include "app/scene/text.h"
#include "app/control/stop_signal.h"
#include "io/h5md.h"
#include "render/gl_context.h"
#include "io/stats_tables.h"
#include "vibrobox/version.h"

namespace app {
namespace {

// The stop signals' flag (app/control/stop_signal.h), set while a run holds its guard.
const std::atomic<bool>& interrupted = StopSignalGuard::stopped();

int stopped_code() { return StopSignalGuard::exit_code(); }

constexpr uint64_t kMaxChunk = 1 << 20;  // collisions between two convergence checks at most

sim::SamplingRule snapshot_rule(const RunSettings& run) {
  return run.sampling == Sampling::Time ? sim::SamplingRule::time(*run.snapshot_dt)
                                : sim::SamplingRule::collisions(run.snapshot_every);
}


std::string cell_tag(const Scene& scene, size_t i) {
  return scene.cells.size() > 1 ? " (cell " + std::to_string(i + 1) + ")" : "";
}

// A backend that can refuse to start (one asked by name, or a device asked) is started once
// before the run, so that a scene of pictures stops at once rather than after its simulation.
void check_backend(const Scene& scene) {
  if (scene.images.empty() && scene.movies.empty()) return;
  const char* device = std::getenv("VIBROBOX_EGL_DEVICE");
  if (scene.render.backend == render::Backend::Auto && !scene.render.device.asked() && !(device && *device)) return;
  render::make_context(scene.render.backend, scene.render.device);
}

void warm_up(CellRun& c, const std::string& tag, bool quiet) {
  const RunSettings& run = c.spec.run;
  if (!run.warmup_auto && run.warmup == 0) return;
  const double per_ball = static_cast<double>(c.kernel.size());
  const double total = run.warmup_auto ? static_cast<double>(run.warmup_cap) * per_ball : static_cast<double>(run.warmup);
  Progress p("warm-up" + tag, total, quiet);
  const WarmupOutcome w = warm_up_kernel(
      c.kernel, c.spec,
      [] {
        test_kill::poll();
        return interrupted.load();
      }, [&](uint64_t done) { p.update(static_cast<double>(done)); });
  p.finish();
  c.warmup_capped = w.capped;
  if (!run.warmup_auto || interrupted) return;
  const std::string length = std::to_string(w.collisions) + " collisions (" + fmt("%.3g", w.collisions / per_ball) +
                             " per ball)";
  log(quiet, w.capped ? "vibrobox: warm-up" + tag + ": stopped at its cap, " + length +
                            ", before MSER-5 saw the start-up transient end (run.warmup_cap raises it; the verdict "
                            "says whether the run is steady)"
                      : "vibrobox: warm-up" + tag + ": " + length + ", the start-up transient over (MSER-5)");
}

// Whether a frame belongs to the run proper: a movie or an image may run the gas on past its end
// (its collisions after the warm-up, its time), and those frames are not the run's.
bool in_run(const CellRun& c, const sim::Frame& f) {
  const RunSettings& run = c.spec.run;
  if (c.finished) return false;
  if (run.collisions > 0 && f.collisions > c.start_collisions + run.collisions) return false;
  return !run.time || f.time - c.start_time <= *run.time;
}

// The data file (resumable when checkpointed) and the statistics, as frame subscribers in a
// fixed order. The file is opened by open_writer, before the first frame.
void attach_outputs(CellRun& c, const Scene& scene, const std::filesystem::path& dir, const std::string& stem,
                    const RunOptions& options, bool checkpointed, bool resume) {
  if (!scene.data.trajectory && !scene.data.stats) return;
  const std::filesystem::path path = dir / (stem + ".h5");
  c.data_file = checkpointed ? io::OutputFile::resumable(path, dir / (stem + ".partial.h5"), options.force, resume)
                             : std::make_unique<io::OutputFile>(path, options.force);
  // The parameters of this cell, flattened as for a scene of one cell, and the whole scene.
  Scene single = scene;
  single.cells = {c.spec};
  single.gas = c.spec.gas, single.drive = c.spec.drive, single.run = c.spec.run;
  single.multi_cell = false;
  c.header = {std::string(vibrobox::kVersion), scene.resolved_toml(), single.flattened(), c.spec.gas.box, c.spec.gas.n,
              scene.data.trajectory, c.spec.gas.rough.any()};
  c.kernel.subscribe(snapshot_rule(c.spec.run), [&c](const sim::Frame& f) {
    if (in_run(c, f)) c.writer->write(f);
  });
  if (!scene.data.stats) return;
  c.stats = std::make_unique<sim::StatsAccumulator>(stats_config(c.spec));
  sim::StatsAccumulator* acc = c.stats.get();
  c.kernel.subscribe(snapshot_rule(c.spec.run), [&c, acc](const sim::Frame& f) {
    if (in_run(c, f)) acc->add(f);
  });
  const int k = scene.stats.phase_bins;
  for (int j = 0; j < k; ++j)
    c.kernel.subscribe(sim::SamplingRule::at_phase((j + 0.5) / k),
                       [&c, acc](const sim::Frame& f) {
                         if (in_run(c, f)) acc->add_phase(f);
                       });
}

// The run proper: stop on collisions or on time, whichever the scene names first, or once
// steady (sim::ConvergenceWatch, checked after each chunk). Returns false when interrupted.
bool run_cell(CellRun& c, const std::string& tag, bool quiet, const std::function<void()>& after_chunk) {
  const RunSettings& run = c.spec.run;
  sim::Kernel& k = c.kernel;
  const uint64_t c0 = c.start_collisions;  // counted from the end of the warm-up
  const double t0 = c.start_time;
  const bool on_time = run.collisions == 0;
  Progress p("run" + tag, on_time ? *run.time : static_cast<double>(run.collisions), quiet);
  // Chunks: 1/200 of the run, at most kMaxChunk collisions and kChunkWork of kernel work (a stop
  // signal waits for the end of one); checkpoints fall between them, so resumed runs cut the same
  // chunks.
  const uint64_t chunk = std::clamp<uint64_t>(run.collisions / 200, 1, kMaxChunk);
  const double dt_chunk = run.time ? *run.time / 200 : sim::kInf;
  bool converged = false, time_up = false;
  std::optional<sim::ConvergenceWatch> watch;
  if (run.until_converged && c.stats) watch.emplace(*c.stats, c.stats->config().convergence, 0.1, c.watch_skip);
  while (!interrupted && !time_up) {
    const uint64_t done_c = k.collisions() - c0;
    const double done_t = k.time() - t0;
    if (!on_time && done_c >= run.collisions) break;
    if (run.time && done_t >= *run.time) break;
    sim::StopRule stop;
    stop.collisions = on_time ? UINT64_MAX : std::min(chunk, run.collisions - done_c);
    if (run.time) stop.time = std::min(dt_chunk, *run.time - done_t);
    stop.work = kChunkWork;
    const double before = k.time();
    const bool last = run.time && stop.time == *run.time - done_t;
    const bool timed_out = k.run(stop) == sim::RunEnd::Time;
    // The kernel ran to the time asked: when that was all the run had left, the run is over, even
    // where the remainder is below the clock's rounding (k.time() then stays short of the end).
    time_up = timed_out && last;
    // A clock so far from 0 that a chunk's time does not move it: the run would never end.
    if (timed_out && !last && k.time() == before)
      throw std::runtime_error("stopped during the run" + tag + ": the clock is at t = " + fmt("%g", before) +
                               ", where steps of run.time / 200 = " + fmt("%g", stop.time) +
                               " are below its resolution (the warm-up or a very cold gas, gas.T_init = " +
                               fmt("%g", c.spec.gas.t_init) + ", took that long): run on collisions, or warm the gas");
    p.update(on_time ? k.time() - t0 : static_cast<double>(k.collisions() - c0));
    if (watch && watch->steady()) {
      log(quiet, "vibrobox: converged" + tag + " after " + fmt("%.4g", watch->last().whole.collisions_per_ball) +
                     " collisions per ball (" + sim::describe(watch->last(), c.stats->config().convergence) + ")");
      converged = true;  // done, even if a stop signal came during this chunk
      break;
    }
    if (watch) c.watch_skip = watch->skip_until();
    after_chunk();
  }
  if (interrupted && !converged) return false;
  if (watch && !converged)
    log(quiet, "vibrobox: run.until_converged" + tag + ": not steady at the cap, " +
                   (on_time ? "run.time = " + fmt("%g", *run.time)
                            : "run.collisions = " + std::to_string(run.collisions) + " (" +
                                  fmt("%.4g", static_cast<double>(run.collisions) / k.size()) + " per ball)") +
                   "; the verdict below says how long it would need");
  p.finish();
  return true;
}

// Opens the data file: a new one, or (resume) the partial file cut back to the checkpoint's
// frames; only after the checkpoint was restored, so that a refused one leaves the file as it is.
void open_writer(CellRun& c, bool checkpointed, const sim::Checkpoint* resume_from) {
  if (!c.data_file) return;
  const std::string file = c.data_file->temp_path().string();
  if (!resume_from) {
    c.writer = std::make_unique<io::H5mdWriter>(file, c.header, checkpointed);
    return;
  }
  try {
    const auto frames = static_cast<uint64_t>(resume_from->integer("cell.frames"));
    c.writer = std::make_unique<io::H5mdWriter>(file, c.header, io::H5mdWriter::Resume{frames});
  } catch (const std::exception& e) {
    throw std::runtime_error("cannot resume from " + file + ": " + e.what());
  }
}


// What the resting-contact guard did: the leaving speeds it set on moving walls, and under
// gravity the balls it brought to rest on a fixed wall and the ball-ball contacts it kicked.
// Under g-jitter, also the wall searches taken up again a period on.
std::string guard_text(const sim::KernelCounters& counts, bool gravity, bool jitter) {
  std::string text = "the resting-contact guard acted " + std::to_string(counts.wall_guard) + " times";
  if (gravity)
    text += ", brought " + std::to_string(counts.rests) + " balls to rest on a fixed wall and kicked " +
            std::to_string(counts.pair_guard) + " ball-ball contacts apart";
  if (jitter) text += "; under g-jitter " + std::to_string(counts.rechecks) + " wall searches were taken up again";
  return text;
}
void finish_outputs(CellRun& c, const Scene& scene, const std::string& tag, bool quiet, bool checkpointed) {
  if (c.writer && checkpointed) {
    // The data file written anew from the partial one, without the checkpoints' leftovers: the
    // same bytes as a run without checkpoints. The partial file stays until it is in place.
    const uint64_t frames = c.writer->frames();
    c.writer->close();
    c.final_file = std::make_unique<io::OutputFile>(c.data_file->final_path(), true);
    c.writer = std::make_unique<io::H5mdWriter>(c.final_file->temp_path().string(), c.header, false);
    c.writer->copy_frames(c.data_file->temp_path().string(), frames);
  }
  if (c.stats) {
    const sim::StatsResult result = c.stats->result();
    io::write_stats(c.writer->file(), result, {c.spec.drive.v_scale(), sampling_names().name(c.spec.run.sampling), frame_names().name(scene.stats.frame)});
    log(quiet, "vibrobox: statistics" + tag + " from " + std::to_string(result.samples) +
                   (result.samples == 1 ? " snapshot; " : " snapshots; ") +
                   sim::describe(result.verdict, result.criteria));
    if (const std::string overflow = pdf_overflow_line(result); !overflow.empty())
      log(quiet, "vibrobox: " + overflow);
  }
  const sim::KernelCounters& counts = c.kernel.counters();
  if (c.writer) {
    // What the run did, and how often the guards acted (not a per-frame observable).
    h5::Handle g = h5::create_group(c.writer->file(), "run");
    h5::write_attribute(g.id(), "collisions", static_cast<int64_t>(c.kernel.collisions()));
    h5::write_attribute(g.id(), "wall_events", static_cast<int64_t>(c.kernel.wall_events()));
    h5::write_attribute(g.id(), "time", c.kernel.time());
    // The warm-up: its collisions (the run proper starts after them) and how it was chosen.
    h5::write_attribute(g.id(), "warmup_collisions", static_cast<int64_t>(c.start_collisions));
    h5::write_attribute(g.id(), "warmup", std::string(c.spec.run.warmup_auto ? "auto" : "fixed"));
    if (c.spec.run.warmup_auto) h5::write_attribute(g.id(), "warmup_capped", static_cast<int64_t>(c.warmup_capped));
    h5::write_attribute(g.id(), "tc_elastic", static_cast<int64_t>(counts.tc_elastic));
    h5::write_attribute(g.id(), "wall_guard", static_cast<int64_t>(counts.wall_guard));
    if (c.spec.gas.gravity != 0.0) {  // under gravity: balls brought to rest, contacts kicked apart
      h5::write_attribute(g.id(), "rests", static_cast<int64_t>(counts.rests));
      h5::write_attribute(g.id(), "pair_guard", static_cast<int64_t>(counts.pair_guard));
    }
    // Under g-jitter: wall searches the kernel took up again a period on (sim/jittered_wall.h).
    if (!c.spec.gas.jitter.empty()) h5::write_attribute(g.id(), "rechecks", static_cast<int64_t>(counts.rechecks));
    // A rough gas's file says its model (its keys are in /parameters) and where its energy ended.
    if (c.kernel.rough()) {
      h5::write_attribute(g.id(), "model", std::string("rough hard spheres (Walton; Luding et al. 1998)"));
      h5::write_attribute(g.id(), "rotational_energy", c.kernel.rotational_energy());
      h5::write_attribute(g.id(), "kinetic_energy", c.kernel.kinetic_energy());
    }
    c.writer->close();
  }
  log(quiet, "vibrobox: " + std::to_string(c.kernel.collisions()) + " collisions, " +
                 std::to_string(c.kernel.wall_events()) + " wall events, t = " +
                 std::to_string(c.kernel.time()) + "; TC model made " + std::to_string(counts.tc_elastic) +
                 " collisions elastic (tc = " + std::to_string(c.spec.gas.tc) + "), " +
                 guard_text(counts, c.spec.gas.gravity != 0.0, !c.spec.gas.jitter.empty()));
}

// The scene's figures, from the data files just written: a figure of one run for each cell, a
// comparison of two runs from cells 1 and 2.
void make_plots(const Scene& scene, const std::vector<std::filesystem::path>& data_files,
                const std::filesystem::path& dir, const RunOptions& options) {
  if (scene.plots.empty()) return;
  std::vector<RunData> runs;
  for (const auto& path : data_files) runs.push_back(read_run_data(path.string()));
  for (const PlotSpec& p : scene.plots) {
    std::vector<std::pair<std::string, std::vector<RunData>>> outputs;
    if (figure_inputs(p.figure) == 2) {
      outputs.emplace_back(p.name, std::vector<RunData>{runs[0], runs[1]});
    } else {
      for (size_t i = 0; i < runs.size(); ++i)
        outputs.emplace_back(p.name + (runs.size() > 1 ? "-cell" + std::to_string(i + 1) : ""),
                             std::vector<RunData>{runs[i]});
    }
    for (const auto& [stem, inputs] : outputs) {
      io::OutputFile file(dir / (stem + "." + p.format), options.force);
      const render::Figure fig = make_figure(p.figure, inputs, p.style);
      warn_if_empty(fig, stem);
      render::save_figure(fig, file.temp_path().string(), p.format);
      file.commit();
      log(options.quiet, "vibrobox: wrote " + file.final_path().string());
    }
  }
}

// One scene's run, step by step: its cells, a resume's plan, the warm-ups, the outputs attached,
// the movies, the run proper of each cell, the images, the files put in place, the figures.
class SceneRun {
 public:
  SceneRun(const Scene& scene, const RunOptions& options);
  int run();

 private:
  void make_cells();
  void log_choices() const;
  bool warm_up_cells();  // false when interrupted
  void attach();
  void restore();
  void checkpoint();
  void checkpoint_if_due();
  uint64_t total_collisions() const;
  int stopped(const std::string& what);
  std::runtime_error stalled(const sim::StallError& e, size_t i, const std::string& what);
  bool make_movies();     // false when interrupted
  bool run_cells();       // false when interrupted
  bool make_images();     // false when interrupted
  void put_in_place();    // the data files completed and committed, then the figures
  int finish_finished();  // a resumed run that had ended: its figures, if it had begun them

  const Scene& scene_;
  const RunOptions options_;
  RunOptions outputs_;  // a resumed run writes over the outputs it finds: its own
  const std::filesystem::path dir_;
  const bool quiet_, checkpointed_;
  std::vector<std::unique_ptr<CellRun>> cells_;
  std::vector<sim::Kernel*> kernels_;
  RunProgress progress_;
  std::vector<sim::Checkpoint> restored_;
  std::unique_ptr<ImageJobs> images_;
  std::unique_ptr<Movies> movies_;
  std::optional<CheckpointClock> clock_;
};

SceneRun::SceneRun(const Scene& scene, const RunOptions& options)
    : scene_(scene),
      options_(options),
      outputs_(options),
      dir_(options.out_dir.empty() ? std::filesystem::path("out") / scene.name : options.out_dir),
      quiet_(options.quiet),
      checkpointed_((scene.data.trajectory || scene.data.stats) && scene.checkpoint.enabled()) {}

int SceneRun::run() {
  std::filesystem::create_directories(dir_);
  check_resources(scene_, dir_);
  check_backend(scene_);
  StopSignalGuard guard;
  make_cells();
  log_choices();
  if (options_.resume) {
    bool finished = false;
    restored_ = plan_resume(scene_, dir_, checkpointed_, progress_, quiet_, finished);
    if (finished) return finish_finished();
  }
  const bool resuming = !restored_.empty();
  outputs_.force = options_.force || resuming;
  if (!resuming && !warm_up_cells()) return stopped_code();
  attach();
  // Checkpoints: now (so that the partial files exist), at the scene's interval, when interrupted.
  clock_.emplace(scene_.checkpoint, total_collisions());
  if (!resuming) checkpoint();
  if (!make_movies()) return stopped("while making the movies");
  if (!run_cells()) return stopped("during the run");
  if (!make_images()) return stopped("while running on to an image's moment");
  put_in_place();
  return 0;
}

void SceneRun::make_cells() {
  for (size_t i = 0; i < scene_.cells.size(); ++i) {
    const CellScene& spec = scene_.cells[i];
    try {
      cells_.push_back(std::make_unique<CellRun>(CellRun{spec, make_kernel(spec), nullptr, {}, nullptr, nullptr, nullptr}));
    } catch (const sim::StallError& e) {  // the first predictions (a wall law's Resolution stall)
      throw std::runtime_error("stopped as the gas was set up" + cell_tag(scene_, i) + ": " +
                               stall_message(e, spec, false) + " (nothing was recorded yet)");
    }
    log(quiet_, "vibrobox: " + scene_.name + cell_tag(scene_, i) + ": N = " + std::to_string(spec.gas.n) +
                    ", e = " + fmt("%g", spec.gas.e) + ", drive " + sim::law_name(spec.drive.law) +
                    ", V_e = " + fmt("%g", spec.drive.v_scale()));
  }
  for (auto& c : cells_) kernels_.push_back(&c->kernel);
  test_kill::watch({kernels_.begin(), kernels_.end()});
}

// What the scene leaves out, said once at the start.
void SceneRun::log_choices() const {
  for (const std::string& w : scene_.warnings) log(quiet_, "vibrobox: warning: " + w);
  if (!scene_.data.trajectory && !scene_.data.stats)
    log(quiet_, "vibrobox: data.trajectory and data.stats are false: no data file");
  else if (!scene_.data.trajectory && !(scene_.images.empty() && scene_.movies.empty()))
    log(quiet_, "vibrobox: no trajectory stored: a scene of images or movies keeps none unless data.trajectory = true");
  else if (!scene_.data.trajectory)
    log(quiet_, "vibrobox: data.trajectory = false: positions and velocities not stored");
  if (!scene_.data.stats) log(quiet_, "vibrobox: data.stats = false: no statistics accumulated");
  if (scene_.images.empty() && scene_.movies.empty())
    log(quiet_, "vibrobox: no [[image]] or [[movie]]: no OpenGL context created");
}

int SceneRun::finish_finished() {
  std::vector<std::filesystem::path> data_files;
  for (size_t i = 0; i < cells_.size(); ++i) data_files.push_back(dir_ / (cell_stem(scene_, i) + ".h5"));
  RunOptions again = options_;
  again.force = true;  // the run's own figures, if it had begun them
  make_plots(scene_, data_files, dir_, again);
  return 0;
}

// Every cell warmed up; the run proper, the images and the movies begin at the end.
bool SceneRun::warm_up_cells() {
  for (size_t i = 0; i < cells_.size(); ++i) {
    try {
      warm_up(*cells_[i], cell_tag(scene_, i), quiet_);
    } catch (const sim::StallError& e) {
      throw std::runtime_error("stopped during the warm-up" + cell_tag(scene_, i) + ": " +
                               stall_message(e, scene_.cells[i], true) + " (nothing was recorded yet)");
    }
    cells_[i]->start_collisions = cells_[i]->kernel.collisions();
    cells_[i]->start_time = cells_[i]->kernel.time();
    progress_.t0 = std::max(progress_.t0, cells_[i]->kernel.time());
  }
  return !interrupted;
}

// The outputs and the image captures, attached as in the run a checkpoint comes from, then the
// checkpoint restored and the data files opened.
void SceneRun::attach() {
  const bool resuming = !restored_.empty();
  for (size_t i = 0; i < cells_.size(); ++i)
    attach_outputs(*cells_[i], scene_, dir_, cell_stem(scene_, i), outputs_, checkpointed_, resuming);
  images_ = std::make_unique<ImageJobs>(scene_, kernels_, progress_.t0, dir_, outputs_.force);
  if (progress_.stage == RunProgress::kMovies && !scene_.movies.empty())
    movies_ = std::make_unique<Movies>(scene_, kernels_, progress_.t0, dir_, outputs_.force, checkpointed_);
  if (resuming) restore();
  else if (movies_) movies_->start_afresh();
  for (size_t i = 0; i < cells_.size(); ++i)
    open_writer(*cells_[i], checkpointed_, resuming ? &restored_[i] : nullptr);
}

void SceneRun::restore() {
  for (size_t i = 0; i < cells_.size(); ++i) {
    try {
      restore_cell(*cells_[i], restored_[i]);
      images_->restore(restored_[i], i);
      if (movies_ && i == 0) movies_->restore(restored_[i]);
    } catch (const std::exception& e) {
      throw std::runtime_error("cannot resume from " + cells_[i]->data_file->temp_path().string() + ": " + e.what());
    }
  }
}

uint64_t SceneRun::total_collisions() const {
  uint64_t n = 0;
  for (const auto& c : cells_) n += c->kernel.collisions();
  return n;
}

void SceneRun::checkpoint() {
  if (!checkpointed_) return;
  ++progress_.serial;
  write_checkpoints(cells_, progress_, [this](sim::Checkpoint& c, size_t i) {
    images_->save(c, i);
    if (movies_) movies_->save(c);
  });
  for (auto& c : cells_) c->data_file->keep();
  clock_->reset(total_collisions());
  test_kill::after_checkpoint(progress_.serial);
}

void SceneRun::checkpoint_if_due() {
  if (checkpointed_ && clock_->due(total_collisions())) checkpoint();
}

int SceneRun::stopped(const std::string& what) {
  if (checkpointed_) {
    checkpoint();
    log(quiet_, "\nvibrobox: interrupted " + what + "; checkpoint " + std::to_string(progress_.serial) + " in " +
                    cells_[0]->data_file->temp_path().string() + ": continue with\n  " +
                    resume_command(scene_, options_));
  } else {
    log(quiet_, "\nvibrobox: interrupted " + what + "; no data file kept");
  }
  return stopped_code();
}

// A stall (sim/stall.h) keeps what was computed as an interruption does, then stops the run with
// one message: what happened, where, and the key that changes it.
std::runtime_error SceneRun::stalled(const sim::StallError& e, size_t i, const std::string& what) {
  std::string kept = "no data file kept";
  if (checkpointed_) {
    checkpoint();
    kept = "what was computed so far is in " + cells_[i]->data_file->temp_path().string() + " (checkpoint " +
           std::to_string(progress_.serial) + ")";
  }
  return std::runtime_error("stopped " + what + cell_tag(scene_, i) + ": " + stall_message(e, scene_.cells[i], false) +
                            " (" + kept + ")");
}

bool SceneRun::make_movies() {
  if (!movies_) {
    progress_.stage = RunProgress::kRun;
    if (scene_.movies.empty()) log(quiet_, "vibrobox: no [[movie]]: no frames rendered or encoded");
    return true;
  }
  bool made = false;
  try {
    made = movies_->make(
        interrupted, quiet_, [this] { return clock_->due(total_collisions()); }, [this] { checkpoint(); });
  } catch (const CellStallError& e) {
    throw stalled(e, e.cell(), "while making the movies");
  }
  if (!made) return false;
  progress_.stage = RunProgress::kRun;
  checkpoint();
  movies_->remove_segments();  // only now: until this checkpoint, a resume needs them
  movies_.reset();
  return true;
}

bool SceneRun::run_cells() {
  for (size_t i = static_cast<size_t>(progress_.cell); i < cells_.size(); ++i) {
    progress_.cell = static_cast<int64_t>(i);
    if (cells_[i]->finished) continue;
    bool done = false;
    try {
      done = run_cell(*cells_[i], cell_tag(scene_, i), quiet_, [this] {
        checkpoint_if_due();
        test_kill::poll();
      });
    } catch (const sim::StallError& e) {
      throw stalled(e, i, "during the run");
    }
    if (!done) return false;
    cells_[i]->finished = true;
    checkpoint();
  }
  return true;
}

bool SceneRun::make_images() {
  try {
    return images_->finish(kernels_, quiet_, interrupted);
  } catch (const CellStallError& e) {
    throw stalled(e, e.cell(), "while running on to an image's moment");
  }
}

// Every data file completed, then all put in place, then the partial files removed (a run killed
// in between is finished by --resume: see finish_completed), then the figures.
void SceneRun::put_in_place() {
  for (size_t i = 0; i < cells_.size(); ++i) finish_outputs(*cells_[i], scene_, cell_tag(scene_, i), quiet_, checkpointed_);
  std::vector<std::filesystem::path> data_files;
  for (auto& c : cells_)
    if (c->data_file) {
      (c->final_file ? c->final_file : c->data_file)->commit();
      data_files.push_back(c->data_file->final_path());
      const auto frames = c->writer->frames();
      log(quiet_, "vibrobox: wrote " + data_files.back().string() + " (" + std::to_string(frames) +
                      (frames == 1 ? " frame)" : " frames)"));
    }
  for (auto& c : cells_)
    if (c->final_file) std::filesystem::remove(c->data_file->temp_path());
  make_plots(scene_, data_files, dir_, outputs_);
}

}  // namespace

namespace {

// A word as a POSIX shell reads it back: as it is when it holds only safe characters, otherwise
// in single quotes (a quote inside as '\'').
std::string shell_word(const std::string& w) {
  const bool safe = !w.empty() && w.find_first_not_of("ABCDEFGHIJKLMNOPQRSTUVWXYZabcdefghijklmnopqrstuvwxyz"
                                                      "0123456789._/=:,+-@%") == std::string::npos;
  if (safe) return w;
  std::string out = "'";
  for (char c : w) out += c == '\'' ? std::string("'\\''") : std::string(1, c);
  return out + "'";
}

}  // namespace

std::string resume_command(const Scene& scene, const RunOptions& options) {
  std::string c = "vibrobox run " + shell_word(scene.file) + " --resume";
  if (!options.out_dir.empty()) c += " --out " + shell_word(options.out_dir.string());
  for (const auto& o : options.overrides) c += " --set " + shell_word(o);
  return c;
}

int run_scene(const Scene& scene, const RunOptions& options) { return SceneRun(scene, options).run(); }

}  // namespace app
