#include "app/pipeline.h"

#include <algorithm>
#include <atomic>
#include <csignal>
#include <cstdio>
#include <memory>

#include "app/output.h"
#include "app/progress.h"
#include "sim/h5md.h"
#include "sim/stats_io.h"

namespace app {
namespace {

std::atomic<bool> interrupted{false};

extern "C" void on_sigint(int) { interrupted = true; }

// Restores the previous SIGINT handler when the run ends.
struct SigintGuard {
  void (*previous)(int);
  SigintGuard() : previous(std::signal(SIGINT, on_sigint)) { interrupted = false; }
  ~SigintGuard() { std::signal(SIGINT, previous); }
};

void log(bool quiet, const std::string& line) {
  if (!quiet) std::fprintf(stderr, "%s\n", line.c_str());
}

sim::SamplingRule snapshot_rule(const RunSettings& run) {
  return run.sampling == "time" ? sim::SamplingRule::time(*run.snapshot_dt)
                                : sim::SamplingRule::collisions(run.snapshot_every);
}

}  // namespace

sim::StatsConfig stats_config(const Scene& scene) {
  sim::StatsConfig c;
  c.height = scene.gas.box.z();
  c.bins = scene.stats.bins;
  c.pdf_z = scene.stats.pdf_z;
  c.pdf_bins = scene.stats.pdf_bins;
  c.pdf_vmax = scene.stats.pdf_vmax;
  c.cell_frame = scene.stats.frame == "cell";
  c.blocks = scene.stats.blocks;
  c.phase_bins = scene.stats.phase_bins;
  return c;
}

sim::Kernel make_kernel(const Scene& scene) {
  return sim::Kernel(scene.gas, sim::make_wall_law(scene.drive, scene.gas.box.z()));
}

int run_scene(const Scene& scene, const RunOptions& options) {
  const std::filesystem::path dir =
      options.out_dir.empty() ? std::filesystem::path("out") / scene.name : options.out_dir;
  std::filesystem::create_directories(dir);
  SigintGuard guard;

  sim::Kernel kernel = make_kernel(scene);
  log(options.quiet, "vibrobox: " + scene.name + ": N = " + std::to_string(scene.gas.n) +
                         ", e = " + std::to_string(scene.gas.e) + ", drive " + scene.drive.law +
                         ", V_e = " + std::to_string(scene.drive.v_scale()));

  // Outputs: the data file, when the scene keeps a trajectory or statistics.
  std::unique_ptr<OutputFile> data_file;
  std::unique_ptr<sim::H5mdWriter> writer;
  std::unique_ptr<sim::StatsAccumulator> stats;
  if (scene.data.trajectory || scene.data.stats)
    data_file = std::make_unique<OutputFile>(dir / (scene.name + ".h5"), options.force);
  else
    log(options.quiet, "vibrobox: data.trajectory and data.stats are false: no data file");
  if (!scene.data.trajectory && scene.data.stats)
    log(options.quiet, "vibrobox: data.trajectory = false: positions and velocities not stored");
  if (!scene.data.stats) log(options.quiet, "vibrobox: data.stats = false: no statistics accumulated");

  const RunSettings& run = scene.run;
  if (run.warmup > 0) {
    Progress p("warm-up", static_cast<double>(run.warmup), options.quiet);
    const uint64_t chunk = std::max<uint64_t>(1, run.warmup / 100);
    while (kernel.collisions() < run.warmup && !interrupted) {
      kernel.run({std::min(chunk, run.warmup - kernel.collisions())});
      p.update(static_cast<double>(kernel.collisions()));
    }
    p.finish();
  }
  if (data_file) {
    sim::H5mdHeader header{std::string("0.1.0"), scene.resolved_toml(), scene.flattened(),
                           scene.gas.box, scene.gas.n, scene.data.trajectory};
    writer = std::make_unique<sim::H5mdWriter>(data_file->temp_path().string(), header);
    kernel.subscribe(snapshot_rule(run), [&](const sim::Frame& f) { writer->write(f); });
  }
  if (scene.data.stats) {
    stats = std::make_unique<sim::StatsAccumulator>(stats_config(scene));
    kernel.subscribe(snapshot_rule(run), [&](const sim::Frame& f) { stats->add(f); });
    const int k = scene.stats.phase_bins;
    for (int j = 0; j < k; ++j)
      kernel.subscribe(sim::SamplingRule::at_phase((j + 0.5) / k),
                       [&](const sim::Frame& f) { stats->add_phase(f); });
  }

  // The run proper: stop on collisions or on time, whichever the scene names first.
  const uint64_t c0 = kernel.collisions();
  const double t0 = kernel.time();
  const bool on_time = run.collisions == 0;
  Progress p("run", on_time ? *run.time : static_cast<double>(run.collisions), options.quiet);
  const uint64_t chunk = std::max<uint64_t>(1, run.collisions / 200);
  const double dt_chunk = run.time ? *run.time / 200 : sim::kInf;
  while (!interrupted) {
    const uint64_t done_c = kernel.collisions() - c0;
    const double done_t = kernel.time() - t0;
    if (!on_time && done_c >= run.collisions) break;
    if (run.time && done_t >= *run.time) break;
    sim::StopRule stop;
    if (!on_time) stop.collisions = std::min(chunk, run.collisions - done_c);
    if (run.time) stop.time = std::min(dt_chunk, *run.time - done_t);
    kernel.run(stop);
    p.update(on_time ? kernel.time() - t0 : static_cast<double>(kernel.collisions() - c0));
    if (run.until_converged && stats && stats->samples() >= 8u * scene.stats.blocks &&
        stats->convergence() < *run.until_converged) {
      log(options.quiet, "\nvibrobox: converged (" + std::to_string(stats->convergence()) +
                             " < " + std::to_string(*run.until_converged) + ")");
      break;
    }
  }
  if (interrupted) {
    log(options.quiet, "\nvibrobox: interrupted; no data file kept");
    return 130;
  }
  p.finish();
  if (stats) {
    const sim::StatsResult result = stats->result();
    sim::write_stats(writer->file(), result,
                     {scene.drive.v_scale(), scene.run.sampling, scene.stats.frame});
    log(options.quiet, "vibrobox: statistics from " + std::to_string(result.samples) +
                           " snapshots, convergence " + std::to_string(result.convergence));
  }
  if (writer) {
    const uint64_t frames = writer->frames();
    writer->close();
    data_file->commit();
    log(options.quiet, "vibrobox: wrote " + data_file->final_path().string() + " (" +
                           std::to_string(frames) + " frames)");
  }
  log(options.quiet, "vibrobox: " + std::to_string(kernel.collisions()) + " collisions, " +
                         std::to_string(kernel.wall_events()) + " wall events, t = " +
                         std::to_string(kernel.time()));
  return 0;
}

}  // namespace app
