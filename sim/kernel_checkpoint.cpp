// Saving and restoring the kernel's state exactly: every array the next events depend on, as it
// is (not recomputed: predictions made from other time stamps would round differently).
#include <bit>
#include <stdexcept>

#include "sim/kernel.h"

#include <cmath>

namespace sim {

void Kernel::save(Checkpoint& c, const std::string& p) const {
  const size_t n = balls_.size();
  c.put_int(p + "n", static_cast<int64_t>(n));
  // The clock, the counts and the generator.
  c.put(p + "clock", std::vector<double>{now_, epoch_, rebase_after_});
  c.put(
      p + "counts",
      std::vector<int64_t>{
          static_cast<int64_t>(collisions_), static_cast<int64_t>(wall_events_),
          static_cast<int64_t>(counters_.crossings), static_cast<int64_t>(counters_.stale),
          static_cast<int64_t>(counters_.full_scans), static_cast<int64_t>(counters_.layer_scans),
          static_cast<int64_t>(counters_.tc_elastic), static_cast<int64_t>(counters_.wall_guard)});
  // The watchdog's counts and the streak's start: a resumed run stalls where this one would.
  c.put(p + "watch", std::vector<int64_t>{static_cast<int64_t>(events_), static_cast<int64_t>(since_collision_),
                                          static_cast<int64_t>(streak_), static_cast<int64_t>(streak_collisions_),
                                          static_cast<int64_t>(streak_walls_)});
  c.put(p + "watch_time", std::vector<double>{streak_start_});
  c.put(p + "ride", std::vector<int64_t>(ride_.begin(), ride_.end()));
  std::vector<int64_t> rng;
  for (uint64_t w : rng_.save()) rng.push_back(std::bit_cast<int64_t>(w));
  c.put(p + "rng", rng);
  // Per ball: position at its time stamp, velocity, counter; its candidate and next crossing.
  std::vector<double> r, v, t, cand_t;
  std::vector<int64_t> count, partner, partner_count, kind, dir;
  for (size_t i = 0; i < n; ++i) {
    const Ball& b = balls_[i];
    r.insert(r.end(), {b.r.x(), b.r.y(), b.r.z()});
    v.insert(v.end(), {b.v.x(), b.v.y(), b.v.z()});
    t.push_back(b.t);
    count.push_back(b.count);
    cand_t.push_back(cand_[i].t);
    partner.push_back(cand_[i].partner);
    partner_count.push_back(cand_[i].partner_count);
    kind.push_back(static_cast<int64_t>(cand_[i].kind));
    dir.push_back(cross_dir_[i]);
  }
  c.put(p + "r", r), c.put(p + "v", v), c.put(p + "t", t), c.put(p + "count", count);
  c.put(p + "cand_t", cand_t), c.put(p + "cand_partner", partner);
  c.put(p + "cand_partner_count", partner_count), c.put(p + "cand_kind", kind);
  c.put(p + "cross_t", cross_t_), c.put(p + "cross_dir", dir);
  c.put(p + "last_collision", last_collision_);
  if (gas_.gravity != 0.0) {
    // Under gravity: which balls rest on a wall, and how many came to rest (a gas without
    // gravity writes neither: its checkpoint is as before).
    std::vector<int64_t> rest;
    for (const Ball& b : balls_) rest.push_back(b.rest);
    c.put(p + "rest", rest);
    c.put(p + "rests", std::vector<int64_t>{static_cast<int64_t>(counters_.rests),
                                            static_cast<int64_t>(counters_.pair_guard)});
  }
  // Under jitter, the rechecks (a gas without writes none).
  if (jittered_) c.put(p + "rechecks", std::vector<int64_t>{static_cast<int64_t>(counters_.rechecks)});
  if (rough()) {
    // Rough gases: each ball's angular velocity, and its orientation at its stamp.
    std::vector<double> w, q;
    for (size_t i = 0; i < n; ++i) {
      w.insert(w.end(), {omega_[i].x(), omega_[i].y(), omega_[i].z()});
      q.insert(q.end(), {orient_[i].w(), orient_[i].x(), orient_[i].y(), orient_[i].z()});
    }
    c.put(p + "omega", w), c.put(p + "orientation", q), c.put(p + "orientation_t", orient_t_);
  }
  grid_.save(c, p + "grid.");
  queue_.save(c, p + "queue.");
  // The subscribers' schedules (the callbacks are attached again by whoever resumes).
  std::vector<int64_t> sub_ints;
  std::vector<double> sub_reals;
  for (const Subscription& s : subs_) {
    sub_ints.insert(sub_ints.end(),
                    {static_cast<int64_t>(s.rule.kind), static_cast<int64_t>(s.next_collision),
                     static_cast<int64_t>(s.k), static_cast<int64_t>(s.frames)});
    sub_reals.insert(sub_reals.end(), {s.origin, s.step});
  }
  c.put(p + "subscriptions", sub_ints);
  c.put(p + "subscription_times", sub_reals);
}

// A checkpoint read from a file must give a state the kernel can be in: finite numbers, time
// stamps not in the future, every ball inside the cell, no two overlapping.
void Kernel::validate_restored() {
  auto bad = [](const std::string& what) { throw std::runtime_error("checkpoint: " + what); };
  if (!std::isfinite(now_) || !std::isfinite(epoch_) || !(rebase_after_ > 0)) bad("the clock is not finite");
  for (size_t i = 0; i < balls_.size(); ++i) {
    const Ball& b = balls_[i];
    if (!b.r.allFinite() || !b.v.allFinite() || !std::isfinite(b.t) || b.t > now_)
      bad("ball " + std::to_string(i) + " has a position, velocity or time stamp that cannot be");
    if (std::isnan(cand_[i].t) || std::isnan(cross_t_[i]) || std::isnan(last_collision_[i]))
      bad("ball " + std::to_string(i) + " has an event time that is not a number");
  }
  for (const Subscription& s : subs_)
    if (!std::isfinite(s.origin) || !std::isfinite(s.step) || s.step < 0) bad("a frame schedule is not finite");
  if (!all_inside(1e-9)) bad("a ball is outside the cell");
  // Every pair (not only neighbours by the cell lists: those come from the file too).
  const int n = size();
  std::vector<Vec3> r(n);
  for (int i = 0; i < n; ++i) r[i] = position_now(i);
  for (int i = 0; i < n; ++i)
    for (int j = i + 1; j < n; ++j)
      if ((r[i] - r[j]).squaredNorm() < 1.0 - kOverlapTol)
        bad("balls " + std::to_string(i) + " and " + std::to_string(j) + " overlap");
}

void Kernel::restore(const Checkpoint& c, const std::string& p) {
  const size_t n = balls_.size();
  if (c.integer(p + "n") != static_cast<int64_t>(n))
    throw std::runtime_error("checkpoint: " + std::to_string(c.integer(p + "n")) +
                             " balls, the scene has " + std::to_string(n));
  const auto& clock = c.reals(p + "clock", 3);
  now_ = clock[0], epoch_ = clock[1], rebase_after_ = clock[2];
  law_->set_epoch(epoch_);
  const auto& counts = c.ints(p + "counts", 8);
  collisions_ = counts[0], wall_events_ = counts[1];
  counters_ = {static_cast<uint64_t>(counts[2]), static_cast<uint64_t>(counts[3]),
               static_cast<uint64_t>(counts[4]), static_cast<uint64_t>(counts[5]),
               static_cast<uint64_t>(counts[6]), static_cast<uint64_t>(counts[7])};
  const auto& watch = c.ints(p + "watch", 5);
  for (int64_t w : watch)
    if (w < 0) throw std::runtime_error("checkpoint: a watchdog count is negative");
  events_ = watch[0], since_collision_ = watch[1], streak_ = watch[2];
  streak_collisions_ = watch[3], streak_walls_ = watch[4];
  streak_start_ = c.reals(p + "watch_time", 1)[0];
  if (!std::isfinite(streak_start_)) throw std::runtime_error("checkpoint: the watchdog's time is not finite");
  const auto& ride = c.ints(p + "ride", n);
  // A ride stops at its cap (the same guard, the same cap): a count at or past it cannot be.
  const int64_t cap = ride_cap_;
  ride_.resize(n);
  for (size_t i = 0; i < n; ++i) {
    if (ride[i] <= -cap || ride[i] >= cap) throw std::runtime_error("checkpoint: a ride count is out of range");
    ride_[i] = static_cast<int32_t>(ride[i]);
  }
  std::array<uint64_t, 6> rng;
  const auto& saved = c.ints(p + "rng", 6);
  for (int k = 0; k < 6; ++k) rng[k] = std::bit_cast<uint64_t>(saved[k]);
  rng_.restore(rng);
  const auto &r = c.reals(p + "r", 3 * n), &v = c.reals(p + "v", 3 * n), &t = c.reals(p + "t", n);
  const auto& count = c.ints(p + "count", n);
  const auto& cand_t = c.reals(p + "cand_t", n);
  const auto& partner = c.ints(p + "cand_partner", n);
  const auto& partner_count = c.ints(p + "cand_partner_count", n);
  const auto& kind = c.ints(p + "cand_kind", n);
  const auto& dir = c.ints(p + "cross_dir", n);
  cross_t_ = c.reals(p + "cross_t", n);
  last_collision_ = c.reals(p + "last_collision", n);
  for (size_t i = 0; i < n; ++i) {
    if (kind[i] < 0 || kind[i] > static_cast<int64_t>(Kind::Recheck) || partner[i] < -1 ||
        partner[i] >= static_cast<int64_t>(n) || dir[i] < -1 || dir[i] > 5)
      throw std::runtime_error("checkpoint: a ball's next event is out of range");
    Ball& b = balls_[i];
    b.r = Vec3(r[3 * i], r[3 * i + 1], r[3 * i + 2]);
    b.v = Vec3(v[3 * i], v[3 * i + 1], v[3 * i + 2]);
    b.t = t[i];
    b.count = static_cast<uint32_t>(count[i]);
    b.rest = 0;
    cand_[i] = {cand_t[i], static_cast<int32_t>(partner[i]),
                static_cast<uint32_t>(partner_count[i]), static_cast<Kind>(kind[i])};
    cross_dir_[i] = static_cast<int8_t>(dir[i]);
  }
  if (gas_.gravity != 0.0) {
    const auto& rest = c.ints(p + "rest", n);
    for (size_t i = 0; i < n; ++i) {
      if (rest[i] < 0 || rest[i] > 2 || (rest[i] && balls_[i].v.z() != 0.0))
        throw std::runtime_error("checkpoint: ball " + std::to_string(i) + " rests on no wall it can rest on");
      balls_[i].rest = static_cast<uint32_t>(rest[i]);
    }
    const auto& rests = c.ints(p + "rests", 2);
    counters_.rests = static_cast<uint64_t>(rests[0]);
    counters_.pair_guard = static_cast<uint64_t>(rests[1]);
  }
  if (jittered_) counters_.rechecks = static_cast<uint64_t>(c.ints(p + "rechecks", 1)[0]);
  if (rough()) {
    const auto &w = c.reals(p + "omega", 3 * n), &q = c.reals(p + "orientation", 4 * n);
    orient_t_ = c.reals(p + "orientation_t", n);
    for (size_t i = 0; i < n; ++i) {
      omega_[i] = Vec3(w[3 * i], w[3 * i + 1], w[3 * i + 2]);
      orient_[i] = Eigen::Quaterniond(q[4 * i], q[4 * i + 1], q[4 * i + 2], q[4 * i + 3]);
      if (!omega_[i].allFinite() || !orient_[i].coeffs().allFinite() || !std::isfinite(orient_t_[i]))
        throw std::runtime_error("checkpoint: ball " + std::to_string(i) + " has a spin that is not finite");
    }
  }
  grid_.restore(c, p + "grid.");
  queue_.restore(c, p + "queue.");
  const auto& sub_ints = c.ints(p + "subscriptions");
  const auto& sub_reals = c.reals(p + "subscription_times");
  if (sub_ints.size() != 4 * subs_.size() || sub_reals.size() != 2 * subs_.size())
    throw std::runtime_error("checkpoint: " + std::to_string(sub_ints.size() / 4) +
                             " frame subscribers, the run has " + std::to_string(subs_.size()));
  for (size_t k = 0; k < subs_.size(); ++k) {
    Subscription& s = subs_[k];
    if (sub_ints[4 * k] != static_cast<int64_t>(s.rule.kind))
      throw std::runtime_error("checkpoint: frame subscriber " + std::to_string(k) +
                               " is of another kind");
    s.next_collision = static_cast<uint64_t>(sub_ints[4 * k + 1]);
    s.k = static_cast<uint64_t>(sub_ints[4 * k + 2]);
    s.frames = static_cast<uint64_t>(sub_ints[4 * k + 3]);
    s.origin = sub_reals[2 * k], s.step = sub_reals[2 * k + 1];
  }
  validate_restored();
  update_schedule();
}

}  // namespace sim
