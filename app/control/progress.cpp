#include "app/control/progress.h"

#include <unistd.h>

#include <algorithm>
#include <cmath>
#include <cstdio>

namespace app {

void log(bool quiet, const std::string& line) {
  if (!quiet) std::fprintf(stderr, "%s\n", line.c_str());
}
namespace {

std::string format_seconds(double s) {
  char buf[32];
  if (s < 60) std::snprintf(buf, sizeof buf, "%.0fs", s);
  else std::snprintf(buf, sizeof buf, "%dm%02ds", static_cast<int>(s / 60), static_cast<int>(s) % 60);
  return buf;
}

}  // namespace

Progress::Progress(std::string label, double total, bool quiet)
    : label_(std::move(label)), total_(total), quiet_(quiet), tty_(isatty(2) == 1),
      start_(std::chrono::steady_clock::now()), last_draw_(start_) {}

Progress::~Progress() {
  if (!finished_ && tty_ && !quiet_) std::fputc('\n', stderr);
}

void Progress::update(double done) {
  if (quiet_ || !(total_ > 0)) return;
  const double f = std::clamp(done / total_, 0.0, 1.0);
  const auto now = std::chrono::steady_clock::now();
  const double elapsed = std::chrono::duration<double>(now - start_).count();
  const std::string eta = f > 0 ? format_seconds(elapsed * (1 - f) / f) : "?";
  if (tty_) {
    if (now - last_draw_ < std::chrono::milliseconds(100) && f < 1) return;
    last_draw_ = now;
    const int width = 30, filled = static_cast<int>(f * width);
    std::fprintf(stderr, "\r%s [%.*s%*s] %3.0f%% ETA %s ", label_.c_str(), filled,
                 "##############################", width - filled, "", 100 * f, eta.c_str());
  } else {
    const int decile = static_cast<int>(std::floor(f * 10));
    if (decile == last_decile_) return;
    last_decile_ = decile;
    std::fprintf(stderr, "%s: %3d%% (%s elapsed, ETA %s)\n", label_.c_str(), decile * 10,
                 format_seconds(elapsed).c_str(), eta.c_str());
  }
  std::fflush(stderr);
}

void Progress::finish() {
  update(total_);
  if (tty_ && !quiet_ && !finished_) std::fputc('\n', stderr);
  finished_ = true;
}

}  // namespace app
