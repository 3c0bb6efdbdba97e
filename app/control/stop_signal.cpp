#include "app/control/stop_signal.h"

#include <csignal>

namespace app {
namespace {

std::atomic<bool> stopped_flag{false};
std::atomic<int> stop_number{0};

extern "C" void on_stop_signal(int sig) {
  stop_number = sig;
  stopped_flag = true;
}

}  // namespace

StopSignalGuard::StopSignalGuard()
    : previous_int_(std::signal(SIGINT, on_stop_signal)), previous_term_(std::signal(SIGTERM, on_stop_signal)) {
  stopped_flag = false;
  stop_number = 0;
}

StopSignalGuard::~StopSignalGuard() {
  std::signal(SIGINT, previous_int_);
  std::signal(SIGTERM, previous_term_);
}

const std::atomic<bool>& StopSignalGuard::stopped() { return stopped_flag; }

int StopSignalGuard::exit_code() { return 128 + (stop_number ? stop_number.load() : SIGINT); }

}  // namespace app
