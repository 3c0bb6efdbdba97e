#include "app/movies.h"

#include <algorithm>
#include <cmath>
#include <condition_variable>
#include <cstdio>
#include <deque>
#include <mutex>
#include <thread>

#include "app/output.h"
#include "app/picture.h"
#include "app/progress.h"
#include "render/renderer.h"
#include "render/video.h"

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

struct MovieRun {
  const MovieSpec* spec;
  std::vector<double> times;  // absolute, one per frame
  std::unique_ptr<OutputFile> file;
  std::unique_ptr<EncoderThread> encoder;
};

std::vector<double> frame_times(const MovieSpec& m, const sim::WallLaw& law, double t0) {
  std::vector<double> t;
  const int64_t n = m.frame_count();
  const double T = law.period();
  if (m.frames == "stroboscopic") {
    double first = (std::floor(t0 / T) + m.phase) * T;
    if (first < t0) first += T;
    for (int64_t k = 0; k < n; ++k) t.push_back(first + k * T);
  } else {
    const double dt = m.time_per_second / m.fps;
    for (int64_t k = 0; k < n; ++k) t.push_back(t0 + k * dt);
  }
  return t;
}

}  // namespace

bool make_movies(const Scene& scene, const std::vector<sim::Kernel*>& kernels,
                 const std::filesystem::path& dir, bool force, bool quiet,
                 const std::atomic<bool>& interrupted) {
  if (scene.movies.empty()) return true;
  double t0 = 0;
  for (const sim::Kernel* k : kernels) t0 = std::max(t0, k->time());
  std::vector<MovieRun> movies;
  for (const MovieSpec& m : scene.movies) {
    MovieRun run{&m, frame_times(m, kernels[0]->law(), t0), nullptr, nullptr};
    run.file = std::make_unique<OutputFile>(dir / (m.name + ".mp4"), force);
    movies.push_back(std::move(run));
  }
  auto context = render::make_context();
  render::Renderer renderer(*context);
  for (MovieRun& m : movies)
    m.encoder = std::make_unique<EncoderThread>(
        m.file->temp_path().string(),
        render::VideoSettings{m.spec->look.width, m.spec->look.height, m.spec->fps, m.spec->crf, m.spec->preset});
  // Every frame of every movie, in time order.
  std::vector<std::pair<double, size_t>> schedule;
  for (size_t i = 0; i < movies.size(); ++i)
    for (double t : movies[i].times) schedule.emplace_back(t, i);
  std::stable_sort(schedule.begin(), schedule.end());
  Progress progress("movie", static_cast<double>(schedule.size()), quiet);
  size_t done = 0;
  for (const auto& [t, i] : schedule) {
    if (interrupted) break;
    std::vector<sim::Frame> frames;
    for (sim::Kernel* k : kernels) {
      // A hair past the frame time: the schedule was computed in absolute time.
      if (t > k->time()) k->run({UINT64_MAX, t - k->time()});
      frames.push_back(k->frame());
    }
    const render::Picture p = picture_of(scene, movies[i].spec->look, kernels, frames, "");
    movies[i].encoder->push(renderer.render(p));
    progress.update(static_cast<double>(++done));
  }
  if (!interrupted) progress.finish();
  for (MovieRun& m : movies) {
    m.encoder->finish();
    m.file->commit();
    if (!quiet)
      std::fprintf(stderr, "%svibrobox: wrote %s (%lld frames%s)\n", interrupted ? "\n" : "",
                   m.file->final_path().string().c_str(), static_cast<long long>(m.encoder->frames()),
                   interrupted ? ", interrupted" : "");
  }
  return !interrupted;
}

}  // namespace app
