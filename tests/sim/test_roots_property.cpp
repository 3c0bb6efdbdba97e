// The root finders against an independent reference over a seeded corpus of random and adversarial
// coefficients: rounding-level overlaps, grazes and double roots, a = 0 and a = +-1e-300, scales
// from 1e-8 to 1e8 and near 1e150, b = +-0, windows ending at or next to the root.
//
// Reference for first_contact. No closed form: on each stretch where the gap is monotone, the
// first double at which the gap, evaluated in long double (64-bit mantissa) at that double, is
// <= 0 is found by bisection over the doubles' bit patterns. It is exact to one ulp of the time,
// independent of roots.h. For pair_collision_time: the flight's geometry in long double (see
// judge_pair), with a band of a few ulps of the positions.
//
// Tolerance (backward error). first_contact is exact for a gap within a few ulps of the given one:
// with eps the double epsilon, every gap g~ with |g~(u) - g(u)| <= k eps E(u), E the sum of the
// terms' magnitudes, lies between g- and g+, the gaps with each coefficient moved by k eps of its
// magnitude downwards and upwards; moving a coefficient by a fraction of its magnitude keeps its
// sign, so g- and g+ have the same kind of contact as g (overlapping or not, closing or not). The
// first contact of any such gap lies between those of g- and g+ (it is monotone in the gap), so a
// reported time u must satisfy T(g-) (1 - kt eps) <= u <= T(g+) (1 + kt eps), kt covering the last
// roundings of the time itself and the reference's ulp; "never" is right only if g+ (the gap that
// closes last) makes no contact in [0, u_max (1 - kt eps)]. Contact now (u = 0) is right exactly
// when the reference, under the same documented rule (an overlapping gap that is closing), says 0.
#include <gtest/gtest.h>

#include <bit>
#include <cfloat>
#include <cmath>
#include <cstdint>
#include <cstdio>
#include <limits>
#include <string>
#include <vector>

#include "sim/rng.h"
#include "sim/roots.h"

namespace {

using sim::kInf;
using sim::Vec3;
using ld = long double;

constexpr double kEps = DBL_EPSILON;
// first_contact: its discriminant carries at most 4 eps of error as a perturbation of b^2 and
// 4ac (the roundings of sqrt|a|, sqrt|c|, their product, the difference and the two square roots),
// doubled for margin.
constexpr ld kCoeffTol = 8 * kEps;
// pair_collision_time: dr.dv, |dr|^2 and each component of dr x dv carry at most 2 eps of the
// magnitudes they sum (|dr| |dv|, |dr|^2, ...), as if dr moved by 2 eps |dr|; |dv|^2 and the
// discriminant add 3 eps of their own. 4 eps in all, doubled.
constexpr ld kPairTol = 8 * kEps;
// The time: the final sum and quotient (1 eps) and the reference's ulp (1 eps), doubled.
constexpr ld kTimeTol = 4 * kEps;

// A gap c + b u + a u^2 with long double coefficients.
struct Gap {
  ld c, b, a;
  ld operator()(ld u) const { return c + b * u + a * u * u; }
  // The gap with every coefficient moved by tol of its magnitude, down (sign -1) or up (+1).
  Gap moved(ld tol, int sign) const {
    return {c + sign * tol * std::fabs(c), b + sign * tol * std::fabs(b),
            a + sign * tol * std::fabs(a)};
  }
};

// The smallest double u in [lo, hi] with g(u) <= 0, g falling on [lo, hi] (0 <= lo <= hi).
double first_nonpositive_double(const Gap& g, double lo, double hi) {
  if (g(lo) <= 0) return lo;
  if (g(hi) > 0) return hi;  // the gap touches 0 between doubles: the nearest one
  uint64_t l = std::bit_cast<uint64_t>(lo), h = std::bit_cast<uint64_t>(hi);
  while (h - l > 1) {
    const uint64_t m = l + (h - l) / 2;
    (g(std::bit_cast<double>(m)) <= 0 ? h : l) = m;
  }
  return std::bit_cast<double>(h);
}

// The first u >= from at which g <= 0, g falling on [from, inf) towards -inf; inf beyond DBL_MAX.
ld first_zero_falling(const Gap& g, ld from) {
  if (g(from) <= 0) return from;
  // Every root of a u^2 + b u + c lies within 2 max(|b/a|, sqrt|c/a|); of b u + c at -c/b.
  ld hi = g.a != 0 ? 2 * std::max(std::fabs(g.b / g.a), std::sqrt(std::fabs(g.c / g.a)))
                   : 2 * std::fabs(g.c / g.b);
  hi = std::max(hi, 2 * from);
  while (g(hi) > 0 && hi <= DBL_MAX) hi *= 2;
  if (hi > DBL_MAX) {
    if (g(DBL_MAX) > 0) return kInf;  // later than any double
    hi = DBL_MAX;
  }
  if (from > DBL_MAX) return kInf;
  double lo = static_cast<double>(from);  // the first double at or after from
  if (lo < from) lo = std::nextafter(lo, kInf);
  return first_nonpositive_double(g, lo, static_cast<double>(hi));
}

// The first u >= 0 at which g(u) <= 0, or inf.
ld first_nonpositive(const Gap& g) {
  if (g.c <= 0) return 0;
  if (g.a == 0) return g.b < 0 ? first_zero_falling(g, 0) : kInf;
  const ld vertex = -g.b / (2 * g.a);
  if (g.a < 0) return first_zero_falling(g, std::max<ld>(vertex, 0));
  // Convex: falling on [0, vertex], closing only if it reaches 0 there.
  if (vertex <= 0 || g(vertex) > 0) return kInf;
  return first_nonpositive_double(g, 0.0, vertex > DBL_MAX ? DBL_MAX : static_cast<double>(vertex));
}

// first_contact's documented contact for the exact gap g: its first zero from a positive gap; for
// an overlap (c <= 0), now if closing (b < 0, or b = 0 with a < 0), never if the gap only opens,
// and for a concave gap that first opens, the first time from which the gap stays <= 0 (after its
// maximum: where it comes back to 0, or the maximum itself if it stays below 0).
ld reference_contact(const Gap& g) {
  if (g.c > 0) return first_nonpositive(g);
  if (g.b < 0 || (g.b == 0 && g.a < 0)) return 0;
  if (g.a >= 0) return kInf;
  return first_zero_falling(g, -g.b / (2 * g.a));
}

// A time for a failure message, to all its digits.
std::string str(ld x) {
  char buf[40];
  std::snprintf(buf, sizeof buf, "%.17Lg", x);
  return buf;
}

// One case of the corpus and the family it came from.
struct Contact {
  double c, b, a, u_max;
  int family;
};

const char* const kContactFamilies[] = {
    "ordinary",       "rounding overlap", "concave overlap", "convex graze", "concave graze",
    "a zero or tiny", "scales",           "b signed zero",   "huge",         "u_max at root"};

// The verdict on a reported first_contact u: empty when it is right.
std::string judge_contact(const Contact& k, double u) {
  const Gap g{k.c, k.b, k.a};
  const ld early = reference_contact(g.moved(kCoeffTol, -1));
  const ld late = reference_contact(g.moved(kCoeffTol, +1));
  if (std::isnan(u)) return "NaN";
  if (u == kInf) {
    if (late == kInf || late * (1 + kTimeTol) > k.u_max) return "";
    return "never, but the reference closes by " + str(late);
  }
  if (u < 0 || u > k.u_max) return "outside [0, u_max]";
  if (u > late * (1 + kTimeTol)) return "late: reference " + str(late);
  if (u < early * (1 - kTimeTol)) return "early: reference " + str(early);
  return "";
}

// Signs, magnitudes 10^[lo, hi), and coin flips, from the project's seeded generator (the same
// numbers on every platform).
struct Draw {
  sim::Rng rng;
  uint64_t gen() { return rng.next_u64(); }
  double uniform(double lo, double hi) { return lo + (hi - lo) * rng.uniform(); }
  double magnitude(double lo, double hi) { return std::pow(10.0, uniform(lo, hi)); }
  double sign() { return coin() ? 1.0 : -1.0; }
  bool coin() { return gen() & 1; }
  double unit_or_zero() {  // +-0 now and then, else a signed magnitude
    const uint64_t r = gen() % 8;
    return r == 0 ? 0.0 : r == 1 ? -0.0 : sign() * magnitude(-8, 8);
  }
  Vec3 normal3() { return Vec3(rng.normal(), rng.normal(), rng.normal()); }
  Vec3 direction() { return normal3().normalized(); }
};

std::vector<Contact> contact_corpus(int per_family) {
  Draw d{sim::Rng(20240614)};
  std::vector<Contact> out;
  auto window = [&] { return d.coin() ? kInf : d.uniform(0.0, 5.0); };
  for (int i = 0; i < per_family; ++i) {
    // Ordinary coefficients, overlapping or not.
    out.push_back({d.uniform(-1, 2), d.uniform(-2, 2), d.uniform(-1, 1), window(), 0});
    // Overlaps and gaps at rounding level, closing or leaving, at any curvature.
    const double a1 = d.coin() ? 0.0 : d.sign() * d.magnitude(-3, 3);
    const double b1 = d.gen() % 4 == 0 ? d.sign() * 0.0 : d.sign() * d.magnitude(-12, 1);
    out.push_back({d.sign() * d.magnitude(-15, -12), b1, a1, window(), 1});
    // The concave overlap that leaves slowly: the gap's maximum is (mostly) still below 0.
    out.push_back({-d.magnitude(-15, -12), d.magnitude(-12, -6), -d.magnitude(-2, 2), window(), 2});
    // A convex gap grazing 0 at u = r: a double root, nudged either way.
    const double a4 = d.magnitude(-3, 3), r4 = d.magnitude(-3, 3);
    const double nudge4 = d.gen() % 3 == 0 ? 0.0 : d.sign() * d.magnitude(-16, -6);
    out.push_back({a4 * r4 * r4 * (1 + nudge4), -2 * a4 * r4, a4, window(), 3});
    // A concave gap from an overlap whose maximum is near 0: c = b^2 / 4a, nudged.
    const double a5 = -d.magnitude(-3, 3), b5 = d.magnitude(-9, 1);
    const double nudge5 = d.gen() % 3 == 0 ? 0.0 : d.sign() * d.magnitude(-16, -6);
    out.push_back({b5 * b5 / (4 * a5) * (1 + nudge5), b5, a5, window(), 4});
    // The quadratic term zero or at 1e-300 against ordinary and rounding-level terms.
    const double a6 = d.gen() % 3 == 0 ? 0.0 : d.sign() * 1e-300;
    const double c6 = d.coin() ? d.sign() * d.magnitude(-15, -12) : d.sign() * d.magnitude(-8, 8);
    out.push_back({c6, d.unit_or_zero(), a6, kInf, 5});
    // Every coefficient anywhere in 1e-8..1e8, either sign.
    out.push_back({d.sign() * d.magnitude(-8, 8), d.sign() * d.magnitude(-8, 8),
                   d.sign() * d.magnitude(-8, 8), d.coin() ? kInf : d.magnitude(-8, 8), 6});
    // b = +0 or -0 exactly.
    out.push_back({d.sign() * d.magnitude(d.coin() ? -15 : -8, d.coin() ? -12 : 8),
                   d.coin() ? 0.0 : -0.0, d.gen() % 3 == 0 ? 0.0 : d.sign() * d.magnitude(-8, 8),
                   window(), 7});
    // Coefficients near 1e150, where b^2 and 4ac overflow or not (the roots stay in range).
    out.push_back({d.sign() * d.magnitude(140, 160), d.sign() * d.magnitude(140, 160),
                   d.sign() * d.magnitude(140, 160), kInf, 8});
  }
  // Windows ending at the reference root, or one or a few ulps either side of it.
  const size_t n = out.size();
  for (size_t i = 0; i < n && out.size() < n + per_family; ++i) {
    Contact k = out[i];
    const ld root = reference_contact(Gap{k.c, k.b, k.a});
    if (!(root > 0 && root < DBL_MAX)) continue;
    const double r = static_cast<double>(root);
    const int shift = static_cast<int>(d.gen() % 7) - 3;
    k.u_max = r;
    for (int s = 0; s < std::abs(shift); ++s)
      k.u_max = std::nextafter(k.u_max, shift > 0 ? kInf : 0.0);
    k.family = 9;
    out.push_back(k);
  }
  return out;
}

// The corpus: every case answered, every answer judged; counts of each kind of answer so that the
// corpus visibly reaches every branch.
TEST(RootsProperty, FirstContactCorpus) {
  static_assert(std::numeric_limits<ld>::digits >= 64, "the reference needs an 80-bit long double");
  const std::vector<Contact> corpus = contact_corpus(25000);
  int failures = 0, now = 0, never = 0, later = 0, vertex = 0;
  std::vector<int> fails_by_family(10, 0);
  for (const Contact& k : corpus) {
    const double u = sim::first_contact(k.c, k.b, k.a, k.u_max);
    const std::string verdict = judge_contact(k, u);
    if (!verdict.empty()) {
      if (++failures <= 12)
        ADD_FAILURE() << kContactFamilies[k.family] << ": first_contact(" << std::hexfloat << k.c
                      << ", " << k.b << ", " << k.a << ", " << k.u_max << ") = " << u
                      << std::defaultfloat << " (" << u << "): " << verdict;
      ++fails_by_family[k.family];
    }
    now += u == 0.0;
    never += u == kInf;
    later += u > 0.0 && u < kInf;
    vertex += k.c <= 0 && k.b > 0 && k.a < 0 && k.b * k.b < 4 * k.a * k.c && u < kInf;
  }
  for (int f = 0; f < 10; ++f) EXPECT_EQ(fails_by_family[f], 0) << kContactFamilies[f];
  std::printf("first_contact corpus: %zu cases, %d now, %d later, %d never, %d at a vertex\n",
              corpus.size(), now, later, never, vertex);
  EXPECT_GT(now, 10000);
  EXPECT_GT(later, 80000);
  EXPECT_GT(never, 20000);
  EXPECT_GT(vertex, 10000);
}

// One pair case: relative position and velocity.
struct Pair {
  Vec3 dr, dv;
  int family;
};

const char* const kPairFamilies[] = {"ordinary", "rounding overlap", "graze",
                                     "head-on",  "scales",           "tangential"};

// pair_collision_time's documented contact, on the geometry of the flight: with v = |dv|, the
// distance s = -dr.dv / v still to fly to the closest approach (> 0: approaching) and the impact
// parameter d (d^2 = |dr x dv|^2 / v^2), the pair touches at t = (s - sqrt(1 - d^2)) / v if d < 1,
// now if it overlaps (|dr| <= 1) while approaching, never if it recedes. t grows with s and d^2 and
// falls with v, so the times of all pairs within the band lie between two corners.
ld flight_time(ld s, ld d2, ld v) {
  if (d2 >= 1) return kInf;  // passes by
  const ld w = std::sqrt(1 - std::max<ld>(d2, 0));
  if (s <= w) return 0;                     // touching at the start (or before)
  return (s * s + d2 - 1) / (v * (s + w));  // the smaller root, without cancellation
}

// Band: the rounding of the function's sums and products moves dr by a few ulps of |dr| (the
// position it computes from) and dv by a few ulps of |dv|: s by kPairTol (|dr| + 1), d^2 by
// kPairTol (2 d |dr| + d^2 + 1) (d moves by the position's error, and |dv|^2 and the
// discriminant carry relative errors of their own), v by kPairTol v. Overlap (|dr|^2 - 1 <= 0) is
// decided within kPairTol (|dr|^2 + 1) and approach (dr.dv < 0) within kPairTol sum |dr_i dv_i|.
std::string judge_pair(const Pair& p, double t) {
  const ld dr[3] = {p.dr.x(), p.dr.y(), p.dr.z()}, dv[3] = {p.dv.x(), p.dv.y(), p.dv.z()};
  ld b = 0, sum = 0, r2 = 0, v2 = 0;
  for (int i = 0; i < 3; ++i) {
    b += dr[i] * dv[i];
    sum += std::fabs(dr[i] * dv[i]);
    r2 += dr[i] * dr[i];
    v2 += dv[i] * dv[i];
  }
  const ld x[3] = {dr[1] * dv[2] - dr[2] * dv[1], dr[2] * dv[0] - dr[0] * dv[2],
                   dr[0] * dv[1] - dr[1] * dv[0]};
  const ld r = std::sqrt(r2), v = std::sqrt(v2);
  const ld s = v > 0 ? -b / v : 0, d2 = v > 0 ? (x[0] * x[0] + x[1] * x[1] + x[2] * x[2]) / v2 : r2;
  const ld ts = kPairTol * (r + 1), td2 = kPairTol * (2 * std::sqrt(d2) * r + d2 + 1);
  const bool may_overlap = r2 - 1 <= kPairTol * (r2 + 1),
             may_be_apart = r2 - 1 > -kPairTol * (r2 + 1);
  const bool may_approach = b - kPairTol * sum < 0, may_recede = b + kPairTol * sum >= 0;
  if (std::isnan(t)) return "NaN";
  if (t == 0.0)
    return may_overlap && may_approach ? "" : "now, but not overlapping and approaching";
  if (t == kInf) {
    if (may_recede || (may_be_apart && d2 + td2 >= 1)) return "";
    return "never, but the pair approaches and meets, d^2 = " + str(d2);
  }
  if (!(t > 0)) return "negative";
  if (!(may_be_apart && may_approach)) return "a time, but overlapping or not approaching";
  const ld lo = flight_time(s - ts, d2 - td2, v * (1 + kPairTol));
  const ld hi = flight_time(s + ts, d2 + td2, v * (1 - kPairTol));
  if (t > hi * (1 + kTimeTol)) return "late: reference " + str(hi);
  if (t < lo * (1 - kTimeTol)) return "early: reference " + str(lo);
  return "";
}

std::vector<Pair> pair_corpus(int per_family) {
  Draw d{sim::Rng(7041958)};
  std::vector<Pair> out;
  for (int i = 0; i < per_family; ++i) {
    // Ordinary: a shell 1..3 around the partner, any velocity.
    const Vec3 n = d.direction();
    out.push_back({n * d.uniform(1, 3), d.normal3(), 0});
    // Overlapping or apart by 1e-15..1e-12 of the squared distance, approaching or leaving.
    const double c = d.sign() * d.magnitude(-15, -12);
    out.push_back({d.direction() * std::sqrt(1 + c), d.direction() * d.magnitude(-2, 2), 1});
    // Grazing: flying past at impact parameter 1 +- 1e-16..1e-6 from distance 2..1e4.
    const Vec3 u = d.direction(), w = u.cross(d.direction()).normalized();
    const double miss = d.gen() % 4 == 0 ? 1.0 : 1.0 + d.sign() * d.magnitude(-16, -6);
    out.push_back({w * miss - u * d.magnitude(0.3, 4), u * d.magnitude(-3, 3), 2});
    // Head-on: exactly along the line of centres, from just touching to far.
    const Vec3 h = d.direction();
    out.push_back({h * (1 + d.magnitude(-15, 8)), -h * d.magnitude(-8, 8), 3});
    // Scales: distances up to 1e8, speeds 1e-8..1e8, any direction.
    out.push_back(
        {d.direction() * (1 + d.magnitude(-8, 8)), d.direction() * d.magnitude(-8, 8), 4});
    // Tangential: velocity nearly perpendicular to dr (b near 0, either sign), some components 0.
    const Vec3 t = d.direction();
    Vec3 v = t.cross(d.direction()).normalized() * d.magnitude(-3, 3);
    v += t * (d.sign() * d.magnitude(-18, -8) * v.norm());
    if (d.gen() % 4 == 0) {
      // Exactly perpendicular (dr.dv = +-0 without rounding), overlapping or not: never.
      out.push_back(
          {Vec3(d.uniform(0.5, 2), 0.0, -0.0), Vec3(d.coin() ? 0.0 : -0.0, d.sign(), 0.0), 5});
    } else {
      out.push_back({t * (1 + d.magnitude(-15, 0)), v, 5});
    }
  }
  return out;
}

TEST(RootsProperty, PairCollisionTimeCorpus) {
  const std::vector<Pair> corpus = pair_corpus(25000);
  int failures = 0, now = 0, never = 0, later = 0;
  std::vector<int> fails_by_family(6, 0);
  for (const Pair& p : corpus) {
    const double t = sim::pair_collision_time(p.dr, p.dv);
    const std::string verdict = judge_pair(p, t);
    if (!verdict.empty()) {
      if (++failures <= 12)
        ADD_FAILURE() << kPairFamilies[p.family] << ": pair_collision_time(" << std::hexfloat
                      << p.dr.transpose() << " / " << p.dv.transpose() << ") = " << t
                      << std::defaultfloat << " (" << t << "): " << verdict;
      ++fails_by_family[p.family];
    }
    now += t == 0.0;
    never += t == kInf;
    later += t > 0.0 && t < kInf;
  }
  for (int f = 0; f < 6; ++f) EXPECT_EQ(fails_by_family[f], 0) << kPairFamilies[f];
  std::printf("pair corpus: %zu cases, %d now, %d later, %d never\n", corpus.size(), now, later,
              never);
  EXPECT_GT(now, 5000);
  EXPECT_GT(later, 40000);
  EXPECT_GT(never, 20000);
}

}  // namespace
