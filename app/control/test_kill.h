// VIBROBOX_TEST_KILL: a run that kills itself (SIGKILL) at a chosen, reproducible point, so that
// the resume tests (tests/app/run/test_resume_table.py) can cut a run where they mean to:
//   "checkpoint:K"   right after checkpoint K is written;
//   "collisions:C"   at the first look between two chunks of work once the cells' kernels have
//                    made C ball-ball collisions together (warm-up included).
// Unset (every user's run), the looks cost one branch. A malformed value is refused at the first
// look, with exit 1, so that a test cannot pass on a kill that never comes.
#pragma once

#include <cstdint>
#include <vector>

#include "sim/kernel.h"

namespace app::test_kill {

// The cells whose collisions "collisions:C" counts.
void watch(std::vector<const sim::Kernel*> kernels);

// A look between two chunks of work: kills the process once the cells reach C collisions.
void poll();

// Kills the process when checkpoint `serial` is the one "checkpoint:K" names.
void after_checkpoint(int64_t serial);

}  // namespace app::test_kill
