// Progress of long work on stderr: a bar on a terminal, a plain line every 10% otherwise,
// nothing with --quiet.
#pragma once

#include <chrono>
#include <string>

namespace app {

// One line of the run's log on stderr, unless quiet.
void log(bool quiet, const std::string& line);

class Progress {
 public:
  Progress(std::string label, double total, bool quiet);
  ~Progress();
  void update(double done);
  void finish();

 private:
  std::string label_;
  double total_;
  bool quiet_, tty_, finished_ = false;
  int last_decile_ = -1;
  std::chrono::steady_clock::time_point start_, last_draw_;
};

}  // namespace app
