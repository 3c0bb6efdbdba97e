// The kernel's bits kept: each drive law, smooth and rough, run a fixed number of collisions from
// a fixed seed, its state hashed bit for bit and compared with the hash the kernel gave before
// gravity was added (commit b5199d7). A change to the kernel that moves a single bit of a gas
// without gravity fails here; one that is meant to must say so and take new hashes.
#include <gtest/gtest.h>

#include <bit>
#include <cstdint>
#include <cstdio>
#include <string>

#include "sim/drive.h"
#include "sim/kernel.h"

namespace {

// FNV-1a over the 64-bit patterns of the numbers.
struct Hash {
  uint64_t h = 1469598103934665603ull;
  void add(double x) {
    const uint64_t w = std::bit_cast<uint64_t>(x);
    for (int k = 0; k < 8; ++k) h = (h ^ ((w >> (8 * k)) & 0xff)) * 1099511628211ull;
  }
  void add(const sim::Vec3& v) { add(v.x()), add(v.y()), add(v.z()); }
};

uint64_t run_hash(sim::Law law, bool rough) {
  sim::GasParams gas;
  gas.n = 300;
  gas.e = 0.85;
  gas.seed = 11;
  sim::DriveParams drive;
  drive.law = law;
  drive.amplitude = 1.0;
  drive.period = 4.0;
  drive.asymmetry = 0.3;
  drive.e_wall = law == sim::Law::Static ? 1.0 : 0.9;
  if (rough) gas.rough.beta = 0.4, gas.rough.beta_wall = -0.2;
  sim::Kernel k(gas, sim::make_wall_law(drive, gas.box.z()));
  k.run({20000, sim::kInf, UINT64_MAX});
  const sim::Frame f = k.frame();
  Hash h;
  h.add(f.time);
  for (const sim::Vec3& r : f.positions) h.add(r);
  for (const sim::Vec3& v : f.velocities) h.add(v);
  for (const sim::Vec3& w : f.angular_velocities) h.add(w);
  h.add(static_cast<double>(k.wall_events()));
  return h.h;
}

struct Kept {
  sim::Law law;
  bool rough;
  uint64_t hash;
};

TEST(KernelBits, EveryLawSmoothAndRoughWithoutGravityKeepsItsBits) {
  const Kept kept[] = {
      {sim::Law::Static, false, 0x1a06d4c0fbab0058ull},      {sim::Law::Static, true, 0xdcd0491a50fb4296ull},
      {sim::Law::Sawtooth, false, 0xf3ac244a3ad438b7ull},    {sim::Law::Sawtooth, true, 0xe48ac4e3a34ad855ull},
      {sim::Law::Biparabolic, false, 0x42117b5972c0bb91ull}, {sim::Law::Biparabolic, true, 0xe5cb61fb9617ff85ull},
      {sim::Law::Sine, false, 0xcdf6b5b9ed20d025ull},        {sim::Law::Sine, true, 0xfd0e806d1bbe51c1ull},
      {sim::Law::Thermal, false, 0xcbe161f0eb7746f2ull},     {sim::Law::Thermal, true, 0x69db33af2f17a2fcull},
  };
  for (const Kept& k : kept) {
    const uint64_t h = run_hash(k.law, k.rough);
    char text[40];
    std::snprintf(text, sizeof text, "0x%016llxull", static_cast<unsigned long long>(h));
    EXPECT_EQ(h, k.hash) << sim::law_name(k.law) << (k.rough ? " rough" : " smooth") << ": " << text;
  }
}

}  // namespace
