// What each knob that buys speed costs in accuracy (issue 7): the exact sine against the
// bi-parabola, the sine's root tolerance, the run length, snapshot against uniform-time
// sampling, rendering samples and size, and the encoder's crf and preset. Prints `name: value
// unit` lines and draws the run-length trade as a figure with our plot module.
#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <filesystem>
#include <vector>

#include "bench/bench.h"
#include "render/plot.h"
#include "render/renderer.h"
#include "render/video.h"
#include "sim/drive.h"
#include "sim/kernel.h"
#include "sim/rng.h"
#include "sim/snapshot_times.h"
#include "sim/stats.h"

namespace bench {
namespace {

using Clock = std::chrono::steady_clock;

double seconds_since(Clock::time_point t0) {
  return std::chrono::duration<double>(Clock::now() - t0).count();
}

void line(std::ostream& out, const std::string& name, double value, const char* unit) {
  char buf[160];
  std::snprintf(buf, sizeof buf, "tradeoff.%s: %.4g %s\n", name.c_str(), value, unit);
  out << buf << std::flush;
}

struct Run {
  sim::StatsResult stats, time_stats;
  double rate = 0, seconds = 0;
};

// N balls, e = 0.8, the given drive; warm-up 100 N, then per_ball N collisions, statistics by
// snapshots every N/10 collisions (and, when asked, in time too: the default T/(9 + φ′)).
Run simulate(const sim::DriveParams& drive, int n, double per_ball, bool both_samplings) {
  sim::GasParams gas;
  gas.n = n;
  gas.e = 0.8;
  gas.seed = 1;
  sim::Kernel k(gas, sim::make_wall_law(drive, gas.box.z()));
  k.run({100ULL * n});
  sim::StatsConfig c;
  c.pdf_z = {2.0, 30.0};
  sim::StatsAccumulator by_collisions(c), by_time(c);
  k.subscribe(sim::SamplingRule::collisions(std::max(1, n / 10)), [&](const sim::Frame& f) { by_collisions.add(f); });
  if (both_samplings)
    k.subscribe(sim::SamplingRule::time(sim::default_snapshot_dt(drive.period)),
                [&](const sim::Frame& f) { by_time.add(f); });
  const uint64_t count = static_cast<uint64_t>(per_ball * n);
  const auto t0 = Clock::now();
  k.run({count});
  Run r;
  r.seconds = seconds_since(t0);
  r.rate = count / r.seconds;
  r.stats = by_collisions.result();
  if (both_samplings) r.time_stats = by_time.result();
  return r;
}

// RMS and largest |a - b| / combined error of a whole-run profile over the bins.
std::pair<double, double> z_scores(const sim::Table& a, const sim::Table& b) {
  double sum = 0, worst = 0;
  int n = 0;
  for (int c = 0; c < a.cols; ++c) {
    const double d = a.at(a.rows - 1, c) - b.at(b.rows - 1, c);
    const double e = std::hypot(a.err(a.rows - 1, c), b.err(b.rows - 1, c));
    if (!std::isfinite(d) || !(e > 0)) continue;
    sum += d * d / (e * e), worst = std::max(worst, std::abs(d) / e), ++n;
  }
  return {n ? std::sqrt(sum / n) : NAN, worst};
}

// chi^2 per bin between two count histograms (normalised to equal totals).
double chi2_per_bin(const sim::PdfTable& a, const sim::PdfTable& b, int pos) {
  double ta = 0, tb = 0;
  for (int k = 0; k < a.bins; ++k) ta += a.counts(a.rows - 1, pos, k), tb += b.counts(b.rows - 1, pos, k);
  double chi = 0;
  int n = 0;
  for (int k = 0; k < a.bins; ++k) {
    const double x = a.counts(a.rows - 1, pos, k), y = b.counts(b.rows - 1, pos, k);
    if (x + y < 10) continue;
    const double d = x / ta - y / tb, var = x / (ta * ta) + y / (tb * tb);
    chi += d * d / var, ++n;
  }
  return n ? chi / n : NAN;
}

void sine_against_biparabola(std::ostream& out) {
  sim::DriveParams sine, bp;
  sine.law = sim::Law::Sine, bp.law = sim::Law::Biparabolic;  // same b = 1 and T = 4 (V_e = 1)
  const Run a = simulate(sine, 1200, 500, false), b = simulate(bp, 1200, 500, false);
  line(out, "sine_N1200_rate", a.rate, "collisions/s");
  line(out, "bp_sym_N1200_rate", b.rate, "collisions/s");
  line(out, "sine_over_bp_time", b.rate / a.rate, "x");
  for (const char* name : {"n", "T_plus", "T_minus"}) {
    const auto [rms, worst] = z_scores(a.stats.pairs.at(name), b.stats.pairs.at(name));
    line(out, std::string("sine_vs_bp_") + name + "_rms", rms, "sigma");
    line(out, std::string("sine_vs_bp_") + name + "_max", worst, "sigma");
  }
  line(out, "sine_vs_bp_pdf_vz_wall_chi2", chi2_per_bin(a.stats.pdf[0], b.stats.pdf[0], 0), "per bin");
  line(out, "sine_vs_bp_pdf_vz_centre_chi2", chi2_per_bin(a.stats.pdf[0], b.stats.pdf[0], 1), "per bin");
}

void sine_tolerance(std::ostream& out) {
  for (double tol : {1e-6, 1e-9, 1e-12, 1e-15}) {
    sim::DriveParams d;
    d.law = sim::Law::Sine;
    d.sine_tolerance = tol;
    const Run r = simulate(d, 1200, 200, false);
    // Collision-time error on random wall hits, against bisection to machine precision.
    auto w = sim::make_wall_law(d, 60.0);
    sim::Rng rng(5);
    double err = 0;
    const int trials = 2000;
    for (int i = 0; i < trials; ++i) {
      const double t = 4.0 * rng.uniform(), z = w->offset(t) + 0.5 + 0.2 + 2 * rng.uniform();
      const double vz = -0.05 - rng.uniform();
      const double hit = w->next_hit(z, vz, t, sim::kInf, sim::Side::Lower);
      auto g = [&](double u) { return z + vz * (u - t) - (w->offset(u) + 0.5); };
      double lo = t, hi = hit + 1e-3;
      while (g(hi) > 0) hi += 1e-3;
      for (int k = 0; k < 200; ++k) (g(0.5 * (lo + hi)) <= 0 ? hi : lo) = 0.5 * (lo + hi);
      err += std::abs(hit - hi) / trials;
    }
    char name[64];
    std::snprintf(name, sizeof name, "sine_tol%.0e", tol);
    line(out, std::string(name) + "_rate", r.rate, "collisions/s");
    line(out, std::string(name) + "_time_error", err, "time units (mean)");
  }
}

void run_length(std::ostream& out) {
  render::Figure f;
  render::Panel p;
  p.title = "Run length against the error of T_{+}(z) (ST Sym, e = 0.8)";
  p.x.label = "collisions per ball";
  p.y.label = "mean relative error of T_{+}";
  p.x.log = p.y.log = true;
  const render::Rgb colours[] = {{0.85f, 0.1f, 0.1f}, {0.1f, 0.25f, 0.85f}};
  int k = 0;
  for (int n : {1200, 4000}) {
    render::Series s;
    s.color = colours[k++];
    s.label = "N = " + std::to_string(n);
    for (double per_ball : {100.0, 300.0, 1000.0, n == 1200 ? 3000.0 : 0.0}) {
      if (per_ball == 0) continue;
      const Run r = simulate(sim::DriveParams{}, n, per_ball, false);
      const sim::Table& t = r.stats.pairs.at("T_plus");
      double rel = 0;
      int bins = 0;
      for (int c = 0; c < t.cols; ++c)
        if (std::isfinite(t.err(t.rows - 1, c)) && t.at(t.rows - 1, c) > 0)
          rel += t.err(t.rows - 1, c) / t.at(t.rows - 1, c), ++bins;
      rel /= std::max(1, bins);
      char name[64];
      std::snprintf(name, sizeof name, "N%d_%.0fper_ball", n, per_ball);
      line(out, std::string(name) + "_seconds", r.seconds, "s");
      line(out, std::string(name) + "_T_plus_rel_error", rel, "");
      line(out, std::string(name) + "_convergence", r.stats.convergence, "");
      s.x.push_back(per_ball);
      s.y.push_back(rel);
    }
    p.series.push_back(s);
  }
  f.panels.push_back(p);
  const auto path = std::filesystem::temp_directory_path() / "tradeoff-runlength.png";
  render::save_figure(f, path.string(), "png");
  out << "tradeoff.figure: " << path.string() << "\n";
}

void sampling_bias(std::ostream& out) {
  const Run r = simulate(sim::DriveParams{}, 1200, 1000, true);
  const auto [rms, worst] = z_scores(r.stats.pairs.at("n"), r.time_stats.pairs.at("n"));
  line(out, "snapshots_vs_time_n_rms", rms, "sigma");
  line(out, "snapshots_vs_time_n_max", worst, "sigma");
  const auto& a = r.stats.pairs.at("n");
  const auto& b = r.time_stats.pairs.at("n");
  line(out, "snapshots_vs_time_n_wall_bias", a.at(a.rows - 1, 0) / b.at(b.rows - 1, 0) - 1.0, "relative");
  line(out, "snapshots_vs_time_n_centre_bias", a.at(a.rows - 1, 28) / b.at(b.rows - 1, 28) - 1.0, "relative");
  // Time sampling locked to the drive (T/10, the old default) against the default T/(9 + φ′):
  // the cell-frame flux, which mass conservation sets to 0 in every bin.
  sim::GasParams gas;
  gas.n = 1200, gas.e = 0.8, gas.seed = 1;
  const sim::DriveParams drive;
  sim::Kernel k(gas, sim::make_wall_law(drive, gas.box.z()));
  k.run({120000});
  sim::StatsConfig c;
  c.cell_frame = true;
  sim::StatsAccumulator locked(c), free(c);
  k.subscribe(sim::SamplingRule::time(drive.period / 10), [&](const sim::Frame& f) { locked.add(f); });
  k.subscribe(sim::SamplingRule::time(sim::default_snapshot_dt(drive.period)), [&](const sim::Frame& f) { free.add(f); });
  k.run({1200000});
  for (const auto& [name, acc] : {std::pair{"T_over_10", &locked}, std::pair{"default", &free}}) {
    const sim::Table& flux = acc->result().profiles.at("flux");
    double chi2 = 0;
    for (int b = 0; b < flux.cols; ++b) chi2 += std::pow(flux.at(flux.rows - 1, b) / flux.err(flux.rows - 1, b), 2);
    line(out, std::string("time_sampling_") + name + "_wall_flux_z",
         flux.at(flux.rows - 1, 0) / flux.err(flux.rows - 1, 0), "sigma");
    line(out, std::string("time_sampling_") + name + "_flux_chi2_per_bin", chi2 / flux.cols, "");
  }
}

void render_and_encode(std::ostream& out) {
  sim::GasParams gas;
  gas.e = 0.8;
  sim::Kernel k(gas, sim::make_wall_law(sim::DriveParams{}, 60.0));
  k.run({24000});
  const sim::Frame f = k.frame();
  std::vector<Eigen::Vector3d> r(f.positions.begin(), f.positions.end()), v(f.velocities.begin(), f.velocities.end());
  auto context = render::make_context();
  render::Renderer renderer(*context);
  auto picture = [&](int w, int h, int samples) {
    render::Picture p;
    p.width = w, p.height = h, p.samples = samples;
    p.camera.preset = render::CameraPreset::Side;
    render::CellView c;
    c.positions = r, c.velocities = v, c.wall_offset = f.wall_offset, c.reach = 1, c.label = "N = 1200";
    p.cells.push_back(c);
    p.text = {"t", "e"};
    return p;
  };
  for (auto [w, h] : {std::pair{854, 480}, {1280, 720}, {1920, 1080}})
    for (int samples : {1, 2, 4}) {
      const render::Picture p = picture(w, h, samples);
      renderer.render(p);
      std::vector<double> ms;
      for (int i = 0; i < 5; ++i) {
        const auto t0 = Clock::now();
        renderer.render(p);
        ms.push_back(seconds_since(t0) * 1e3);
      }
      std::sort(ms.begin(), ms.end());
      line(out, "render_" + std::to_string(h) + "p_samples" + std::to_string(samples), ms[2], "ms/frame");
    }
  // 60 frames of a moving cell at 720p, encoded at each crf and preset.
  std::vector<render::Image> frames;
  for (int i = 0; i < 60; ++i) {
    k.run({sim::StopRule{UINT64_MAX, 4.0 / 30}});
    const sim::Frame g = k.frame();
    r.assign(g.positions.begin(), g.positions.end());
    v.assign(g.velocities.begin(), g.velocities.end());
    render::Picture p = picture(1280, 720, 1);
    p.cells[0].wall_offset = g.wall_offset;
    frames.push_back(renderer.render(p));
  }
  const auto path = std::filesystem::temp_directory_path() / "vibrobox_tradeoff.mp4";
  for (const char* preset : {"ultrafast", "veryfast", "medium", "slow"})
    for (int crf : {18, 23, 28}) {
      const auto t0 = Clock::now();
      {
        render::VideoEncoder enc(path.string(), {1280, 720, 30, crf, preset});
        for (const auto& fr : frames) enc.add(fr);
        enc.finish();
      }
      const double ms = seconds_since(t0) * 1e3 / frames.size();
      const double kib_per_s = std::filesystem::file_size(path) / 1024.0 / (frames.size() / 30.0);
      const std::string name = std::string("encode_720p_") + preset + "_crf" + std::to_string(crf);
      line(out, name + "_time", ms, "ms/frame");
      line(out, name + "_size", kib_per_s, "KiB/s of video");
    }
  std::filesystem::remove(path);
}

}  // namespace

void tradeoff(std::ostream& out, const Options&) {
  sine_against_biparabola(out);
  sine_tolerance(out);
  run_length(out);
  sampling_bias(out);
  render_and_encode(out);
}

}  // namespace bench
