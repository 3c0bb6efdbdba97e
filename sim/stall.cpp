#include "sim/stall.h"

#include <algorithm>
#include <cmath>
#include <cstdio>

namespace sim {
namespace {

std::string format(const char* f, double x) {
  char buf[64];
  std::snprintf(buf, sizeof buf, f, x);
  return buf;
}

}  // namespace

double ride_hops(double speed_range, double guard) {
  if (!(speed_range > 0.0)) return 0.0;  // fixed walls: no ride
  return guard > 0.0 ? speed_range / (2.0 * guard) : INFINITY;
}

uint32_t ride_cap(double speed_range, double guard) {
  const double cap = std::ceil(kRideMargin * ride_hops(speed_range, guard));
  if (!(cap < static_cast<double>(kRideHopsMax))) return kRideHopsMax;  // NaN too
  return std::max(kRideHopsMin, static_cast<uint32_t>(cap));
}

std::string describe(const Stall& s) {
  const std::string at = "t = " + format("%.10g", s.time);
  if (s.kind == Stall::Kind::Resolution) {
    const double step = std::nextafter(s.time, INFINITY) - s.time;
    return "a wall contact beyond the clock's resolution: a ball comes within the wall's reach "
           "only " +
           format("%.3g", s.span) + " ahead, at t = " + format("%.3g", s.time) +
           ", where one tick of the clock is " + format("%.3g", step);
  }
  if (s.kind == Stall::Kind::Ride)
    return "a ball resting on a wall hops too often to get through the drive: ball " +
           std::to_string(s.ball) + (s.wall == 0 ? " on the lower wall" : " on the upper wall") + " made " +
           std::to_string(s.events) + " resting-contact hops in a row (the watchdog's cap; a ride at this guard "
           "needs at most " + format("%.3g", s.ride_hops) + "), the last " + format("%.3g", s.hop) +
           " long (" + format("%.3g", s.hop / s.period) + " periods), " + at;
  if (s.kind == Stall::Kind::NoCollisions)
    return "no ball-ball collision in the last " + std::to_string(s.events) + " events (" + at + ", " +
           std::to_string(s.total_collisions) + " collisions so far): the balls no longer meet";
  std::string where = "ball " + std::to_string(s.ball);
  if (s.wall >= 0) where += s.wall == 0 ? " at the lower wall" : " at the upper wall";
  if (s.partner >= 0) where += " with ball " + std::to_string(s.partner);
  const std::string what = s.collisions >= s.wall_hits ? "inelastic collapse: ball-ball collisions ever closer in time"
                           : s.cornered() ? "a ball caught in a corner, bouncing between a z wall and a side wall"
                                          : "a ball bouncing ever lower on a wall";
  return "Zeno cascade (" + what + "): " + std::to_string(s.events) + " events within " +
         format("%.3g", s.span) + " of simulated time (" + std::to_string(s.collisions) + " ball-ball, " +
         std::to_string(s.wall_hits) + " wall" + (s.side_hits ? ", " + std::to_string(s.side_hits) + " side wall" : "") +
         "), " + where + ", " + at;
}

}  // namespace sim
