#include "sim/kernel.h"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <span>
#include <stdexcept>
#include <string>

#include "sim/initial_state.h"
#include "sim/line_trace.h"
#include "sim/jittered_wall.h"
#include "sim/thermal_wall.h"

namespace sim {
namespace {

constexpr double kMinCell = 1.0 + 1e-6;  // cells a little over one diameter: fewest pair tests
constexpr int kRebasePeriods = 64;

// At most this many cells, and 8 per ball: a huge cell of few balls gets larger cells (any size
// over one diameter is exact) instead of a grid that does not fit in memory.
constexpr double kMaxCells = 1 << 23;

// The number of cells of side `size` along the extent (without the ghost layers).
double cell_count(const Vec3& extent, double size) {
  double n = 1.0;
  for (int a = 0; a < 3; ++a) n *= std::max(1.0, std::floor(extent[a] / size));
  return n;
}

CellGrid make_grid(const Vec3& box, double reach, int balls) {
  const Vec3 extent(box.x(), box.y(), box.z() + 2.0 * reach);
  const double cap = std::max(kMaxCells, 8.0 * balls);
  double size = kMinCell;
  // Grow the cells from the size that would give `cap` cubes until the count fits.
  if (cell_count(extent, size) > cap) size = std::max(size, std::cbrt(extent.prod() / cap));
  while (cell_count(extent, size) > cap) size *= 1.01;
  return CellGrid(Vec3(0.0, 0.0, -reach), extent, size);
}

// Three standard normals as a vector, drawn z, then y, then x. Written out because C++ leaves the
// order of a call's arguments open: Vec3(normal(), normal(), normal()) drew them right to left
// under GCC and would left to right under Clang. This is GCC's order, so seeds keep their gases.
Vec3 normal_vector(Rng& rng) {
  const double z = rng.normal(), y = rng.normal(), x = rng.normal();
  return Vec3(x, y, z);
}


// The drive's law, under g-jitter seen from the frame that falls with it.
std::unique_ptr<WallLaw> with_jitter(std::unique_ptr<WallLaw> law, const std::vector<Tone>& tones) {
  if (tones.empty()) return law;
  return std::make_unique<Jittered>(std::move(law), Jitter(tones));
}

}  // namespace

Kernel::Kernel(const GasParams& gas, std::unique_ptr<WallLaw> law)
    : gas_(gas), law_(with_jitter(std::move(law), gas.jitter)), rng_(gas.seed), grid_(make_grid(gas.box, law_->reach(), gas.n)) {
  if (gas.n < 1) throw std::invalid_argument("the gas needs at least one ball");
  if (!(gas.e > 0.0 && gas.e <= 1.0)) throw std::invalid_argument("restitution e must be in (0, 1]");
  for (double beta : {gas.rough.beta, gas.rough.beta_wall, gas.rough.beta_side})
    if (!(beta >= -1.0 && beta <= 1.0)) throw std::invalid_argument("tangential restitution beta must be in [-1, 1]");
  if (!(gas.rough.q > 0.0 && gas.rough.q <= 1.0)) throw std::invalid_argument("inertia_q must be in (0, 1]");
  if (!std::isfinite(gas.gravity)) throw std::invalid_argument("gravity must be finite");
  thermal_ = dynamic_cast<const ThermalWalls*>(&law_->drive());
  jittered_ = !gas.jitter.empty();
  // Local time starts within the first period; epoch_ holds the whole periods.
  const double period = law_->period();
  epoch_ = std::floor(gas.t_start / period) * period;
  now_ = gas.t_start - epoch_;
  law_->set_epoch(epoch_);
  rebase_after_ = kRebasePeriods * period;
  // The watchdog's spacing: 1e-12 of the time a ball at the scene's speed scale takes to cross
  // one diameter. Real gases, even the densest, space their events far wider on average; a Zeno
  // cascade goes below any spacing.
  const double v_ref = std::max({std::sqrt(gas.t_init), 4.0 * law_->reach() / period, 1e-300});
  stall_dt_ = 1e-12 / v_ref;
  // The most hops a ride may make: a few times what the wall's speed range allows at this guard.
  ride_cap_ = ride_cap(ride_range(), gas.wall_rest_speed);
  // Which z layers of cells a moving wall can reach.
  const int nz = grid_.real_cells(2) + 2;
  near_lo_.assign(nz, 0);
  near_hi_.assign(nz, 0);
  const double reach = law_->reach(), lo = law_->contact().lo, hi = law_->contact().hi;
  for (int iz = 1; iz < nz - 1; ++iz) {
    near_lo_[iz] = grid_.lower_edge(2, iz) <= lo + reach + 1e-9;
    near_hi_[iz] = grid_.lower_edge(2, iz + 1) >= hi - reach - 1e-9;
  }
  place_balls(gas);
}

void Kernel::place_balls(const GasParams& gas) {
  const auto positions = random_positions(gas.box, law_->offset(now_), gas.n, rng_);
  const double sigma = std::sqrt(gas.t_init);
  balls_.resize(gas.n);
  for (int i = 0; i < gas.n; ++i) {
    Ball& b = balls_[i];
    b.r = positions[i];
    b.t = now_;
    b.v = normal_vector(rng_) * sigma;  // in the cell's frame: under jitter, less the frame's speed
    if (jittered_) b.v.z() -= law_->lab_shift_rate(now_);
    b.count = 0;
    b.rest = 0;
  }
  // Rough gases: angular velocities at the same temperature, each component of variance T / I
  // (drawn after every translation, so that a smooth gas's numbers are unchanged).
  if (gas.rough.any()) {
    const double spin_sigma = std::sqrt(gas.t_init / gas.rough.inertia());
    omega_.resize(gas.n);
    for (Vec3& w : omega_) w = normal_vector(rng_) * spin_sigma;
    orient_.assign(gas.n, Eigen::Quaterniond::Identity());
    orient_t_.assign(gas.n, now_);
  }
  reset_events();
}

void Kernel::spin(std::span<const Vec3> w) {
  if (!rough()) throw std::logic_error("spin: a smooth gas keeps no angular velocities");
  if (w.size() != omega_.size()) throw std::invalid_argument("spin: need one angular velocity per ball");
  for (int i = 0; i < size(); ++i) {
    turn(i);
    omega_[i] = w[i];
  }
}

void Kernel::turn(int i) {
  orient_[i] = spun(orient_[i], omega_[i], now_ - orient_t_[i]);
  orient_t_[i] = now_;
}

void Kernel::reset_events() {
  const int n = size();
  cand_.assign(n, Candidate{});
  cross_t_.assign(n, kInf);
  last_collision_.assign(n, -kInf);
  ride_.assign(n, 0);
  cross_dir_.assign(n, -1);
  grid_.clear(n);
  for (int i = 0; i < n; ++i) grid_.insert(i, grid_.cell_of(balls_[i].r));
  queue_.reset(n);
  for (int i = 0; i < n; ++i) {
    full_scan(i);
    push(i);
  }
}

void Kernel::place(std::span<const Vec3> positions, std::span<const Vec3> velocities) {
  if (positions.size() != balls_.size() || velocities.size() != balls_.size())
    throw std::invalid_argument("place: need one position and one velocity per ball");
  for (size_t i = 0; i < balls_.size(); ++i) {
    balls_[i].r = positions[i];  // given in the cell's frame
    balls_[i].v = velocities[i];
    if (jittered_) {
      balls_[i].r.z() -= law_->lab_shift(now_);
      balls_[i].v.z() -= law_->lab_shift_rate(now_);
    }
    balls_[i].t = now_;
    balls_[i].rest = 0;
  }
  if (!all_inside(1e-12)) throw std::invalid_argument("place: a ball is outside the cell");
  reset_events();
  if (size() > 1 && min_pair_distance() < 1.0 - 1e-12) throw std::invalid_argument("place: balls overlap");
}

double Kernel::time() const { return epoch_ + now_; }

double Kernel::ride_range() const {
  // A ball riding a wall in hops follows the change of the wall's speed over a period, and under
  // gravity also what gravity takes from it meanwhile.
  return law_->speed_range() + std::abs(gas_.gravity) * law_->period();
}

void Kernel::advance(int i) {
  trace::touch(trace::Array::Ball, i);
  Ball& b = balls_[i];
  const double dt = now_ - b.t;
  if (gas_.gravity == 0.0) {
    b.r += b.v * dt;
  } else {
    b.r = flown(b, dt);
    b.v = speed_after(b, dt);
  }
  b.t = now_;
}

bool Kernel::valid(const Candidate& c) const {
  if (c.kind == Kind::Pair) trace::touch(trace::Array::Ball, c.partner);
  return c.kind != Kind::Pair || balls_[c.partner].count == c.partner_count;
}

void Kernel::subscribe(const SamplingRule& rule, Subscriber subscriber) {
  Subscription s{rule, std::move(subscriber)};
  switch (rule.kind) {
    case SamplingRule::Kind::Collisions:
      if (rule.every == 0) throw std::invalid_argument("sampling every 0 collisions");
      s.next_collision = collisions_ + rule.every;
      break;
    case SamplingRule::Kind::Time:
      if (!(rule.dt >= 0.0) || (rule.dt == 0.0 && rule.limit != 1))
        throw std::invalid_argument("sampling interval must be positive");
      s.origin = now_ + rule.dt;
      s.step = rule.dt;
      break;
    case SamplingRule::Kind::Phase: {
      double d = rule.phase - law_->phase(now_);
      if (d < 0.0) d += 1.0;
      s.origin = now_ + d * law_->period();
      s.step = law_->period();
      break;
    }
  }
  subs_.push_back(std::move(s));
  update_schedule();
}

void Kernel::update_schedule() {
  next_sample_ = -1;
  next_sample_time_ = kInf;
  next_collision_sample_ = UINT64_MAX;
  for (size_t k = 0; k < subs_.size(); ++k) {
    const Subscription& s = subs_[k];
    if (s.next_time() < next_sample_time_) next_sample_time_ = s.next_time(), next_sample_ = static_cast<int>(k);
    if (s.rule.kind == SamplingRule::Kind::Collisions && !s.done())
      next_collision_sample_ = std::min(next_collision_sample_, s.next_collision);
  }
}

double Kernel::Subscription::next_time() const {
  if (done() || rule.kind == SamplingRule::Kind::Collisions) return kInf;
  return origin + static_cast<double>(k) * step;
}

RunEnd Kernel::run(const StopRule& stop) {
  const uint64_t end = stop.collisions > UINT64_MAX - collisions_ ? UINT64_MAX
                                                                  : collisions_ + stop.collisions;
  stop_time_ = now_ + stop.time;
  // A collision count as the only goal: the watchdog stops a gas that no longer collides.
  const bool needs_collisions = stop.collisions != UINT64_MAX && stop.time == kInf;
  const uint64_t frame_work = 1 + balls_.size() / 4;
  uint64_t work = 0;
  RunEnd why = RunEnd::Collisions;
  while (true) {
    if (collisions_ >= end) break;
    if (work >= stop.work) {
      why = RunEnd::Work;
      break;
    }
    // The earliest time-sampled frame due, if any, comes before the next event.
    trace::touch(trace::Array::QueueNode, 1);
    const int i = queue_.top();
    const double t_event = queue_.top_key();  // the root's copy: no load of the leaf
    if (next_sample_ >= 0 && next_sample_time_ <= t_event && next_sample_time_ <= stop_time_) {
      now_ = std::max(now_, next_sample_time_);
      Subscription& due = subs_[next_sample_];
      emit(due);
      ++due.k;
      update_schedule();
      work += frame_work;
      continue;
    }
    if (t_event == kInf && stop_time_ == kInf) {
      if (needs_collisions) stalled(Stall::Kind::NoCollisions, -1);  // nothing will ever move again
      why = RunEnd::Time;  // nothing will happen, ever: the end of time is reached at once
      break;
    }
    if (stop_time_ <= t_event) {
      now_ = std::max(now_, stop_time_);
      why = RunEnd::Time;
      break;
    }
    // Invariant: events never go back in time beyond rounding.
    if (t_event < now_ - 1e-9 * (1.0 + std::abs(now_)))
      throw std::logic_error("event scheduled in the past (t = " + std::to_string(t_event) +
                             ", now = " + std::to_string(now_) + ")");
    // An event far ahead (a slow ball's long flight): the clock is shifted to it first, so that
    // what the event predicts is reckoned at a small local time, to full resolution (at 2.7e14
    // one tick is 0.03: a ball thrown off a thermal wall met its neighbour a tick late, overlapping).
    if (t_event > rebase_after_) {
      rebase(t_event);
      continue;
    }
    watch(i, t_event, needs_collisions);
    now_ = std::max(now_, t_event);
    dispatch(i);
    ++events_;
    ++work;
    if (now_ > rebase_after_) rebase(now_);
  }
  stop_time_ = kInf;
  return why;
}

void Kernel::watch(int i, double t_event, bool needs_collisions) {
  // A Zeno cascade: kZenoEvents events in a row, each within stall_dt_ of the one before.
  if (t_event - now_ < stall_dt_) {
    if (streak_ == 0) streak_start_ = now_, streak_collisions_ = streak_walls_ = streak_sides_ = 0;
    if (++streak_ >= kZenoEvents) stalled(Stall::Kind::Zeno, i);
  } else {
    streak_ = 0;
  }
  // A collision count that cannot be reached: kNoCollisionEvents events without a collision.
  if (++since_collision_ >= kNoCollisionEvents && needs_collisions) stalled(Stall::Kind::NoCollisions, i);
}

void Kernel::stalled(Stall::Kind kind, int i, double hop) {
  Stall s;
  s.kind = kind;
  s.time = time();
  s.total_collisions = collisions_;
  if (kind == Stall::Kind::Zeno) {
    s.events = streak_, s.span = now_ - streak_start_;
    s.collisions = streak_collisions_, s.wall_hits = streak_walls_, s.side_hits = streak_sides_;
  } else if (kind == Stall::Kind::Ride) {
    s.events = ride_cap_, s.period = law_->period(), s.hop = hop;
    s.ride_hops = ride_hops(ride_range(), gas_.wall_rest_speed);
  } else {
    s.events = since_collision_;
  }
  if (i >= 0) {
    s.ball = i;
    const Candidate& c = cand_[i];
    if (c.t < cross_t_[i] && c.kind == Kind::Pair) s.partner = c.partner;
    if (c.t < cross_t_[i] && c.kind == Kind::ZWall) s.wall = c.partner;
  }
  throw StallError(s);
}

void Kernel::dispatch(int i) {
  trace::touch(trace::Array::CrossTime, i), trace::touch(trace::Array::Candidate, i);
  if (cross_t_[i] <= cand_[i].t) {
    cross(i);
    return;
  }
  const Candidate c = cand_[i];
  if (!valid(c)) {  // the partner moved on since this was predicted
    ++counters_.stale;
    full_scan(i);
    push(i);
    return;
  }
  if (c.kind == Kind::Recheck) {  // nothing happens to the ball: its searches go on from here
    ++counters_.rechecks;
    advance(i);
    full_scan(i);
    push(i);
    return;
  }
  if (c.kind == Kind::Pair) {
    pair_collision(i, c.partner);
    if (collisions_ == next_collision_sample_) {
      for (auto& s : subs_)
        if (s.rule.kind == SamplingRule::Kind::Collisions && collisions_ == s.next_collision && !s.done()) {
          emit(s);
          s.next_collision += s.rule.every;
        }
      update_schedule();
    }
  } else {
    wall_event(i, c);
  }
}

void Kernel::pair_collision(int i, int j) {
  advance(i);
  advance(j);
  Ball& a = balls_[i];
  Ball& b = balls_[j];
  const Vec3 dr = a.r - b.r;
  const double d2 = dr.squaredNorm();
  if (d2 < 1.0 - kOverlapTol)
    throw std::logic_error("overlap at collision: balls " + std::to_string(i) + " and " +
                           std::to_string(j) + " at distance " + std::to_string(std::sqrt(d2)));
  // v1' = v1 - (1+e)/2 (g.n) n, v2' = v2 + (1+e)/2 (g.n) n.
  const Vec3 n = dr / std::sqrt(d2);
  // The TC model: elastic if either ball collided less than tc ago.
  double e = gas_.e;
  trace::touch(trace::Array::LastCollision, i), trace::touch(trace::Array::LastCollision, j);
  trace::touch(trace::Array::Ride, i), trace::touch(trace::Array::Ride, j);
  if (e < 1.0 && (now_ - last_collision_[i] < gas_.tc || now_ - last_collision_[j] < gas_.tc)) {
    e = 1.0;
    ++counters_.tc_elastic;
  }
  last_collision_[i] = last_collision_[j] = now_;
  ride_[i] = ride_[j] = 0;
  since_collision_ = 0;
  streak_collisions_ += streak_ > 0;
  CollisionRecord record;
  if (rough()) {
    // Rough: the contact points' relative velocity, normal and tangential (sim/rough.h).
    turn(i), turn(j);
    const Vec3 vi = a.v, vj = b.v;
    rough_pair(a.v, b.v, omega_[i], omega_[j], n, e, gas_.rough.beta, gas_.rough.q);
    if (observer_) record = {i, j, vi, vj, a.v, b.v, n};
  } else {
    const Vec3 dv = (0.5 * (1.0 + e) * (a.v - b.v).dot(n)) * n;
    if (observer_) record = {i, j, a.v, b.v, a.v - dv, b.v + dv, n};
    a.v -= dv;
    b.v += dv;
  }
  // Under gravity a ball can come to rest on another (on the floor): their contact closes with
  // no approach speed, forever at once. The guard makes them leave at least at wall_rest_speed
  // (equal and opposite kicks along the normal: momentum is kept), in hops of that speed.
  if (gas_.gravity != 0.0) {
    const double leaving = (a.v - b.v).dot(n);
    if (leaving < gas_.wall_rest_speed) {
      const Vec3 kick = (0.5 * (gas_.wall_rest_speed - leaving)) * n;
      a.v += kick;
      b.v -= kick;
      ++counters_.pair_guard;
      if (observer_) record.vi_after = a.v, record.vj_after = b.v;
    }
  }
  if (observer_) {
    if (jittered_) {  // in the cell's frame
      const double w = law_->lab_shift_rate(now_);
      for (Vec3* v : {&record.vi_before, &record.vj_before, &record.vi_after, &record.vj_after}) v->z() += w;
    }
    observer_(record);
  }
  lift(i), lift(j);  // a ball at rest that the collision gave a vertical speed falls again
  ++a.count;
  ++b.count;
  ++collisions_;
  full_scan(i);
  full_scan(j);
  push(i);
  push(j);
}

void Kernel::wall_event(int i, const Candidate& c) {
  const double since = now_ - balls_[i].t;  // since the ball's last event: a hop, when riding
  advance(i);
  Ball& b = balls_[i];
  // The ball's ride: guard-set hops on one z wall since its velocity last changed otherwise
  // (another wall, a side wall, a ball) or it last flew off (a flight over kRideFlight periods).
  // Hops on that wall the guard did not set (the rounding of hops too fine for the heights)
  // neither count nor end it. Signed: + lower wall, - upper wall.
  int32_t ride = 0;
  if (c.kind == Kind::SideWall) {
    const int axis = c.partner / 2;
    b.v[axis] = -b.v[axis];  // fixed specular side wall
    streak_sides_ += streak_ > 0;
    if (rough() && gas_.rough.beta_side > -1.0) {
      // Its normal into the gas: +axis on the low wall (partner even), -axis on the high one.
      Vec3 n = Vec3::Zero();
      n[axis] = c.partner % 2 == 0 ? 1.0 : -1.0;
      turn(i);
      rough_wall(b.v, omega_[i], n, gas_.rough.beta_side, gas_.rough.q);
    }
    lift(i);
  } else {
    const Side side = static_cast<Side>(c.partner);
    const int32_t sign = side == Side::Lower ? 1 : -1;
    const bool flew = since > kRideFlight * law_->period();
    ride = !flew && ride_[i] * sign > 0 ? ride_[i] : 0;  // a ride on this wall goes on
    check_inside(i, b.r, law_->offset(now_));
    law_->apply(b.v, now_, side, rng_);
    if (rough()) spin_at_wall(i, side);
    streak_walls_ += streak_ > 0;
    // The resting-contact guard (moving walls only, jittered ones too): leave at least at
    // wall_rest_speed. Not thermal walls: a re-emission draws a new speed, which ends any cascade.
    if (law_->reach() > 0.0 && !thermal_) {
      const double w = law_->speed(now_);
      const double leaving = side == Side::Lower ? b.v.z() - w : w - b.v.z();
      if (leaving < gas_.wall_rest_speed) {
        b.v.z() = side == Side::Lower ? w + gas_.wall_rest_speed : w - gas_.wall_rest_speed;
        ++counters_.wall_guard;
        ride += sign;
        // Its wall is the candidate's, still in cand_[i] (the next is predicted below).
        if (ride * sign >= static_cast<int32_t>(ride_cap_)) stalled(Stall::Kind::Ride, i, since);
      }
    }
    // Gravity towards a fixed wall: a ball leaving it slower than the guard stays on it, at rest.
    if (gas_.gravity != 0.0 && law_->reach() == 0.0 && !thermal_) {
      const bool toward = side == Side::Lower ? gas_.gravity < 0.0 : gas_.gravity > 0.0;
      const double leaving = side == Side::Lower ? b.v.z() : -b.v.z();
      if (toward && leaving < gas_.wall_rest_speed) come_to_rest(i, side);
    }
    if (wall_observer_) {
      Vec3 r = b.r, v = b.v;
      to_cell_frame(r, v, cell_shift(now_));
      wall_observer_(i, side, time(), v);
    }
  }
  trace::touch(trace::Array::Ride, i);
  ride_[i] = ride;
  ++b.count;
  ++wall_events_;
  full_scan(i);
  push(i);
}

void Kernel::come_to_rest(int i, Side side) {
  // On the contact plane exactly, not falling: gravity is held by the wall. It stays until a
  // collision gives it a vertical speed (lift); it slides freely along the wall meanwhile.
  Ball& b = balls_[i];
  b.v.z() = 0.0;
  b.r.z() = side == Side::Lower ? law_->contact().lo : law_->contact().hi;
  b.rest = side == Side::Lower ? 1 : 2;
  ++counters_.rests;
}

void Kernel::spin_at_wall(int i, Side side) {
  turn(i);
  if (thermal_) {
    // A thermal wall re-emits the spin as the translation: each component N(0, T_w / I).
    const double sigma = std::sqrt(thermal_->temperature(side) / gas_.rough.inertia());
    omega_[i] = normal_vector(rng_) * sigma;
  } else if (gas_.rough.beta_wall > -1.0) {
    rough_wall(balls_[i].v, omega_[i], Vec3(0, 0, side == Side::Lower ? 1.0 : -1.0), gas_.rough.beta_wall,
               gas_.rough.q);
  }
}

void Kernel::cross(int i) {
  ++counters_.crossings;
  advance(i);
  trace::touch(trace::Array::CrossDir, i);
  const int axis = cross_dir_[i] >> 1;
  const int dir = (cross_dir_[i] & 1) ? 1 : -1;
  const int cell = grid_.cell(i) + dir * grid_.stride(axis);
  grid_.remove(i);
  grid_.insert(i, cell);
  if (valid(cand_[i]))
    layer_scan(i, axis, dir);
  else
    full_scan(i);
  push(i);
}

void Kernel::emit(Subscription& s) {
  ++s.frames;
  const Frame f = frame();
  s.callback(f);
}

Frame Kernel::frame() {
  const int n = size();
  const double s = law_->offset(now_);
  const CellShift shift = cell_shift(now_);
  frame_r_.resize(n);
  frame_v_.resize(n);
  for (int i = 0; i < n; ++i) {
    frame_r_[i] = position_now(i);
    frame_v_[i] = velocity_now(i);
    check_inside(i, frame_r_[i], s);
    to_cell_frame(frame_r_[i], frame_v_[i], shift);
  }
  if (rough()) {
    frame_w_ = omega_;
    frame_q_.resize(n);
    for (int i = 0; i < n; ++i) frame_q_[i] = spun(orient_[i], omega_[i], now_ - orient_t_[i]);
  }
  Frame f;
  f.time = time();
  f.phase = law_->phase(now_);
  f.wall_offset = law().offset(now_);  // the cell's frame
  f.wall_speed = law().speed(now_);
  f.collisions = collisions_;
  f.wall_events = wall_events_;
  f.positions = frame_r_;
  f.velocities = frame_v_;
  if (rough()) f.angular_velocities = frame_w_, f.orientations = frame_q_;
  return f;
}

void Kernel::rebase(double t) {
  // Shift every time by whole periods, to bring t below one: the drive's phase is unchanged.
  const double period = law_->period();
  const double shift = std::floor(t / period) * period;
  if (shift <= 0.0) return;
  for (int i = 0; i < size(); ++i) {
    balls_[i].t -= shift;
    cand_[i].t -= shift;
    cross_t_[i] -= shift;
    last_collision_[i] -= shift;
  }
  for (double& t : orient_t_) t -= shift;
  queue_.shift(shift);
  streak_start_ -= shift;
  for (auto& s : subs_) s.origin -= shift;
  update_schedule();
  now_ -= shift;
  epoch_ += shift;
  law_->set_epoch(epoch_);
  stop_time_ -= shift;
}

double Kernel::kinetic_energy() const {
  double e = 0.0;
  const CellShift shift = cell_shift(now_);
  for (int i = 0; i < size(); ++i) e += 0.5 * cell_velocity(i, shift).squaredNorm();
  return e;
}

double Kernel::potential_energy() const {
  double e = 0.0;
  const double shift = cell_shift(now_).z;
  if (gas_.gravity != 0.0)
    for (int i = 0; i < size(); ++i) e -= gas_.gravity * (position_now(i).z() + shift);
  return e;
}

double Kernel::rotational_energy() const {
  double e = 0.0;
  for (const Vec3& w : omega_) e += 0.5 * gas_.rough.inertia() * w.squaredNorm();
  return e;
}

Vec3 Kernel::momentum() const {
  Vec3 p = Vec3::Zero();
  const CellShift shift = cell_shift(now_);
  for (int i = 0; i < size(); ++i) p += cell_velocity(i, shift);
  return p;
}

double Kernel::min_pair_distance() {
  double best = kInf;
  for (int i = 0; i < size(); ++i) {
    const Vec3 ri = position_now(i);
    for (int off : grid_.neighbours())
      for (int j = grid_.head(grid_.cell(i) + off); j >= 0; j = grid_.next(j))
        if (j > i) best = std::min(best, (ri - position_now(j)).norm());
  }
  return best;
}

void Kernel::check_inside(int i, const Vec3& r, double s) const {
  // Always on: a wall search that missed its contact lets a ball through the wall.
  const WallContact& wc = law_->contact();
  bool inside = r.z() >= s + wc.lo - kInsideTol && r.z() <= s + wc.hi + kInsideTol;
  for (int a = 0; a < 2; ++a)
    inside = inside && r[a] >= 0.5 - kInsideTol && r[a] <= gas_.box[a] - 0.5 + kInsideTol;
  if (inside) return;
  char text[200];
  std::snprintf(text, sizeof text,
                "ball %d is outside the cell at t = %.17g: (%.17g, %.17g, %.17g), wall offset %.17g",
                i, time(), r.x(), r.y(), r.z(), s);
  throw std::logic_error(text);
}

bool Kernel::all_inside(double tol) {
  for (int i = 0; i < size(); ++i) {
    const Vec3 r = position_now(i);
    for (int a = 0; a < 2; ++a)
      if (r[a] < 0.5 - tol || r[a] > gas_.box[a] - 0.5 + tol) return false;
    if (!law_->contains(r.z(), now_, tol)) return false;
  }
  return true;
}

}  // namespace sim
