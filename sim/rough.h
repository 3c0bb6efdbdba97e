// Rough hard spheres (Walton 1993; Huthmann & Zippelius 1997; Luding, Huthmann, McNamara &
// Zippelius 1998): a collision reverses the normal part of the contact points' relative velocity
// with the restitution e and the tangential part with -beta (beta = -1 smooth, +1 perfectly
// rough), momentum and the angular momentum about the contact point conserved. Spheres of
// diameter 1 (radius a = 1/2) and mass 1, moment of inertia I = q a^2. Pure functions: the
// kernel calls them at each event; the tests check them against the conservation laws.
#pragma once

#include "sim/types.h"

namespace sim {

inline constexpr double kRadius = 0.5;

struct Roughness {
  double beta = -1.0;      // ball-ball tangential restitution
  double q = 0.4;          // I = q m a^2 (2/5: solid spheres)
  double beta_wall = -1.0;  // the z walls, in the wall's frame
  double beta_side = -1.0;  // the fixed side walls
  // Whether any contact turns balls (then the kernel keeps angular velocities).
  bool any() const { return beta > -1.0 || beta_wall > -1.0 || beta_side > -1.0; }
  double inertia() const { return q * kRadius * kRadius; }

  bool operator==(const Roughness&) const = default;
};

// Two balls meeting, n the unit normal from ball 2 to ball 1 at contact: velocities and angular
// velocities after the collision.
inline void rough_pair(Vec3& v1, Vec3& v2, Vec3& w1, Vec3& w2, const Vec3& n, double e, double beta, double q) {
  // The contact points' relative velocity g_c = v1 - v2 - a (w1 + w2) x n, split along n.
  const Vec3 gc = v1 - v2 - kRadius * (w1 + w2).cross(n);
  const Vec3 gn = gc.dot(n) * n, gt = gc - gn;
  // dv1 = -(1+e)/2 g_n - q/(1+q) (1+beta)/2 g_t = -dv2 (equal masses: half the change each).
  const Vec3 dv_t = -(q / (1.0 + q)) * 0.5 * (1.0 + beta) * gt;
  const Vec3 dv = -0.5 * (1.0 + e) * gn + dv_t;
  // The impulse acts on ball 1 at -a n and on ball 2 at +a n: the same torque on both, from the
  // tangential part alone (n x g_n = 0; beta = -1 leaves the spins exactly as they were).
  const Vec3 dw = -(n.cross(dv_t)) / (q * kRadius);
  v1 += dv, v2 -= dv;
  w1 += dw, w2 += dw;
}

// A ball against a wall of infinite mass, n the wall's unit normal into the gas, the wall's
// velocity along n only: the tangential part of the change (the wall law makes the normal part).
inline void rough_wall(Vec3& v, Vec3& w, const Vec3& n, double beta, double q) {
  // The contact point's tangential velocity, v_t - a w x n (the wall moves along n only).
  const Vec3 vc = v - kRadius * w.cross(n);
  const Vec3 gt = vc - vc.dot(n) * n;
  // Against an infinite mass the ball takes the whole change: twice the pair's.
  const Vec3 dv = -(q / (1.0 + q)) * (1.0 + beta) * gt;
  v += dv;
  w += -(n.cross(dv)) / (q * kRadius);
}

// The orientation a ball spinning at w reaches after dt (exact: w is constant between events).
inline Eigen::Quaterniond spun(const Eigen::Quaterniond& orientation, const Vec3& w, double dt) {
  const double angle = w.norm() * dt;
  if (angle == 0.0) return orientation;
  return (Eigen::Quaterniond(Eigen::AngleAxisd(angle, w.normalized())) * orientation).normalized();
}

}  // namespace sim
