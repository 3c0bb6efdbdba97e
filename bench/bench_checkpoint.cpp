// What checkpoints cost: writing one (kernel and statistics, flushed) and reading it back, its
// size, as the statistics grow; and what the crash-safe file mode (metadata held in memory
// between flushes) costs per trajectory frame. The paper's case: ST Sym, e = 0.8, N = 1200, a
// snapshot every N/10 collisions, 8 local pdfs.
#include <algorithm>
#include <chrono>
#include <cstdio>
#include <filesystem>
#include <functional>
#include <vector>

#include <unistd.h>

#include "bench/bench.h"
#include "sim/checkpoint.h"
#include "sim/drive.h"
#include "io/checkpoint_file.h"
#include "io/h5md.h"
#include "sim/kernel.h"
#include "sim/stats.h"
#include "vibrobox/version.h"

namespace bench {
namespace {

using Clock = std::chrono::steady_clock;

double median(std::vector<double> x) {
  std::sort(x.begin(), x.end());
  return x[x.size() / 2];
}

double ms_since(Clock::time_point t0) {
  return std::chrono::duration<double, std::milli>(Clock::now() - t0).count();
}

std::string temp_path(const char* what) {
  return (std::filesystem::temp_directory_path() / ("vibrobox-bench-" + std::to_string(getpid()) + "-" + what + ".h5"))
      .string();
}

sim::GasParams paper_gas() {
  sim::GasParams gas;
  gas.n = 1200;
  gas.e = 0.8;
  gas.seed = 7;
  return gas;
}

sim::Kernel paper_kernel() {
  sim::DriveParams drive;
  drive.law = sim::Law::Sawtooth;
  return sim::Kernel(paper_gas(), sim::make_wall_law(drive, 60.0));
}

io::H5mdHeader header(int n) { return {vibrobox::kVersion, "name = \"bench\"\n", {}, {20.0, 20.0, 60.0}, n, true}; }

void print(std::ostream& out, const char* name, double value, const char* unit) {
  char line[160];
  std::snprintf(line, sizeof line, "%s: %.3g %s\n", name, value, unit);
  out << line << std::flush;
}

// Writing and reading a checkpoint of the kernel and statistics after `snapshots` snapshots.
void checkpoint_at(std::ostream& out, sim::Kernel& k, sim::StatsAccumulator& stats, int snapshots) {
  const std::string path = temp_path("checkpoint");
  std::vector<double> write, read;
  for (int r = 0; r < 5; ++r) {
    const auto t0 = Clock::now();
    {
      io::H5mdWriter w(path, header(k.size()), true);
      sim::Checkpoint fresh;  // saving is part of the cost
      k.save(fresh, "kernel.");
      stats.save(fresh, "stats.");
      io::write_checkpoint(w.file(), "s1", fresh);
      h5::flush(w.file());
    }
    write.push_back(ms_since(t0));
    const auto t1 = Clock::now();
    {
      h5::Handle f = h5::open_file(path);
      const sim::Checkpoint back = io::read_checkpoint(f.id(), "s1");
      sim::Kernel fresh = paper_kernel();
      sim::StatsAccumulator fresh_stats(stats.config());
      fresh.subscribe(sim::SamplingRule::collisions(120), [&](const sim::Frame& f) { fresh_stats.add(f); });
      fresh.restore(back, "kernel.");
      fresh_stats.restore(back, "stats.");
    }
    read.push_back(ms_since(t1));
  }
  const double bytes = static_cast<double>(std::filesystem::file_size(path));
  std::filesystem::remove(path);
  char name[96];
  std::snprintf(name, sizeof name, "checkpoint.write_N1200_%dsnapshots", snapshots);
  print(out, name, median(write), "ms");
  std::snprintf(name, sizeof name, "checkpoint.read_and_restore_N1200_%dsnapshots", snapshots);
  print(out, name, median(read), "ms");
  std::snprintf(name, sizeof name, "checkpoint.size_N1200_%dsnapshots", snapshots);
  print(out, name, bytes / (1024.0 * 1024.0), "MiB");
}

// Milliseconds per trajectory frame written, in the default and the crash-safe file mode.
double ms_per_frame(sim::Kernel& k, bool crash_safe) {
  const int frames = 500;
  std::vector<double> runs;
  for (int r = 0; r < 5; ++r) {
    const std::string path = temp_path("frames");
    const sim::Frame f = k.frame();
    const auto t0 = Clock::now();
    {
      io::H5mdWriter w(path, header(k.size()), crash_safe);
      for (int i = 0; i < frames; ++i) w.write(f);
      w.close();
    }
    runs.push_back(ms_since(t0) / frames);
    std::filesystem::remove(path);
  }
  return median(runs);
}

}  // namespace

void checkpoint(std::ostream& out, const Options&) {
  sim::Kernel k = paper_kernel();
  k.run({12000});  // leave the initial transient
  sim::StatsConfig config;
  config.pdf_z = {5, 10, 15, 20, 30, 40, 50, 55};
  sim::StatsAccumulator stats(config);
  k.subscribe(sim::SamplingRule::collisions(120), [&](const sim::Frame& f) { stats.add(f); });
  for (int snapshots : {1000, 10000}) {
    k.run({(static_cast<uint64_t>(snapshots) - stats.samples()) * 120});
    checkpoint_at(out, k, stats, snapshots);
  }
  print(out, "frame.write_N1200", ms_per_frame(k, false), "ms");
  print(out, "frame.write_N1200_crash_safe", ms_per_frame(k, true), "ms");
}

}  // namespace bench
