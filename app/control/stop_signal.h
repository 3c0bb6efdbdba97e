// Ctrl-C (SIGINT) and SIGTERM (what Slurm sends at a job's time limit, before SIGKILL) as a flag
// that long work looks at between two steps (chunks of kernel work, frames of a movie), so that
// it stops within a second with its files valid or gone; the previous handlers come back after.
#pragma once

#include <atomic>

namespace app {

class StopSignalGuard {
 public:
  StopSignalGuard();  // clears the flag and catches both signals
  ~StopSignalGuard();
  StopSignalGuard(const StopSignalGuard&) = delete;
  StopSignalGuard& operator=(const StopSignalGuard&) = delete;

  // Set once either signal came.
  static const std::atomic<bool>& stopped();
  // The exit code of work stopped by a signal: 128 + its number (130 for Ctrl-C, 143 for SIGTERM).
  static int exit_code();

 private:
  void (*previous_int_)(int);
  void (*previous_term_)(int);
};

}  // namespace app
