// Collisions per second of the kernel on the cases the issue names: the paper's ST Sym drive at
// e = 0.8 for N = 1200 and 4500, and N = 4500 elastic between static walls.
#include <algorithm>
#include <chrono>
#include <cstdio>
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
  double beta = -1.0;  // above -1: rough spheres (sim/rough.h)
};

double median(std::vector<double> x) {
  std::sort(x.begin(), x.end());
  return x[x.size() / 2];
}

double collisions_per_second(const Case& c, int repeats) {
  sim::GasParams gas;
  gas.n = c.n;
  gas.e = c.e;
  gas.seed = 7;
  gas.rough.beta = c.beta;
  sim::DriveParams drive;
  drive.law = sim::law_from_name(c.law);
  std::vector<double> rates;
  for (int r = 0; r < repeats; ++r) {
    sim::Kernel k(gas, sim::make_wall_law(drive, gas.box.z()));
    k.run({static_cast<uint64_t>(10 * c.n)});  // leave the initial transient
    const uint64_t count = 200ULL * c.n;
    const auto t0 = std::chrono::steady_clock::now();
    k.run({count});
    const double s = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
    rates.push_back(count / s);
  }
  return median(rates);
}

}  // namespace

void kernel(std::ostream& out) {
  const Case cases[] = {{"kernel.sawtooth_e0.8_N1200", "sawtooth", 1200, 0.8},
                        {"kernel.sawtooth_e0.8_N4500", "sawtooth", 4500, 0.8},
                        {"kernel.static_e1_N4500", "static", 4500, 1.0},
                        {"kernel.rough_sawtooth_e0.8_beta0.5_N4500", "sawtooth", 4500, 0.8, 0.5}};
  for (const Case& c : cases) {
    char line[128];
    std::snprintf(line, sizeof line, "%s: %.3g collisions/s\n", c.name, collisions_per_second(c, 5));
    out << line << std::flush;
  }
}

}  // namespace bench
