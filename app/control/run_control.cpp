#include "app/control/run_control.h"

#include "app/control/test_kill.h"
#include "app/scene/text.h"

namespace app {

bool run_until(sim::Kernel& k, double t, const std::atomic<bool>& interrupted, size_t cell) {
  try {
    while (t > k.time()) {
      test_kill::poll();
      if (interrupted) return false;
      if (k.run({UINT64_MAX, t - k.time(), kChunkWork}) == sim::RunEnd::Time) break;
    }
    test_kill::poll();  // the look after the last chunk
  } catch (const sim::StallError& e) {
    throw CellStallError(e, cell);
  }
  return !interrupted;
}

std::string stall_message(const sim::StallError& e, const CellScene& cell, bool warming_up) {
  const sim::Stall& s = e.stall();
  std::string hint;
  if (s.kind == sim::Stall::Kind::NoCollisions) {
    hint = warming_up ? "run.warmup = " + (cell.run.warmup_auto ? std::string("\"auto\"") : std::to_string(cell.run.warmup)) +
                            " counts ball-ball collisions: set run.warmup = 0, or give the gas collisions"
                      : "run.collisions = " + std::to_string(cell.run.collisions) +
                            " cannot be reached: run on time instead (run.time, with run.collisions = 0)";
  } else if (s.kind == sim::Stall::Kind::Resolution) {
    hint = "gas.T_init = " + fmt("%g", cell.gas.t_init) +
           ": a ball this slow reaches the wall only " + fmt("%.3g", s.span / cell.drive.period) +
           " periods of drive.period = " + fmt("%g", cell.drive.period) +
           " ahead, past what double precision resolves: a warmer gas (gas.T_init) brings its "
           "contacts within it";
  } else if (s.kind == sim::Stall::Kind::Ride) {
    hint = "gas.wall_rest_speed = " + fmt("%g", cell.gas.wall_rest_speed) +
           " is too small for the wall's acceleration (a ride takes about the change of the wall's speed over "
           "twice it in hops); a larger gas.wall_rest_speed (default 1e-3 V_e) makes the hops higher and fewer";
  } else if (s.cornered() && cell.gas.rough.beta_side > -1.0) {
    hint = "gas.beta_side = " + fmt("%g", cell.gas.rough.beta_side) +
           ": a rough side wall turns the bounce off it into the z wall and back; smooth side walls "
           "(gas.beta_side = -1, the default) end it";
  } else if (s.collisions >= s.wall_hits) {
    hint = "gas.tc = " + fmt("%g", cell.gas.tc) +
           ": the TC model (gas.tc > 0, default 1e-6) makes such collisions elastic and ends the collapse";
  } else {
    hint = "gas.wall_rest_speed = " + fmt("%g", cell.gas.wall_rest_speed) +
           ": a ball settles on the wall in ever smaller bounces; a larger gas.wall_rest_speed (default 1e-3 V_e) "
           "makes it ride the wall in hops of that speed";
  }
  return std::string(e.what()) + "; " + hint;
}

}  // namespace app
