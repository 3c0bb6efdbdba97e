#include "sim/stats.h"

#include "sim/block_average.h"

#include <algorithm>
#include <cmath>
#include <limits>
#include <stdexcept>
#include <utility>

namespace sim {
namespace {

constexpr double kNaN = std::numeric_limits<double>::quiet_NaN();

uint32_t pack(int component, int position, int bin) {
  return static_cast<uint32_t>(component) << 28 | static_cast<uint32_t>(position) << 16 |
         static_cast<uint32_t>(bin);
}

// value = count / (all balls at that row and position, overflow included, x speed bin width): the
// density, integrating to 1 less the fraction outside the range.
void normalise(PdfTable& p, double dv) {
  p.value.assign(p.count.size(), 0.0);
  for (size_t k = 0, off = 0; off + p.bins <= p.count.size(); ++k, off += p.bins) {
    double total = p.overflow[2 * k] + p.overflow[2 * k + 1];
    for (int b = 0; b < p.bins; ++b) total += p.count[off + b];
    for (int b = 0; b < p.bins; ++b) p.value[off + b] = total > 0 ? p.count[off + b] / (total * dv) : 0.0;
  }
}

constexpr uint32_t kOverflow = 3;  // added to the component of a packed entry outside the range
// Rough gases' omega_x entries: their own component, and one for its overflow.
constexpr uint32_t kWx = 6, kWxOverflow = 7;

// The error of the mean of a flux series f[0..m) (one bin's, snapshot by snapshot) from that of
// the sums q whose time derivative it is (the cell-frame flux in bin b is dQ_b/dt, Q_b = dz (balls
// above b) + the heights of its balls above its floor; collisions change velocities, not
// positions: Q is continuous). With h = span / (m - 1), span the time from the first snapshot to
// the last, the identity
//   mean(f[0..m-1)) = (q[m-1] - q[0]) / span + mean(d),  d[k] = f[k] - (q[k+1] - q[k]) / h,
// splits the mean into a term that falls as 1 / span (q is bounded) and the sampling rule's
// remainder d. Their errors add: 2 var(q) / span^2 (q at the two ends far apart, independent),
// and the block error of d's mean over `blocks` blocks.
// Both are taken less what the drive does at each phase (`phase`, in up to kFluxPhases bins of
// 20 snapshots or more): the heap pushed to and fro is the same in every period, and snapshots
// whose phases cover [0, 1) evenly sum it to nearly nothing; counted as noise, it made d's block
// error 1.3 to 1.9 times the spread of 6 runs at the centre of a heap of 1200 balls. Within a
// phase bin, the part of d that follows the drive's speed goes too: n r[k], n the bin's mean
// count n[k], r[k] = (s[k+1] - s[k]) / h - ds/dt[k] in the cell frame (without ds/dt in the
// lab's), which ramps across the saw-tooth's kinks faster than any bin (without it, ST Nsym's
// errors were 1.3 times the spread).
// The blocks of f itself overstate the error where q moves little (2.6 to 5.4 times the spread
// at the centre of that heap): their means anticorrelate, each block's being its own
// (q_end - q_start) / its length. The identity holds in either frame; f[m-1], left out,
// weighs 1/m.
constexpr int kFluxPhases = 20;

double flux_error(const double* f, const double* q, const double* n, const double* phase,
                  const std::vector<double>& r, int m, double span, int blocks) {
  const int nd = m - 1, nb = std::min(nd, blocks), np = std::clamp(nd / 20, 1, kFluxPhases);
  // One drive term per step between snapshots, no more: the caller's invariant, checked always.
  if (static_cast<int>(r.size()) != nd) throw std::logic_error("flux_error: the drive's terms do not match the steps");
  const double h = span / nd;
  std::vector<int> bin(m);
  for (int k = 0; k < m; ++k) bin[k] = std::clamp(static_cast<int>(phase[k] * np), 0, np - 1);
  // q about its mean at each phase.
  std::vector<double> q_sum(np, 0.0), q_seen(np, 0.0);
  for (int k = 0; k < m; ++k) q_sum[bin[k]] += q[k], q_seen[bin[k]] += 1.0;
  const int used = static_cast<int>(
      std::count_if(q_seen.begin(), q_seen.end(), [](double x) { return x > 0.0; }));
  double var = 0.0;
  for (int k = 0; k < m; ++k) {
    const double x = q[k] - q_sum[bin[k]] / q_seen[bin[k]];
    var += x * x;
  }
  var /= std::max(1, m - used);
  // d less the drive's speed's part and its mean, at each phase.
  std::vector<double> d(nd), n_sum(np, 0.0), d_sum(np, 0.0), seen(np, 0.0);
  for (int k = 0; k < nd; ++k) n_sum[bin[k]] += n[k], seen[bin[k]] += 1.0;
  for (int k = 0; k < nd; ++k) {
    d[k] = f[k] - (q[k + 1] - q[k]) / h - n_sum[bin[k]] / seen[bin[k]] * r[k];
    d_sum[bin[k]] += d[k];
  }
  std::vector<double> sum(nb, 0.0), count(nb, 0.0);
  for (int k = 0; k < nd; ++k) {
    const int j = static_cast<int>(static_cast<int64_t>(k) * nb / nd);
    sum[j] += d[k] - d_sum[bin[k]] / seen[bin[k]];
    count[j] += 1.0;
  }
  for (int j = 0; j < nb; ++j) sum[j] /= count[j];
  const double e = block_estimate(sum, nb).error;
  return std::sqrt(2.0 * var / (span * span) + e * e);
}

}  // namespace

double PdfTable::overflow_fraction(int r, int p) const {
  if (overflow.size() < static_cast<size_t>(rows) * positions * 2) return 0.0;  // none kept
  double in = 0;
  for (int b = 0; b < bins; ++b) in += counts(r, p, b);
  const double out = outside(r, p, 0) + outside(r, p, 1);
  return in + out > 0 ? out / (in + out) : 0.0;
}

double profile_value(const std::string& name, const double* s, int stride, double m) {
  auto at = [&](int k) { return s[k * stride]; };
  const double n = at(0), np = at(1), nm = at(2), fp = at(3), fm = at(4), pp = at(5), pm = at(6);
  const double x2 = at(7), y2 = at(8);
  auto ratio = [](double a, double b) { return b > 0.0 ? a / b : kNaN; };
  if (m <= 0.0) return kNaN;
  if (name.starts_with("Trot_") || name.starts_with("T_rot") || name == "R") {
    // The rotational sums (a rough accumulator's only): I w_x^2, I w_y^2, I w_z^2, I w^2 up, down.
    const double wx2 = at(9), wy2 = at(10), wz2 = at(11), wp2 = at(12), wm2 = at(13);
    if (name == "Trot_x") return ratio(wx2, n);
    if (name == "Trot_y") return ratio(wy2, n);
    if (name == "Trot_z") return ratio(wz2, n);
    if (name == "T_rot") return ratio(wx2 + wy2 + wz2, 3.0 * n);
    if (name == "T_rot_plus") return ratio(wp2, 3.0 * np);
    if (name == "T_rot_minus") return ratio(wm2, 3.0 * nm);
    if (name == "R") return ratio(wx2 + wy2 + wz2, x2 + y2 + pp + pm);
  }
  if (name == "T_tr") return ratio(x2 + y2 + pp + pm, 3.0 * n);
  if (name == "n") return n / m;
  if (name == "N_plus") return np / m;
  if (name == "N_minus") return nm / m;
  if (name == "F_plus") return fp / m;
  if (name == "F_minus") return fm / m;
  if (name == "P_plus") return pp / m;
  if (name == "P_minus") return pm / m;
  if (name == "T_plus") return ratio(pp, np);
  if (name == "T_minus") return ratio(pm, nm);
  if (name == "Vz_mean") return ratio(fp + fm, n);
  if (name == "Tx") return ratio(x2, n);
  if (name == "Ty") return ratio(y2, n);
  if (name == "Tz") return ratio(pp + pm, n);
  if (name == "flux") return (fp + fm) / m;
  throw std::invalid_argument("unknown profile " + name);
}

StatsAccumulator::StatsAccumulator(StatsConfig config) : config_(std::move(config)) {
  if (config_.bins < 2) throw std::invalid_argument("stats need at least 2 bins");
  if (!(config_.inertia >= 0.0)) throw std::invalid_argument("stats: the moment of inertia is negative");
  if (rough()) {
    sums_ = kRoughSums;
    // omega_x over [-w, w], w = vmax / sqrt(I): the span vmax covers for the velocities, at the
    // same temperature (equipartition: I <w_x^2> = <v_x^2>); in bins as wide (per D) as the
    // velocities' (spins are colder than the fastest balls: the pdf has their resolution).
    wx_bins_ = std::clamp(static_cast<int>(std::lround(config_.pdf_bins / std::sqrt(config_.inertia))),
                          config_.pdf_bins, 65535);
    wx_scale_ = wx_bins_ * std::sqrt(config_.inertia) / (2.0 * config_.pdf_vmax);
  }
  for (double z : config_.pdf_z) pdf_bin_.push_back(bin_of(z));
  if (config_.phase_bins > 0) {
    phase_sums_.assign(config_.phase_bins, Sums(sums_ * config_.bins, 0.0));
    phase_pdf_.assign(static_cast<size_t>(config_.phase_bins) * pdf_bin_.size() * config_.pdf_bins, 0.0);
    phase_overflow_.assign(static_cast<size_t>(config_.phase_bins) * pdf_bin_.size() * 2, 0.0);
    phase_samples_.assign(config_.phase_bins, 0);
  }
}

int StatsAccumulator::bin_of(double z_cell) const {
  const double width = (config_.height - 1.0) / config_.bins;
  const int k = static_cast<int>(std::floor((z_cell - 0.5) / width));
  return std::clamp(k, 0, config_.bins - 1);
}

void StatsAccumulator::accumulate(const Frame& f, Sums& sums, std::vector<uint32_t>* entries,
                                  std::vector<double>* counts, std::vector<double>* overflow,
                                  std::vector<double>* heights) const {
  const int bins = config_.bins, npos = static_cast<int>(pdf_bin_.size()), nb = config_.pdf_bins;
  const double vmax = config_.pdf_vmax, scale = nb / (2.0 * vmax);
  const double dz = (config_.height - 1.0) / bins;  // bin_of's width
  for (size_t i = 0; i < f.positions.size(); ++i) {
    const double z_cell = f.positions[i].z() - f.wall_offset;
    const int k = bin_of(z_cell);
    // Above the bin's floor: in [0, dz), or beyond it in the end bins, which take the balls
    // past the range (so that the sums Q stay continuous there too).
    if (heights) (*heights)[k] += z_cell - (0.5 + k * dz);
    const Vec3& v = f.velocities[i];
    const double vz = config_.cell_frame ? v.z() - f.wall_speed : v.z();
    double* s = sums.data() + k;
    s[kN * bins] += 1.0;
    if (vz > 0.0) {
      s[kNp * bins] += 1.0, s[kFp * bins] += vz, s[kPp * bins] += vz * vz;
    } else if (vz < 0.0) {
      s[kNm * bins] += 1.0, s[kFm * bins] += vz, s[kPm * bins] += vz * vz;
    }
    s[kX2 * bins] += v.x() * v.x();
    s[kY2 * bins] += v.y() * v.y();
    if (sums_ == kRoughSums) {
      // Rotational energies I w_a^2 (m = 1), and I w^2 split by the sign of vz as P+- is.
      const Vec3& w = f.angular_velocities[i];
      const double I = config_.inertia;
      s[kWx2 * bins] += I * w.x() * w.x();
      s[kWy2 * bins] += I * w.y() * w.y();
      s[kWz2 * bins] += I * w.z() * w.z();
      if (vz > 0.0) s[kWp2 * bins] += I * w.squaredNorm();
      else if (vz < 0.0) s[kWm2 * bins] += I * w.squaredNorm();
    }
    for (int p = 0; p < npos; ++p) {
      if (pdf_bin_[p] != k) continue;
      const double comp[3] = {vz, v.x(), v.y()};
      for (int c = 0; c < (counts ? 1 : 3); ++c) {
        const double x = std::floor((comp[c] + vmax) * scale);
        if (x < 0.0 || x >= nb) {
          // Outside [-vmax, vmax): counted apart, below (0) or above (1).
          const int side = x < 0.0 ? 0 : 1;
          if (entries) entries->push_back(pack(c + kOverflow, p, side));
          if (overflow) (*overflow)[static_cast<size_t>(p) * 2 + side] += 1.0;
          continue;
        }
        const int b = static_cast<int>(x);
        if (entries) entries->push_back(pack(c, p, b));
        if (counts) (*counts)[static_cast<size_t>(p) * nb + b] += 1.0;
      }
      if (entries && sums_ == kRoughSums) {
        // omega_x over [-w, w], w = vmax / sqrt(I).
        const double x = std::floor(f.angular_velocities[i].x() * wx_scale_ + 0.5 * wx_bins_);
        entries->push_back(x < 0.0 || x >= wx_bins_ ? pack(kWxOverflow, p, x < 0.0 ? 0 : 1)
                                              : pack(kWx, p, static_cast<int>(x)));
      }
    }
  }
}

std::vector<std::string> StatsAccumulator::names() const {
  std::vector<std::string> out = profile_names();
  if (rough()) out.insert(out.end(), rough_profile_names().begin(), rough_profile_names().end());
  return out;
}

void StatsAccumulator::add(const Frame& f) {
  if (rough() && f.angular_velocities.size() != f.positions.size())
    throw std::invalid_argument("stats of a rough gas need the frames' angular velocities");
  times_.push_back(f.time);
  phases_.push_back(f.phase);
  wall_offsets_.push_back(f.wall_offset);
  wall_speeds_.push_back(f.wall_speed);
  collisions_.push_back(f.collisions);
  snapshot_sums_.emplace_back(sums_ * config_.bins, 0.0);
  snapshot_pdf_.emplace_back();
  snapshot_heights_.emplace_back(config_.bins, 0.0);
  accumulate(f, snapshot_sums_.back(), pdf_bin_.empty() ? nullptr : &snapshot_pdf_.back(), nullptr,
             nullptr, &snapshot_heights_.back());
}

void StatsAccumulator::add_phase(const Frame& f) {
  const int k = std::clamp(static_cast<int>(f.phase * config_.phase_bins), 0, config_.phase_bins - 1);
  std::vector<double> counts(pdf_bin_.size() * config_.pdf_bins, 0.0),
      overflow(pdf_bin_.size() * 2, 0.0);
  accumulate(f, phase_sums_[k], nullptr, &counts, &overflow, nullptr);
  const size_t off = static_cast<size_t>(k) * counts.size();
  for (size_t i = 0; i < counts.size(); ++i) phase_pdf_[off + i] += counts[i];
  for (size_t i = 0; i < overflow.size(); ++i)
    phase_overflow_[k * overflow.size() + i] += overflow[i];
  ++phase_samples_[k];
}

std::vector<int> StatsAccumulator::window_starts(size_t m) const {
  // Windows of equal time from the first snapshot's time to snapshot m's; snapshot k belongs to
  // window w when edge_w <= t_k < edge_(w+1) (the last window includes its end).
  const int w = config_.windows;
  std::vector<int> first(w + 1, static_cast<int>(m));
  if (m == 0) return first;
  const double t0 = times_.front(), t1 = times_[m - 1];
  const auto end = times_.begin() + static_cast<std::ptrdiff_t>(m);
  first[0] = 0;
  for (int j = 1; j < w; ++j) {
    const double edge = t0 + (t1 - t0) * j / w;
    first[j] = static_cast<int>(std::lower_bound(times_.begin(), end, edge) - times_.begin());
  }
  return first;
}

// Rows of the tables: the windows, then the whole run; [first, last) snapshots of row r.
std::pair<int, int> StatsAccumulator::row_span(const std::vector<int>& first, int r) const {
  const int w = config_.windows;
  return r < w ? std::pair{first[r], first[r + 1]} : std::pair{0, static_cast<int>(times_.size())};
}

void StatsAccumulator::fill_profiles(StatsResult& out, int r, int a, int b) const {
  const int bins = config_.bins, w = config_.windows;
  // The row's snapshots cut into blocks of equal count for the errors.
  const int nblocks = std::min(b - a, r < w ? config_.blocks : config_.blocks * w);
  std::vector<Sums> block(nblocks, Sums(sums_ * bins, 0.0));
  std::vector<double> block_m(nblocks, 0.0);
  Sums total(sums_ * bins, 0.0);
  for (int s = a; s < b; ++s) {
    const int k = static_cast<int>(static_cast<int64_t>(s - a) * nblocks / (b - a));
    for (int q = 0; q < sums_ * bins; ++q) block[k][q] += snapshot_sums_[s][q];
    block_m[k] += 1.0;
  }
  for (int k = 0; k < nblocks; ++k)
    for (int q = 0; q < sums_ * bins; ++q) total[q] += block[k][q];
  // Pair sums: bins i and i + 1 together, over twice the snapshots (an average of the two).
  auto pair_sums = [&](const Sums& s) {
    Sums p(sums_ * (bins - 1));
    for (int q = 0; q < sums_; ++q)
      for (int i = 0; i + 1 < bins; ++i) p[q * (bins - 1) + i] = s[q * bins + i] + s[q * bins + i + 1];
    return p;
  };
  std::vector<Sums> block_pair;
  for (const auto& s : block) block_pair.push_back(pair_sums(s));
  const Sums total_pair = pair_sums(total);
  // Under time sampling the flux's own error (flux_error), from at least 3 snapshots over a
  // time (fewer: the block error, as under collision sampling): the flux and the
  // sums Q of each bin and pair (the pair's the mean of its bins') as series, [column][snapshot].
  const int m = b - a;
  const double span = times_[b - 1] - times_[a];
  const bool by_q = config_.time_sampling && m >= 3 && span > 0.0;
  std::vector<double> series[2][3];  // [bin or pair][flux, q, count]
  std::vector<double> drive;         // the drive's speed's part per count, r in flux_error
  if (by_q) {
    const double dz = (config_.height - 1.0) / bins, h = span / (m - 1);
    for (auto& p : series)
      for (auto& x : p) x.resize(static_cast<size_t>(bins) * m);
    auto at = [m](int c, int k) { return static_cast<size_t>(c) * m + k; };
    for (int k = 0; k < m; ++k) {
      const Sums& s = snapshot_sums_[a + k];
      const std::vector<double>& height = snapshot_heights_[a + k];
      double above = 0.0;  // balls in the bins above
      for (int c = bins - 1; c >= 0; --c) {
        series[0][0][at(c, k)] = s[kFp * bins + c] + s[kFm * bins + c];
        series[0][1][at(c, k)] = dz * above + height[c];
        series[0][2][at(c, k)] = s[kN * bins + c];
        above += s[kN * bins + c];
      }
      for (int c = 0; c + 1 < bins; ++c)
        for (int u = 0; u < 3; ++u)
          series[1][u][at(c, k)] = 0.5 * (series[0][u][at(c, k)] + series[0][u][at(c + 1, k)]);
    }
    for (int k = a; k + 1 < b; ++k)
      drive.push_back((wall_offsets_[k + 1] - wall_offsets_[k]) / h -
                      (config_.cell_frame ? wall_speeds_[k] : 0.0));
  }
  for (const auto& name : names()) {
    for (const bool pair : {false, true}) {
      const int cols = pair ? bins - 1 : bins, factor = pair ? 2 : 1;
      Table& t = pair ? out.pairs[name] : out.profiles[name];
      for (int c = 0; c < cols; ++c) {
        t.value[r * cols + c] = profile_value(name, (pair ? total_pair : total).data() + c, cols, factor * double(b - a));
        // Block error: the spread of the block values over the square root of their number.
        std::vector<double> x;
        for (int k = 0; k < nblocks; ++k) {
          const double v = profile_value(name, (pair ? block_pair[k] : block[k]).data() + c, cols, factor * block_m[k]);
          if (std::isfinite(v)) x.push_back(v);
        }
        if (x.size() >= 2) t.error[r * cols + c] = block_estimate(x, static_cast<int>(x.size())).error;
        if (name == "flux" && by_q) {
          const size_t at = static_cast<size_t>(c) * m;
          const auto& x = series[pair];
          t.error[r * cols + c] = flux_error(x[0].data() + at, x[1].data() + at, x[2].data() + at,
                                             phases_.data() + a, drive, m, span, nblocks);
        }
      }
    }
  }
}

void StatsAccumulator::fill_pdfs(StatsResult& out, const std::vector<int>& first) const {
  const int rows = config_.windows + 1, npos = static_cast<int>(pdf_bin_.size()), nb = config_.pdf_bins;
  const double dv = 2.0 * config_.pdf_vmax / nb;
  // Each table's axes and zeroed counts; omega_x's axis spans [-w, w], w = vmax / sqrt(I).
  auto shape = [&](PdfTable& p, double vmax, int nb) {
    p.rows = rows, p.positions = npos, p.bins = nb;
    for (int k : pdf_bin_) p.z.push_back(out.z[k]);
    const double width = 2.0 * vmax / nb;  // as the speeds' dv, so that their axis keeps its bits
    for (int b = 0; b < nb; ++b) p.v.push_back(-vmax + (b + 0.5) * width);
    p.count.assign(static_cast<size_t>(rows) * npos * nb, 0.0);
    p.overflow.assign(static_cast<size_t>(rows) * npos * 2, 0.0);
  };
  for (PdfTable& p : out.pdf) shape(p, config_.pdf_vmax, nb);
  if (rough()) shape(out.pdf_wx, config_.pdf_vmax / std::sqrt(config_.inertia), wx_bins_);
  for (int r = 0; r < rows; ++r) {
    const auto [a, b] = row_span(first, r);
    for (int s = a; s < b; ++s)
      for (uint32_t e : snapshot_pdf_[s]) {
        const uint32_t c = e >> 28;
        const int pos = (e >> 16) & 0xfff, bin = e & 0xffff;
        const size_t at = static_cast<size_t>(r) * npos + pos;
        if (c == kWx)
          out.pdf_wx.count[at * wx_bins_ + bin] += 1.0;
        else if (c == kWxOverflow)
          out.pdf_wx.overflow[at * 2 + bin] += 1.0;
        else if (c >= kOverflow)
          out.pdf[c - kOverflow].overflow[at * 2 + bin] += 1.0;
        else
          out.pdf[c].count[at * nb + bin] += 1.0;
      }
  }
  for (auto& p : out.pdf) normalise(p, dv);
  if (rough()) normalise(out.pdf_wx, out.pdf_wx.v[1] - out.pdf_wx.v[0]);
}

double StatsAccumulator::collisions_per_ball(int64_t m) const {
  if (m < 1 || static_cast<size_t>(m) > times_.size()) return 0.0;
  // The balls: every one is in some bin of every snapshot.
  double balls = 0.0;
  for (int c = 0; c < config_.bins; ++c) balls += snapshot_sums_[0][kN * config_.bins + c];
  return balls > 0.0 ? static_cast<double>(collisions_[m - 1] - collisions_[0]) / balls : 0.0;
}

// The terms of the verdict: n, T+ and T- in each bin (term t = quantity t / bins, bin t % bins).
// Where each finds its count and, for T, its power among the sums a window's columns hold.
namespace {
constexpr int kTerms = 3;
const char* const kTermNames[kTerms] = {"n", "T_plus", "T_minus"};
constexpr int kCountOf[kTerms] = {0, 1, 2}, kPowerOf[kTerms] = {-1, 3, 4};
}  // namespace

std::vector<std::vector<TermWindows>> StatsAccumulator::term_windows_of(
    int64_t m, const std::vector<int>& first, const ConvergenceCriteria& cr) const {
  std::vector<std::vector<TermWindows>> out(kTerms);
  visit_terms(m, first, cr, [&](int q, int, std::span<const double> raw, std::span<const double> residual,
                                const std::vector<int>& starts) {
    out[q].push_back(term_windows(raw, residual, starts, cr));
  });
  return out;
}

void StatsAccumulator::for_each_term(int64_t m, const ConvergenceCriteria& cr, const TermVisitor& visit) const {
  m = std::clamp<int64_t>(m, 0, static_cast<int64_t>(times_.size()));
  if (m < 2) return;
  visit_terms(m, window_starts(static_cast<size_t>(m)), cr, visit);
}

void StatsAccumulator::visit_terms(int64_t m, const std::vector<int>& first, const ConvergenceCriteria& cr,
                                   const TermVisitor& visit) const {
  const int bins = config_.bins, w = config_.windows;
  // Bins a few at a time: the sums the terms use as contiguous series over the run's snapshots,
  // column[sum][bin][k].
  constexpr int kUsed = 5, kChunk = 8;
  const int used[kUsed] = {kN, kNp, kNm, kPp, kPm};
  const auto len = static_cast<size_t>(m);
  std::vector<double> column(static_cast<size_t>(kUsed) * kChunk * len), raw(len), residual(len);
  const std::span<const double> phases(phases_.data(), len);
  // The drive's phase part is taken out where the run holds enough snapshots per phase bin.
  const int phase_bins = m >= 32 * cr.phase_bins ? cr.phase_bins : 1;
  for (int c0 = 0; c0 < bins; c0 += kChunk) {
    const int nc = std::min(kChunk, bins - c0);
    for (size_t k = 0; k < len; ++k)
      for (int u = 0; u < kUsed; ++u)
        for (int c = 0; c < nc; ++c)
          column[(static_cast<size_t>(u) * kChunk + c) * len + k] = snapshot_sums_[k][used[u] * bins + c0 + c];
    auto of = [&](int u, int c) { return column.data() + (static_cast<size_t>(u) * kChunk + c) * len; };
    for (int q = 0; q < kTerms; ++q)
      for (int c = 0; c < nc; ++c) {
        const double* n = of(kCountOf[q], c);
        // A term counts where every window saw min_count balls in the bin.
        bool counted = true;
        std::vector<double> counts(w, 0.0);
        for (int j = 0; j < w; ++j) {
          for (int k = first[j]; k < first[j + 1]; ++k) counts[j] += n[k];
          counted = counted && counts[j] >= cr.min_count;
        }
        if (!counted) continue;
        // n: the counts. T = sum P / sum N over a window, a ratio: its linearised series
        // (P_k - T N_k) / (mean N) has the error of T, and the window's mean is T.
        if (q == 0) {
          std::copy(n, n + len, raw.begin());
        } else {
          const double* p = of(kPowerOf[q], c);
          for (int j = 0; j < w; ++j) {
            double power = 0.0;
            for (int k = first[j]; k < first[j + 1]; ++k) power += p[k];
            const double t = power / counts[j], per_snapshot = counts[j] / (first[j + 1] - first[j]);
            for (int k = first[j]; k < first[j + 1]; ++k) raw[k] = t + (p[k] - t * n[k]) / per_snapshot;
          }
        }
        residual = raw;
        remove_phase_mean(residual, phases, phase_bins);
        visit(q, c0 + c, raw, residual, first);
      }
  }
}

ConvergenceCheck StatsAccumulator::check(int64_t m, const ConvergenceCriteria& cr) const {
  ConvergenceCheck out;
  m = std::clamp<int64_t>(m, 0, static_cast<int64_t>(times_.size()));
  out.samples = m;
  if (m < 2) return out;
  out.collisions_per_ball = collisions_per_ball(m);
  const std::vector<int> first = window_starts(static_cast<size_t>(m));
  for (int j = 0; j < config_.windows; ++j)
    if (first[j + 1] - first[j] < 2) return out;  // a window too short to judge: no number
  judge(term_windows_of(m, first, cr), {kTermNames, kTermNames + kTerms}, cr, out);
  return out;
}

SteadyVerdict StatsAccumulator::verdict(const ConvergenceCriteria& cr) const {
  return judge_lengths(static_cast<int64_t>(times_.size()), cr,
                       [&](int64_t m) { return check(m, cr); });
}

void StatsAccumulator::fill_phase(StatsResult& out) const {
  // One accumulation per phase bin: values without errors.
  const int kp = config_.phase_bins, bins = config_.bins;
  for (int k = 0; k < kp; ++k) out.phase.push_back((k + 0.5) / kp);
  if (kp == 0) return;
  for (const auto& name : names()) {
    Table t{kp, bins, std::vector<double>(kp * bins, kNaN), std::vector<double>(kp * bins, kNaN)};
    for (int k = 0; k < kp; ++k)
      for (int c = 0; c < bins; ++c)
        t.value[k * bins + c] = profile_value(name, phase_sums_[k].data() + c, bins, phase_samples_[k]);
    out.phase_profiles[name] = std::move(t);
  }
  PdfTable& p = out.phase_pdf_vz;
  p.rows = kp, p.positions = static_cast<int>(pdf_bin_.size()), p.bins = config_.pdf_bins;
  p.z = out.pdf[0].z, p.v = out.pdf[0].v;
  p.count = phase_pdf_;
  p.overflow = phase_overflow_;
  normalise(p, 2.0 * config_.pdf_vmax / config_.pdf_bins);
}

StatsResult StatsAccumulator::result() const {
  StatsResult out;
  const int bins = config_.bins, w = config_.windows, rows = w + 1;
  const double width = (config_.height - 1.0) / bins;
  for (int k = 0; k < bins; ++k) out.z.push_back(0.5 + (k + 0.5) * width);
  for (int k = 0; k + 1 < bins; ++k) out.z_pair.push_back(0.5 + (k + 1) * width);
  out.samples = times_.size();
  const std::vector<int> first = window_starts(times_.size());
  if (!times_.empty())
    for (int j = 0; j <= w; ++j) out.window_edges.push_back(times_.front() + (times_.back() - times_.front()) * j / w);
  for (const auto& name : names()) {
    out.profiles[name] = {rows, bins, std::vector<double>(rows * bins, kNaN), std::vector<double>(rows * bins, kNaN)};
    out.pairs[name] = {rows, bins - 1, std::vector<double>(rows * (bins - 1), kNaN),
                       std::vector<double>(rows * (bins - 1), kNaN)};
  }
  for (int r = 0; r < rows; ++r) {
    const auto [a, b] = row_span(first, r);
    if (b > a) fill_profiles(out, r, a, b);
  }
  fill_pdfs(out, first);
  out.criteria = config_.convergence;
  out.verdict = verdict(out.criteria);
  out.convergence = out.verdict.whole.number;
  fill_phase(out);
  return out;
}

void StatsAccumulator::save(Checkpoint& c, const std::string& p) const {
  const size_t width = static_cast<size_t>(sums_) * config_.bins;
  std::vector<double> sums;
  sums.reserve(snapshot_sums_.size() * width);
  for (const Sums& s : snapshot_sums_) sums.insert(sums.end(), s.begin(), s.end());
  // The packed pdf entries of all snapshots, and where each snapshot's begin.
  std::vector<int64_t> entries, starts;
  size_t total = 0;
  for (const auto& e : snapshot_pdf_) total += e.size();
  entries.reserve(total);
  starts.reserve(snapshot_pdf_.size());
  for (const auto& e : snapshot_pdf_) {
    starts.push_back(static_cast<int64_t>(entries.size()));
    entries.insert(entries.end(), e.begin(), e.end());
  }
  c.put(p + "times", times_);
  c.put(p + "phases", phases_);
  c.put(p + "wall_offsets", wall_offsets_);
  c.put(p + "wall_speeds", wall_speeds_);
  c.put(p + "collisions", std::vector<int64_t>(collisions_.begin(), collisions_.end()));
  c.put(p + "sums", std::move(sums));
  std::vector<double> heights;
  heights.reserve(snapshot_heights_.size() * config_.bins);
  for (const auto& h : snapshot_heights_) heights.insert(heights.end(), h.begin(), h.end());
  c.put(p + "heights", std::move(heights));
  c.put(p + "pdf_entries", std::move(entries));
  c.put(p + "pdf_starts", std::move(starts));
  std::vector<double> phase;
  for (const Sums& s : phase_sums_) phase.insert(phase.end(), s.begin(), s.end());
  c.put(p + "phase_sums", std::move(phase));
  c.put(p + "phase_pdf", phase_pdf_);
  c.put(p + "phase_pdf_overflow", phase_overflow_);
  c.put(p + "phase_samples", std::vector<int64_t>(phase_samples_.begin(), phase_samples_.end()));
}

void StatsAccumulator::restore(const Checkpoint& c, const std::string& p) {
  const size_t width = static_cast<size_t>(sums_) * config_.bins;
  times_ = c.reals(p + "times");
  const size_t m = times_.size();
  const auto& collisions = c.ints(p + "collisions", m);
  if (std::any_of(collisions.begin(), collisions.end(), [](int64_t n) { return n < 0; }) ||
      !std::is_sorted(collisions.begin(), collisions.end()))
    throw std::runtime_error(
        "checkpoint: the statistics' collision counts are negative or decreasing");
  collisions_.assign(collisions.begin(), collisions.end());
  const auto& sums = c.reals(p + "sums", m * width);
  // The flux's error needs the heights (sim/stats.h): a checkpoint of a vibrobox before them
  // (app's checkpoint format 3) has none, and is refused naming them.
  const auto& heights = c.reals(p + "heights", m * config_.bins);
  phases_ = c.reals(p + "phases", m);
  wall_offsets_ = c.reals(p + "wall_offsets", m);
  wall_speeds_ = c.reals(p + "wall_speeds", m);
  const auto& entries = c.ints(p + "pdf_entries");
  const auto& starts = c.ints(p + "pdf_starts", m);
  snapshot_sums_.assign(m, Sums());
  snapshot_heights_.assign(m, {});
  snapshot_pdf_.assign(m, {});
  for (size_t k = 0; k < m; ++k) {
    snapshot_sums_[k].assign(sums.begin() + k * width, sums.begin() + (k + 1) * width);
    snapshot_heights_[k].assign(heights.begin() + k * config_.bins,
                                heights.begin() + (k + 1) * config_.bins);
    const int64_t end = k + 1 < m ? starts[k + 1] : static_cast<int64_t>(entries.size());
    if (starts[k] < 0 || starts[k] > end || end > static_cast<int64_t>(entries.size()))
      throw std::runtime_error("checkpoint: pdf entries out of order");
    for (int64_t e = starts[k]; e < end; ++e) {
      const uint32_t x = static_cast<uint32_t>(entries[e]);
      // An overflow: bin 0 (below) or 1 (above); omega_x's entries only in a rough gas's.
      const uint32_t c = x >> 28;
      const bool outside = c == kWxOverflow || (c >= kOverflow && c < kWx);
      if (entries[e] < 0 || c > (rough() ? kWxOverflow : kOverflow + 2) || ((x >> 16) & 0xfff) >= pdf_bin_.size() ||
          static_cast<int>(x & 0xffff) >= (outside ? 2 : c == kWx ? wx_bins_ : config_.pdf_bins))
        throw std::runtime_error("checkpoint: a pdf entry is out of range");
      snapshot_pdf_[k].push_back(x);
    }
  }
  const auto& phase = c.reals(p + "phase_sums", phase_sums_.size() * width);
  for (size_t k = 0; k < phase_sums_.size(); ++k)
    phase_sums_[k].assign(phase.begin() + k * width, phase.begin() + (k + 1) * width);
  phase_pdf_ = c.reals(p + "phase_pdf", phase_pdf_.size());
  phase_overflow_ = c.reals(p + "phase_pdf_overflow", phase_overflow_.size());
  const auto& samples = c.ints(p + "phase_samples", phase_samples_.size());
  phase_samples_.assign(samples.begin(), samples.end());
  // Sums and counts from a file: finite, the counts not negative, the times increasing.
  auto finite = [](const std::vector<double>& x) {
    return std::all_of(x.begin(), x.end(), [](double v) { return std::isfinite(v); });
  };
  if (!finite(times_) || !finite(phases_) || !finite(wall_offsets_) || !finite(wall_speeds_) ||
      !finite(sums) || !finite(heights) || !finite(phase) || !finite(phase_pdf_) ||
      !finite(phase_overflow_) ||
      std::any_of(samples.begin(), samples.end(), [](int64_t n) { return n < 0; }) ||
      !std::is_sorted(times_.begin(), times_.end()))
    throw std::runtime_error("checkpoint: the statistics hold values that cannot be (not finite, negative, out of order)");
}

}  // namespace sim
