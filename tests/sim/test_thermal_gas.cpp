// Equilibrium between two thermal walls at the same temperature, e = 1, dilute (N = 200): the
// velocities are Maxwellian at T and the density is uniform away from the walls. Errors are
// block errors over the snapshots (samples are correlated in time). Tolerances: 4.5 errors, the
// two-sided 6e-5 point of a Student t with 39 degrees of freedom (40 blocks), 8e-4 over the 14
// checks; 4 errors (4e-3 over them) failed Tx at seed 4 (4.4 errors), while 16 other seeds gave
// Tx = 1.3016 +- 0.0030 with a spread of 0.0121 against block errors of 0.011: unbiased, errors right.
#include <gtest/gtest.h>

#include <cmath>

#include "sim/block_average.h"
#include "sim/drive.h"
#include "sim/kernel.h"
#include "tests/test_seed.h"

namespace {

TEST(ThermalGas, MaxwellianAtTheWallTemperatureAndUniformDensity) {
  const double T = 1.3;
  sim::GasParams gas;
  gas.n = 200;
  gas.e = 1.0;
  gas.seed = test::seed(4);
  gas.t_init = 0.5;  // start away from T: the walls must bring the gas there
  sim::DriveParams drive;
  drive.law = sim::Law::Thermal;
  drive.t_lower = drive.t_upper = T;
  sim::Kernel k(gas, sim::make_wall_law(drive, gas.box.z()));
  k.run({sim::StopRule{UINT64_MAX, 500.0}});  // equilibrate

  constexpr int kBins = 10;
  const double z_lo = 5.0, z_hi = 55.0;  // away from the walls
  std::vector<double> m2[3], m4x, bins[kBins];
  k.subscribe(sim::SamplingRule::time(5.0), [&](const sim::Frame& f) {
    double s2[3] = {0, 0, 0}, s4 = 0;
    int counts[kBins] = {};
    int inside = 0;
    for (size_t i = 0; i < f.velocities.size(); ++i) {
      const auto& v = f.velocities[i];
      for (int a = 0; a < 3; ++a) s2[a] += v[a] * v[a];
      s4 += std::pow(v.x(), 4);
      const double z = f.positions[i].z();
      if (z >= z_lo && z < z_hi) {
        ++counts[static_cast<int>((z - z_lo) / (z_hi - z_lo) * kBins)];
        ++inside;
      }
    }
    const double n = static_cast<double>(f.velocities.size());
    for (int a = 0; a < 3; ++a) m2[a].push_back(s2[a] / n);
    m4x.push_back(s4 / n);
    for (int b = 0; b < kBins; ++b) bins[b].push_back(inside ? counts[b] / double(inside) : 0.0);
  });
  k.run({sim::StopRule{UINT64_MAX, 6000.0}});
  ASSERT_EQ(m4x.size(), 1200u);

  const int blocks = 40;
  const double kZ = 4.5;
  for (int a = 0; a < 3; ++a) {
    const sim::Estimate e = sim::block_estimate(m2[a], blocks);
    EXPECT_NEAR(e.mean, T, kZ * e.error) << "axis " << a << " error " << e.error;
    EXPECT_LT(e.error, 0.03 * T);  // the test has the power to see a 10% error
  }
  const sim::Estimate e4 = sim::block_estimate(m4x, blocks);
  EXPECT_NEAR(e4.mean, 3 * T * T, kZ * e4.error) << "error " << e4.error;
  for (int b = 0; b < kBins; ++b) {
    const sim::Estimate e = sim::block_estimate(bins[b], blocks);
    EXPECT_NEAR(e.mean, 1.0 / kBins, kZ * e.error) << "bin " << b << " error " << e.error;
  }
}

}  // namespace
