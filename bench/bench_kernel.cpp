// Collisions per second of the kernel on the cases the issues name: the paper's ST Sym drive at
// e = 0.8 for N = 1200 and 4500, N = 4500 elastic between static walls, a rough gas, and a large
// cell (93 x 93 x 279, N = 450 000, the same packing fraction as N = 4500 in 20 x 20 x 60), and a
// bed on the ground: about 4 layers on a sine-driven floor under gravity at Γ = 5; a parabolic
// flight's 10^-2 g on the sine drive, without and with g-jitter of 8 and 64 tones.
#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <iterator>
#include <stdexcept>
#include <string>
#include <vector>

#include "bench/bench.h"
#include "sim/drive.h"
#include "sim/kernel.h"

namespace bench {
namespace {

struct Case {
  const char* name;
  const char* law;
  int n;
  double e;
  double beta = -1.0;                  // above -1: rough spheres (sim/rough.h)
  sim::Vec3 box{20.0, 20.0, 60.0};
  int warmup_per_ball = 10, timed_per_ball = 200, repeats = 5;
  double gamma = 0.0;  // above 0: gravity g = -b ω² / Γ (the drive's b = 1, T = 4)
  // Above 0: g-jitter, a random band of this many tones from 0.05 to 0.5 per unit time, of RMS
  // |g| / 2 (0.005, half of Γ = 250's, without gravity).
  int jitter_tones = 0;
};

double median(std::vector<double> x) {
  std::sort(x.begin(), x.end());
  return x[x.size() / 2];
}

double collisions_per_second(const Case& c) {
  sim::GasParams gas;
  gas.box = c.box;
  gas.n = c.n;
  gas.e = c.e;
  gas.seed = 7;
  gas.rough.beta = c.beta;
  sim::DriveParams drive;
  drive.law = sim::law_from_name(c.law);
  const double omega = 2.0 * 3.141592653589793 / drive.period;
  if (c.gamma > 0.0) gas.gravity = -drive.amplitude * omega * omega / c.gamma;
  const double rms = gas.gravity != 0.0 ? 0.5 * std::abs(gas.gravity) : 0.005;
  if (c.jitter_tones > 0) gas.jitter = sim::band_limited(rms, 0.05, 0.5, c.jitter_tones, 3);
  std::vector<double> rates;
  for (int r = 0; r < c.repeats; ++r) {
    sim::Kernel k(gas, sim::make_wall_law(drive, gas.box.z()));
    k.run({static_cast<uint64_t>(c.warmup_per_ball) * c.n});  // leave the initial transient
    const uint64_t count = static_cast<uint64_t>(c.timed_per_ball) * c.n;
    const auto t0 = std::chrono::steady_clock::now();
    k.run({count});
    const double s = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
    rates.push_back(count / s);
  }
  return median(rates);
}

}  // namespace

void kernel(std::ostream& out, const Options& options) {
  const Case cases[] = {
      {"kernel.sawtooth_e0.8_N1200", "sawtooth", 1200, 0.8},
      {"kernel.sawtooth_e0.8_N4500", "sawtooth", 4500, 0.8},
      {"kernel.static_e1_N4500", "static", 4500, 1.0},
      {"kernel.rough_sawtooth_e0.8_beta0.5_N4500", "sawtooth", 4500, 0.8, 0.5},
      // 20 collisions per ball timed (9 M), after 2 per ball, 3 runs: about a minute each.
      {"kernel.static_e1_N450000", "static", 450000, 1.0, -1.0, {93.0, 93.0, 279.0}, 2, 20, 3},
      {"kernel.bed_sine_e0.9_gamma5_N1850", "sine", 1850, 0.9, -1.0, {20.0, 20.0, 80.0}, 10, 200, 5, 5.0},
      // A parabolic flight: 10^-2 g (Γ = 250 on the sine drive), without and with g-jitter.
      {"kernel.flight_sine_e0.9_gamma250_N1200", "sine", 1200, 0.9, -1.0, {20.0, 20.0, 60.0}, 10, 200, 5, 250.0},
      {"kernel.flight_sine_e0.9_gamma250_jitter8_N1200", "sine", 1200, 0.9, -1.0, {20.0, 20.0, 60.0}, 10, 200, 5, 250.0, 8},
      {"kernel.flight_sine_e0.9_gamma250_jitter64_N1200", "sine", 1200, 0.9, -1.0, {20.0, 20.0, 60.0}, 10, 200, 5, 250.0, 64},
      {"kernel.flight_static_e0.9_jitter64_N1200", "static", 1200, 0.9, -1.0, {20.0, 20.0, 60.0}, 10, 200, 5, 0.0, 64}};
  // --case: the case of that name (with or without "kernel."), else those whose name holds it.
  auto exact = [&](const Case& c) { return c.name == options.only || c.name == "kernel." + options.only; };
  auto holds = [&](const Case& c) { return std::string(c.name).find(options.only) != std::string::npos; };
  const bool any_exact = std::any_of(std::begin(cases), std::end(cases), exact);
  if (!std::any_of(std::begin(cases), std::end(cases), holds))
    throw std::invalid_argument("--case " + options.only + ": no kernel case by that name");
  for (const Case& c : cases) {
    if (!(any_exact ? exact(c) : holds(c))) continue;
    char line[128];
    std::snprintf(line, sizeof line, "%s: %.3g collisions/s\n", c.name, collisions_per_second(c));
    out << line << std::flush;
  }
}

}  // namespace bench
