#include "app/control/test_kill.h"

#include <csignal>
#include <cstdio>
#include <cstdlib>
#include <string>

namespace app::test_kill {
namespace {

struct Plan {
  enum Kind { None, Checkpoint, Collisions } kind = None;
  uint64_t at = 0;
  std::vector<const sim::Kernel*> kernels;
};

// The plan read from the environment once.
Plan& plan() {
  static Plan p = [] {
    Plan out;
    const char* s = std::getenv("VIBROBOX_TEST_KILL");
    if (!s || !*s) return out;
    const std::string v = s;
    const auto colon = v.find(':');
    const std::string kind = v.substr(0, colon);
    char* end = nullptr;
    const char* number = colon == std::string::npos ? "" : v.c_str() + colon + 1;
    out.at = std::strtoull(number, &end, 10);
    if (colon == std::string::npos || end == number || *end || (kind != "checkpoint" && kind != "collisions")) {
      std::fprintf(stderr, "vibrobox: VIBROBOX_TEST_KILL = \"%s\": expected checkpoint:K or collisions:C\n", s);
      std::exit(1);
    }
    out.kind = kind == "checkpoint" ? Plan::Checkpoint : Plan::Collisions;
    return out;
  }();
  return p;
}

[[noreturn]] void die() {
  std::fflush(nullptr);
  std::raise(SIGKILL);
  std::abort();  // not reached
}

}  // namespace

void watch(std::vector<const sim::Kernel*> kernels) { plan().kernels = std::move(kernels); }

void poll() {
  Plan& p = plan();
  if (p.kind != Plan::Collisions) return;
  uint64_t made = 0;
  for (const sim::Kernel* k : p.kernels) made += k->collisions();
  if (made >= p.at) die();
}

void after_checkpoint(int64_t serial) {
  const Plan& p = plan();
  if (p.kind == Plan::Checkpoint && serial >= 0 && static_cast<uint64_t>(serial) == p.at) die();
}

}  // namespace app::test_kill
