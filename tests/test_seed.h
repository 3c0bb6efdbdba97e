// The seed of a statistical physics test: its own fixed one, or VIBROBOX_TEST_SEED's (plus the
// test's own, so that tests stay independent) when scripts/seeds.sh runs the physics tests over
// many seeds. CI runs each test at its fixed seed.
#pragma once

#include <cstdint>
#include <cstdlib>

namespace test {

inline uint64_t seed(uint64_t fixed) {
  const char* s = std::getenv("VIBROBOX_TEST_SEED");
  return s && *s ? fixed + 1000 * std::strtoull(s, nullptr, 10) : fixed;
}

}  // namespace test
