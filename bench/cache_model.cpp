// The cache model of issue 32: how many distinct cache lines an event of the kernel touches,
// and how many of them miss an LRU cache of the L2's and the L3's size, with today's layout of
// the kernel's arrays and with the layouts proposed, before any is written. The kernel is the
// sim library built with VIBROBOX_LINE_TRACE (sim/line_trace.h: each event's reads and writes,
// by array and element); this maps the elements to lines under each layout. Prints lines for
// bench/RESULTS.md. Run: build/bench/vibrobox_cache_model [--events K] [N ...] (default 400000
// events measured, after half as many; N 4500 and 450000). CTest runs a short one.
#include <algorithm>
#include <array>
#include <chrono>
#include <cstdint>
#include <cstdio>
#include <cstdlib>
#include <list>
#include <string>
#include <unordered_map>
#include <vector>

#include "sim/drive.h"
#include "sim/kernel.h"
#include "sim/line_trace.h"

namespace {

using sim::trace::Access;
using sim::trace::Array;
constexpr int kArrays = static_cast<int>(Array::Count);

// Bytes per element of each array today (sim/kernel.h, sim/cell_grid.h, sim/event_queue.h).
constexpr std::array<int, kArrays> kBytes = {64, 24, 8, 1, 8, 4, 4, 4, 4, 4, 6, 8, 1, 16};

// A line: the array (or record) it belongs to, and its number there.
uint64_t line(uint64_t region, uint64_t offset) { return (region << 48) | (offset / 64); }

// Today: every array on its own.
uint64_t today(const Access& a) {
  return line(static_cast<uint64_t>(a.array), static_cast<uint64_t>(a.index) * kBytes[static_cast<int>(a.array)]);
}

// The binary tree's node k packed with its children (a node at an even depth and the two below
// it in one line): a path touches one line per two levels, as a 4-ary tree with keys in nodes.
uint64_t paired_queue_node(int64_t k) {
  int depth = 0;
  for (int64_t x = k; x > 1; x >>= 1) ++depth;
  return line(100, static_cast<uint64_t>(depth % 2 ? k >> 1 : k) * 64);
}

// The hot record: 128 bytes per ball, aligned. Its first line what a neighbour's scan reads
// (position, time stamp, velocity, change count, the next ball of its cell: 64 bytes); its
// second what only the ball's own events read (candidate, crossing time and direction, last
// collision, ride, cell, the ball before it). Per cell, one 16-byte record (head and indices).
uint64_t hot(const Access& a, bool paired_queue) {
  const auto i = static_cast<uint64_t>(a.index);
  switch (a.array) {
    case Array::Ball:
    case Array::CellNext: return line(200, i * 128);
    case Array::Candidate:
    case Array::CrossTime:
    case Array::CrossDir:
    case Array::LastCollision:
    case Array::Ride:
    case Array::CellOf:
    case Array::CellPrev: return line(200, i * 128 + 64);
    case Array::CellHead:
    case Array::CellCoords: return line(201, i * 16);
    case Array::QueueNode: return paired_queue ? paired_queue_node(a.index) : today(a);
    default: return today(a);
  }
}

// The cells' heads in bricks of 4 x 4 x 4 (64 heads of 4 bytes, a line per z layer of 16): a
// scan's 27 cells take 3 to 12 lines instead of 9 to 18 rows. Needs the grid for a cell's indices.
const sim::CellGrid* g_grid = nullptr;
uint64_t bricked(const Access& a) {
  if (a.array != Array::CellHead) return hot(a, false);
  const int c = static_cast<int>(a.index);
  const int ix = g_grid->index(c, 0), iy = g_grid->index(c, 1), iz = g_grid->index(c, 2);
  const int bx = (g_grid->real_cells(0) + 2 + 3) / 4, by = (g_grid->real_cells(1) + 2 + 3) / 4;
  const uint64_t brick = static_cast<uint64_t>(ix / 4 + bx * (iy / 4 + by * (iz / 4)));
  const uint64_t within = static_cast<uint64_t>(ix % 4 + 4 * (iy % 4) + 16 * (iz % 4));
  return line(202, brick * 256 + within * 4);
}

// An LRU cache of a number of lines, fully associative: whether each access misses.
class Lru {
 public:
  explicit Lru(size_t lines) : capacity_(lines) {}
  bool miss(uint64_t l) {
    auto it = where_.find(l);
    if (it != where_.end()) {
      order_.splice(order_.begin(), order_, it->second);
      return false;
    }
    order_.push_front(l);
    where_[l] = order_.begin();
    if (order_.size() > capacity_) where_.erase(order_.back()), order_.pop_back();
    return true;
  }

 private:
  size_t capacity_;
  std::list<uint64_t> order_;
  std::unordered_map<uint64_t, std::list<uint64_t>::iterator> where_;
};

struct Layout {
  const char* name;
  uint64_t (*map)(const Access&);
  // 48 KiB, 1 MiB and 16 MiB of 64-byte lines (Zen 5: 48 KiB L1d and 1 MiB L2 a core; the L3
  // share of a core of this virtual machine taken as 16 MiB).
  Lru l1{768}, l2{16384}, l3{262144};
  double lines = 0, l1_misses = 0, l2_misses = 0, l3_misses = 0;
};

uint64_t hot_today_queue(const Access& a) { return hot(a, false); }
uint64_t hot_paired_queue(const Access& a) { return hot(a, true); }

// The distinct lines of one event, in the order first touched.
std::vector<uint64_t> distinct(const std::vector<Access>& accesses, uint64_t (*map)(const Access&)) {
  std::vector<uint64_t> out, seen;
  for (const Access& a : accesses) {
    const uint64_t l = map(a);
    if (std::find(seen.begin(), seen.end(), l) == seen.end()) seen.push_back(l), out.push_back(l);
  }
  return out;
}

void model(int n, int measured) {
  // The benchmark's cases: static walls, e = 1, at the packing fraction of N = 4500 in 20x20x60.
  const double scale = std::cbrt(n / 4500.0);
  sim::GasParams gas;
  gas.box = {20.0 * scale, 20.0 * scale, 60.0 * scale};
  gas.n = n, gas.e = 1.0, gas.seed = 7;
  sim::DriveParams drive;
  drive.law = sim::law_from_name("static");
  sim::Kernel k(gas, sim::make_wall_law(drive, gas.box.z()));
  k.run({static_cast<uint64_t>(2) * n});  // leave the initial transient
  g_grid = &k.grid();
  std::vector<Layout> layouts = {{"today", today},
                                 {"hot record", hot_today_queue},
                                 {"hot record + paired queue", hot_paired_queue},
                                 {"hot record + cell bricks", bricked}};
  std::array<double, kArrays> per_array{}, per_array_misses{};
  Lru by_array(262144);
  const int warm = measured / 2;
  uint64_t c0 = 0;
  for (int e = 0; e < warm + measured; ++e) {
    if (e == warm) c0 = k.collisions();
    sim::trace::accesses().clear();
    k.run({UINT64_MAX, sim::kInf, 1});
    const std::vector<Access>& a = sim::trace::accesses();
    for (Layout& L : layouts) {
      const std::vector<uint64_t> lines = distinct(a, L.map);
      for (uint64_t l : lines) {
        const bool m1 = L.l1.miss(l), m2 = L.l2.miss(l), m3 = L.l3.miss(l);
        if (e >= warm) L.l1_misses += m1, L.l2_misses += m2, L.l3_misses += m3;
      }
      if (e >= warm) L.lines += static_cast<double>(lines.size());
    }
    {
      std::vector<uint64_t> seen;
      for (const Access& x : a) {
        const uint64_t l = today(x);
        if (std::find(seen.begin(), seen.end(), l) != seen.end()) continue;
        const bool m = by_array.miss(l);
        seen.push_back(l);
        if (e >= warm) ++per_array[static_cast<int>(x.array)], per_array_misses[static_cast<int>(x.array)] += m;
      }
    }
  }
  const double per_collision = static_cast<double>(measured) / static_cast<double>(k.collisions() - c0);
  std::printf("cache_model.static_e1_N%d: %.2f events per collision (over %d events)\n", n, per_collision, measured);
  for (const Layout& L : layouts)
    std::printf("cache_model.static_e1_N%d %s: %.1f lines/event; misses/event of an LRU of 48 KiB %.1f, 1 MiB %.1f, "
                "16 MiB %.1f\n", n, L.name, L.lines / measured, L.l1_misses / measured, L.l2_misses / measured,
                L.l3_misses / measured);
  static const char* names[] = {"ball", "candidate", "crossing time", "crossing direction", "last collision", "ride",
                                "cell head", "cell next", "cell prev", "cell of", "cell coords", "slab", "near z",
                                "queue node"};
  std::string parts;
  for (int a = 0; a < kArrays; ++a) {
    char buf[80];
    std::snprintf(buf, sizeof buf, "%s%s %.1f (%.1f)", parts.empty() ? "" : ", ", names[a], per_array[a] / measured,
                  per_array_misses[a] / measured);
    parts += buf;
  }
  std::printf("cache_model.static_e1_N%d today, lines/event by array (misses of 16 MiB): %s\n", n, parts.c_str());
}

}  // namespace

int main(int argc, char** argv) {
  std::vector<int> ns;
  int events = 400000;
  for (int i = 1; i < argc; ++i) {
    if (std::string(argv[i]) == "--events" && i + 1 < argc) events = std::atoi(argv[++i]);
    else ns.push_back(std::atoi(argv[i]));
  }
  if (ns.empty()) ns = {4500, 450000};
  for (int n : ns) {
    if (n < 2 || events < 1) {
      std::fprintf(stderr, "vibrobox_cache_model: N must be at least 2 and --events at least 1\n");
      return 2;
    }
    model(n, events);
  }
}
