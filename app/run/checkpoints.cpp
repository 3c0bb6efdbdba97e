#include "app/run/checkpoints.h"

#include <algorithm>
#include <stdexcept>
#include <string>

#include "io/checkpoint_file.h"
#include "io/data_file.h"
#include "io/hdf5.h"

namespace app {
namespace {


// The layout of the checkpoints this version writes (2: the statistics keep their collisions;
// 3: the watchdog keeps its ride; 4: the statistics keep each snapshot's drive phase (the
// verdict's tau_int), wall offset and speed, and heights (the flux's error)).
constexpr int64_t kFormat = 4;

std::string group_name(int64_t serial) { return "s" + std::to_string(serial); }

// The serials of the checkpoints under /checkpoint, ascending.
extern "C" herr_t collect_name(hid_t, const char* name, const H5L_info_t*, void* data) {
  try {
    static_cast<std::vector<std::string>*>(data)->emplace_back(name);
    return 0;
  } catch (...) {
    return -1;  // no exception through the C library
  }
}

constexpr const char* kNext = "next";  // a checkpoint being written, renamed s<serial> when whole

std::vector<int64_t> serials(hid_t file) {
  std::vector<int64_t> out;
  if (!h5::exists(file, "/checkpoint")) return out;
  h5::Handle g = h5::open_group(file, "/checkpoint");
  std::vector<std::string> names;
  h5::check(H5Literate(g.id(), H5_INDEX_NAME, H5_ITER_INC, nullptr, collect_name, &names),
            "list the checkpoints");
  for (const std::string& n : names) {
    if (n == kNext) continue;
    if (n.size() < 2 || n[0] != 's' || n.find_first_not_of("0123456789", 1) != std::string::npos || n.size() > 18)
      throw h5::Error("HDF5: /checkpoint/" + n + " is not a checkpoint of vibrobox");
    out.push_back(std::stoll(n.substr(1)));
  }
  std::sort(out.begin(), out.end());
  return out;
}

void write_one(const CellRun& c, const RunProgress& p, size_t index, const CheckpointPart& extra) {
  sim::Checkpoint cp;
  cp.put_int("run.format", kFormat);
  cp.put_int("run.serial", p.serial);
  cp.put_int("run.stage", p.stage);
  cp.put_int("run.cell", p.cell);
  cp.put("run.t0", p.t0);
  cp.put_int("cell.finished", c.finished ? 1 : 0);
  cp.put_int("cell.start_collisions", static_cast<int64_t>(c.start_collisions));
  cp.put("cell.start_time", c.start_time);
  cp.put_int("cell.warmup_capped", c.warmup_capped ? 1 : 0);
  cp.put_int("cell.watch_skip", c.watch_skip);
  cp.put_int("cell.frames", static_cast<int64_t>(c.writer->frames()));
  c.kernel.save(cp, "kernel.");
  if (c.stats) c.stats->save(cp, "stats.");
  if (extra) extra(cp, index);
  const hid_t f = c.writer->file();
  if (!h5::exists(f, "/checkpoint")) h5::create_group(f, "checkpoint");
  h5::Handle g = h5::open_group(f, "/checkpoint");
  // Written whole under a temporary name first: a failure (a full disk) leaves the previous
  // checkpoints as they were. Later ones are from a run resumed from an earlier one.
  std::vector<int64_t> before = serials(f);
  try {
    if (h5::exists(g.id(), kNext)) h5::delete_link(g.id(), kNext);
    for (int64_t s : before)
      if (s >= p.serial) h5::delete_link(g.id(), group_name(s));
  } catch (const h5::Error&) {
    // A run killed while it wrote can leave a link to an object HDF5 never finished: it cannot
    // be deleted. The checkpoints are then dropped with their group (this one is written next).
    g.reset();
    h5::delete_link(f, "checkpoint");
    g = h5::create_group(f, "checkpoint");
    before.clear();
  }
  io::write_checkpoint(g.id(), kNext, cp);
  h5::move_link(g.id(), kNext, group_name(p.serial));
  // Keep this one and the one before.
  for (int64_t s : before)
    if (s < p.serial - 1) h5::delete_link(g.id(), group_name(s));
  h5::flush(f);
}

}  // namespace

CheckpointClock::CheckpointClock(const CheckpointSettings& settings, uint64_t collisions)
    : settings_(settings), last_collisions_(collisions), last_time_(std::chrono::steady_clock::now()) {}

bool CheckpointClock::due(uint64_t collisions) const {
  if (settings_.every > 0 && collisions - last_collisions_ >= settings_.every) return true;
  const std::chrono::duration<double> elapsed = std::chrono::steady_clock::now() - last_time_;
  return settings_.minutes > 0 && elapsed.count() >= 60.0 * settings_.minutes;
}

void CheckpointClock::reset(uint64_t collisions) {
  last_collisions_ = collisions;
  last_time_ = std::chrono::steady_clock::now();
}

void write_checkpoints(const std::vector<std::unique_ptr<CellRun>>& cells, const RunProgress& progress,
                       const CheckpointPart& extra) {
  for (size_t i = 0; i < cells.size(); ++i)
    if (cells[i]->writer) write_one(*cells[i], progress, i, extra);
}

namespace {

// Checkpoint `serial` of every file, checked; fills progress.
std::vector<sim::Checkpoint> read_serial(const std::vector<std::filesystem::path>& files, int64_t serial,
                                         RunProgress& progress) {
  progress.serial = serial;
  std::vector<sim::Checkpoint> out;
  for (const auto& path : files) {
    try {
      h5::Handle f = h5::open_file(path.string());
      h5::Handle g = h5::open_group(f.id(), "/checkpoint");
      out.push_back(io::read_checkpoint(g.id(), group_name(progress.serial)));
      const sim::Checkpoint& c = out.back();
      if (c.integer("run.format") != kFormat)
        throw std::runtime_error("its checkpoint is of another format (" + std::to_string(c.integer("run.format")) +
                                 "; this vibrobox reads " + std::to_string(kFormat) + ")");
      if (c.integer("run.serial") != progress.serial) throw std::runtime_error("its checkpoint is misnamed");
      const int64_t stage = c.integer("run.stage"), cell = c.integer("run.cell");
      if ((stage != RunProgress::kMovies && stage != RunProgress::kRun) || cell < 0 ||
          cell >= static_cast<int64_t>(files.size()))
        throw std::runtime_error("its checkpoint's stage or cell is out of range");
      if (out.size() > 1 && (stage != progress.stage || cell != progress.cell || c.real("run.t0") != progress.t0))
        throw std::runtime_error("its checkpoint is not that of the other cells");
      progress.stage = stage, progress.cell = cell, progress.t0 = c.real("run.t0");
      if (c.integer("cell.frames") < 0 || c.integer("cell.start_collisions") < 0)
        throw std::runtime_error("its checkpoint's counts are negative");
    } catch (const std::exception& e) {
      throw std::runtime_error("cannot resume from " + path.string() + ": " + e.what());
    }
  }
  return out;
}

}  // namespace

std::vector<sim::Checkpoint> read_checkpoints(const std::vector<std::filesystem::path>& files,
                                              RunProgress& progress) {
  // The serials every file holds.
  std::vector<int64_t> common;
  for (size_t i = 0; i < files.size(); ++i) {
    try {
      h5::Handle f = io::open_data_file(files[i].string());  // H5MD, not from a newer vibrobox
      const std::vector<int64_t> s = serials(f.id());
      if (s.empty()) throw std::runtime_error("it holds no checkpoint");
      if (i == 0) common = s;
      std::vector<int64_t> both;
      std::set_intersection(common.begin(), common.end(), s.begin(), s.end(), std::back_inserter(both));
      common = both;
    } catch (const std::exception& e) {
      std::string what = e.what();
      if (what.rfind(files[i].string() + ": ", 0) == 0) what = what.substr(files[i].string().size() + 2);
      throw std::runtime_error("cannot resume from " + files[i].string() + ": " + what);
    }
  }
  if (common.empty())
    throw std::runtime_error("cannot resume: the partial files " + files.front().string() +
                             " ... hold no checkpoint in common");
  // The newest common one; if it cannot be read (a run killed as it flushed it), the one before.
  std::string newest_error;
  for (size_t k = common.size(); k-- > 0;) {
    try {
      return read_serial(files, common[k], progress);
    } catch (const std::exception& e) {
      if (newest_error.empty()) newest_error = e.what();
    }
  }
  throw std::runtime_error(newest_error);
}

bool newest_checkpoint_finished(const std::filesystem::path& file) {
  try {
    h5::Handle f = h5::open_file(file.string());
    const std::vector<int64_t> s = serials(f.id());
    if (s.empty()) return false;
    h5::Handle g = h5::open_group(f.id(), "/checkpoint");
    const sim::Checkpoint c = io::read_checkpoint(g.id(), group_name(s.back()));
    return c.integer("run.stage") == RunProgress::kRun && c.integer("cell.finished") == 1;
  } catch (const std::exception&) {
    return false;
  }
}

void restore_cell(CellRun& cell, const sim::Checkpoint& c) {
  cell.kernel.restore(c, "kernel.");
  if (cell.stats) cell.stats->restore(c, "stats.");
  cell.finished = c.integer("cell.finished") != 0;
  cell.start_collisions = static_cast<uint64_t>(c.integer("cell.start_collisions"));
  cell.start_time = c.real("cell.start_time");
  cell.warmup_capped = c.integer("cell.warmup_capped") != 0;
  cell.watch_skip = c.integer("cell.watch_skip");
}

}  // namespace app
