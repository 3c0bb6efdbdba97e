// How the app drives a kernel so that every run ends: work in bounded chunks (a stop signal is
// seen between two, within a fraction of a second whatever the gas does), and the kernel's
// watchdog (sim/stall.h) turned into one message naming the scene key that changes it.
#pragma once

#include <atomic>
#include <cstdint>
#include <string>

#include "app/scene/scene.h"
#include "sim/kernel.h"

namespace app {

// Kernel work (events; frames count by their size) between two looks at the stop signal: about
// a tenth of a second on this machine kind.
inline constexpr uint64_t kChunkWork = uint64_t{1} << 21;

// A stall seen in one cell of a scene.
class CellStallError : public sim::StallError {
 public:
  CellStallError(const sim::StallError& e, size_t cell) : sim::StallError(e), cell_(cell) {}
  size_t cell() const { return cell_; }

 private:
  size_t cell_;
};

// Runs cell `cell`'s kernel on to absolute time t in chunks; false when interrupted first.
// Throws CellStallError.
bool run_until(sim::Kernel& k, double t, const std::atomic<bool>& interrupted, size_t cell);

// The stall, what the scene did to cause it and the key that changes it, as one sentence.
std::string stall_message(const sim::StallError& e, const CellScene& cell, bool warming_up);

}  // namespace app
