#include "app/products/movies.h"

#include "app/control/run_control.h"

#include <algorithm>
#include <cmath>
#include <condition_variable>
#include <cstdio>
#include <deque>
#include <limits>
#include <mutex>
#include <thread>

#include "io/output_file.h"
#include "app/products/picture.h"
#include "app/scene/text.h"
#include "app/control/progress.h"
#include "render/renderer.h"
#include "render/video.h"
#include "render/video_concat.h"

namespace app {
namespace {

// Frames go to the encoder on its own thread; the queue holds at most `capacity` of them.
class EncoderThread {
 public:
  EncoderThread(const std::string& path, const render::VideoSettings& settings)
      : encoder_(path, settings), worker_([this] { loop(); }) {}
  ~EncoderThread() { stop(); }

  void push(render::Image img) {
    std::unique_lock<std::mutex> lock(mutex_);
    room_.wait(lock, [&] { return queue_.size() < capacity_ || failed_; });
    if (failed_) throw render::RenderError(error_);
    queue_.push_back(std::move(img));
    ready_.notify_one();
  }
  // Encodes what is queued, then writes the trailer.
  void finish() {
    stop();
    if (failed_) throw render::RenderError(error_);
    encoder_.finish();
  }
  int64_t frames() const { return encoder_.frames(); }

 private:
  void stop() {
    {
      std::lock_guard<std::mutex> lock(mutex_);
      done_ = true;
    }
    ready_.notify_all();
    if (worker_.joinable()) worker_.join();
  }
  void loop() {
    while (true) {
      render::Image img;
      {
        std::unique_lock<std::mutex> lock(mutex_);
        ready_.wait(lock, [&] { return !queue_.empty() || done_; });
        if (queue_.empty()) return;
        img = std::move(queue_.front());
        queue_.pop_front();
      }
      room_.notify_one();
      try {
        encoder_.add(img);
      } catch (const render::RenderError& e) {
        std::lock_guard<std::mutex> lock(mutex_);
        failed_ = true;
        error_ = e.what();
        room_.notify_all();
        return;
      }
    }
  }

  render::VideoEncoder encoder_;
  std::mutex mutex_;
  std::condition_variable ready_, room_;
  std::deque<render::Image> queue_;
  const size_t capacity_ = 3;
  bool done_ = false, failed_ = false;
  std::string error_;
  std::thread worker_;
};


}  // namespace

std::vector<double> frame_times(const MovieSpec& m, const sim::WallLaw& law, double t0) {
  std::vector<double> t;
  const double T = law.period(), start = m.from.value_or(t0);
  // With `to`, every frame up to it (a hair of a step over, for the sums' rounding); else the
  // duration's.
  const int64_t n = m.to ? std::numeric_limits<int64_t>::max() : m.frame_count();
  auto more = [&](double at) { return static_cast<int64_t>(t.size()) < n && (!m.to || at <= *m.to + 1e-9 * T); };
  if (m.frames == MovieFrames::Stroboscopic) {
    double first = (std::floor(start / T) + m.phase) * T;
    if (first < start) first += T;
    for (int64_t k = 0; more(first + k * T); ++k) t.push_back(first + k * T);
  } else {
    const double dt = m.time_per_second / m.fps;
    for (int64_t k = 0; more(start + k * dt); ++k) t.push_back(start + k * dt);
  }
  return t;
}

struct Movies::Movie {
  const MovieSpec* spec;
  std::unique_ptr<io::OutputFile> file;
  std::unique_ptr<EncoderThread> encoder;  // the open segment (or the whole movie)
  int64_t closed = 0;                      // segments finished
  int64_t frames = 0;                      // frames encoded, in all segments
  std::filesystem::path segment(const std::filesystem::path& dir, int64_t k) const {
    return dir / (spec->name + ".partial-" + std::to_string(k) + ".mp4");
  }
  render::VideoSettings settings() const {
    return {spec->look.width, spec->look.height, spec->fps, spec->crf, spec->preset};
  }
};

Movies::Movies(const Scene& scene, const std::vector<sim::Kernel*>& kernels, double t0,
               const std::filesystem::path& dir, bool force, bool segmented)
    : scene_(scene), kernels_(kernels), dir_(dir), segmented_(segmented) {
  for (size_t i = 0; i < scene.movies.size(); ++i) {
    const MovieSpec& m = scene.movies[i];
    auto movie = std::make_unique<Movie>(Movie{&m, nullptr, nullptr, 0, 0});
    if (m.from && *m.from < t0 - 1e-9 * kernels[0]->law().period())
      throw std::runtime_error("movie " + m.name + ": from = " + fmt("%g", *m.from) +
                               " is before the end of the warm-up (t = " + fmt("%g", t0) + "): a later from, or a shorter run.warmup");
    const std::vector<double> times = frame_times(m, kernels[0]->law(), t0);
    if (times.empty())
      throw std::runtime_error("movie " + m.name + ": no frame from t = " + fmt("%g", m.from.value_or(t0)) + " to " +
                               fmt("%g", m.to.value_or(t0)) + ": a later to");
    movie->file = std::make_unique<io::OutputFile>(dir / (m.name + ".mp4"), force);
    for (double t : times) schedule_.emplace_back(t, i);
    movies_.push_back(std::move(movie));
  }
  std::stable_sort(schedule_.begin(), schedule_.end());
}

Movies::~Movies() = default;

void Movies::open_segment(Movie& m) {
  if (m.encoder) return;
  const std::filesystem::path path = segmented_ ? m.segment(dir_, m.closed) : m.file->temp_path();
  m.encoder = std::make_unique<EncoderThread>(path.string(), m.settings());
}

void Movies::close_segments() {
  for (auto& m : movies_)
    if (m->encoder) {  // opened for a frame, so never empty
      m->encoder->finish();
      m->encoder.reset();
      ++m->closed;
    }
}

void Movies::finish(bool quiet) {
  if (segmented_) close_segments();
  for (auto& m : movies_) {
    if (segmented_) {
      std::vector<std::string> parts;
      for (int64_t k = 0; k < m->closed; ++k) parts.push_back(m->segment(dir_, k).string());
      render::concat_mp4(parts, m->file->temp_path().string());
    } else {
      m->encoder->finish();
    }
    m->file->commit();
    if (!quiet)
      std::fprintf(stderr, "vibrobox: wrote %s (%lld frames)\n", m->file->final_path().string().c_str(),
                   static_cast<long long>(m->frames));
  }
}

bool Movies::make(const std::atomic<bool>& interrupted, bool quiet, const std::function<bool()>& checkpoint_due,
                  const std::function<void()>& write_checkpoint) {
  if (movies_.empty()) return true;
  auto context = render::make_context(scene_.render.backend, scene_.render.device);
  render::Renderer renderer(*context);
  if (!quiet) render::log_context(*context);
  Progress progress("movie", static_cast<double>(schedule_.size()), quiet);
  progress.update(static_cast<double>(done_));
  try {
    for (; done_ < schedule_.size() && !interrupted; ++done_) {
      if (segmented_ && checkpoint_due()) {
        close_segments();
        write_checkpoint();
      }
      const auto& [t, i] = schedule_[done_];
      std::vector<sim::Frame> frames;
      bool reached = true;
      for (size_t c = 0; c < kernels_.size() && reached; ++c) {
        // A hair past the frame time: the schedule was computed in absolute time.
        reached = run_until(*kernels_[c], t, interrupted, c);
        frames.push_back(kernels_[c]->frame());
      }
      if (!reached) break;  // interrupted on the way: this frame is made after a resume
      const render::Picture p = picture_of(scene_, movies_[i]->spec->look, kernels_, frames, "");
      open_segment(*movies_[i]);
      movies_[i]->encoder->push(renderer.render(p));
      ++movies_[i]->frames;
      progress.update(static_cast<double>(done_ + 1));
    }
  } catch (const sim::StallError&) {
    stop(quiet, "stopped");  // the frames so far are kept as for an interrupted run
    throw;
  }
  if (!interrupted) {
    progress.finish();
    finish(quiet);
    return true;
  }
  stop(quiet, "interrupted");
  return false;
}

void Movies::stop(bool quiet, const char* why) {
  if (segmented_) {
    close_segments();
    return;
  }
  // Not resumable: each movie is finished with the frames it has, a valid MP4.
  for (auto& m : movies_) {
    open_segment(*m);  // a movie not begun yet: a valid MP4 of no frames
    m->encoder->finish();
    m->file->commit();
    if (!quiet)
      std::fprintf(stderr, "\nvibrobox: wrote %s (%lld frames, %s)\n", m->file->final_path().string().c_str(),
                   static_cast<long long>(m->frames), why);
  }
}

void Movies::start_afresh() {
  std::error_code ec;
  for (const auto& m : movies_) {
    const std::string prefix = m->spec->name + ".partial-";
    for (const auto& entry : std::filesystem::directory_iterator(dir_, ec)) {
      const std::string n = entry.path().filename().string();
      if (n.rfind(prefix, 0) == 0 && n.ends_with(".mp4")) std::filesystem::remove(entry.path(), ec);
    }
  }
}

void Movies::remove_segments() {
  if (!segmented_) return;
  for (const auto& m : movies_)
    for (int64_t k = 0; k < m->closed; ++k) std::filesystem::remove(m->segment(dir_, k));
}

void Movies::save(sim::Checkpoint& c) const {
  std::vector<int64_t> closed, frames;
  for (const auto& m : movies_) {
    closed.push_back(m->closed);
    frames.push_back(m->frames);
  }
  c.put_int("movies.done", static_cast<int64_t>(done_));
  c.put("movies.segments", closed);
  c.put("movies.frames", frames);
}

void Movies::restore(const sim::Checkpoint& c) {
  const int64_t done = c.integer("movies.done");
  if (done < 0 || done > static_cast<int64_t>(schedule_.size()))
    throw std::runtime_error("checkpoint: movies.done is out of range");
  done_ = static_cast<size_t>(done);
  const auto& closed = c.ints("movies.segments", movies_.size());
  const auto& frames = c.ints("movies.frames", movies_.size());
  for (size_t i = 0; i < movies_.size(); ++i) {
    Movie& m = *movies_[i];
    if (closed[i] < 0 || frames[i] < 0 || frames[i] > done)
      throw std::runtime_error("checkpoint: movies.segments or movies.frames is out of range");
    m.closed = closed[i], m.frames = frames[i];
    for (int64_t k = 0; k < m.closed; ++k)
      if (!std::filesystem::exists(m.segment(dir_, k)))
        throw std::runtime_error("the movie segment " + m.segment(dir_, k).string() + " is missing");
    // Segments begun after the checkpoint are dropped: their frames are made again.
    for (int64_t k = m.closed; std::filesystem::exists(m.segment(dir_, k)); ++k)
      std::filesystem::remove(m.segment(dir_, k));
  }
}

}  // namespace app
