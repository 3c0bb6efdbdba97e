#include "app/products/images.h"

#include "app/control/run_control.h"

#include <cmath>
#include <cstdio>
#include <stdexcept>

#include "app/products/picture.h"
#include "app/scene/text.h"
#include "render/renderer.h"
#include "vibrobox/version.h"

namespace app {
namespace {

// The first time at or after t0 at which the drive is at the given phase.
double next_phase_time(const sim::WallLaw& law, double t0, double phase) {
  const double T = law.period();
  double t = (std::floor(t0 / T) + phase) * T;
  if (t < t0 - 1e-9 * T) t += T;
  return t;
}


}  // namespace

ImageJobs::ImageJobs(const Scene& scene, const std::vector<sim::Kernel*>& kernels, double t0,
                     const std::filesystem::path& dir, bool force)
    : scene_(scene) {
  const sim::WallLaw& law = kernels[0]->law();
  for (const ImageSpec& spec : scene.images) {
    std::vector<std::pair<std::string, double>> moments;
    // After the runs: their moment is known once every run has ended (finish).
    for (const Moment p : spec.phases)
      moments.emplace_back(moment_names().name(p), spec.after_run ? NAN : next_phase_time(law, t0, phase_of(law, p)));
    for (double t : spec.times) {
      if (t < t0)
        throw std::runtime_error("image " + spec.name + ": time " + fmt("%g", t) +
                                 " is before the end of the warm-up (t = " + fmt("%g", t0) + ")");
      moments.emplace_back("t" + fmt("%g", t), t);
    }
    for (size_t m = 0; m < moments.size(); ++m) {
      const auto& [moment, time] = moments[m];
      auto job = std::make_unique<Job>(Job{&spec, moment, time, std::vector<Capture>(kernels.size()), nullptr});
      job->after_run = spec.after_run && m < spec.phases.size();
      job->file = std::make_unique<io::OutputFile>(dir / (spec.name + "-" + moment + ".png"), force);
      if (!job->after_run) schedule(*job, kernels);
      jobs_.push_back(std::move(job));
    }
  }
}

double ImageJobs::phase_of(const sim::WallLaw& law, Moment m) { return m == Moment::Perigee ? 0.0 : law.apogee_phase(); }

// Each cell's capture of the job, at its moment.
void ImageJobs::schedule(Job& job, const std::vector<sim::Kernel*>& kernels) {
  for (size_t i = 0; i < kernels.size(); ++i) {
    Capture* c = &job.cells[i];
    if (c->taken) continue;
    const sim::WallLaw* cell_law = &kernels[i]->law();
    kernels[i]->subscribe(sim::SamplingRule::once_after(std::max(0.0, job.time - kernels[i]->time())),
                          [c, cell_law](const sim::Frame& f) {
                            const CellState state = state_of(f, *cell_law);
                            c->taken = true;
                            c->time = state.time, c->phase = state.phase, c->offset = state.offset;
                            c->direction = state.direction;
                            c->r.assign(f.positions.begin(), f.positions.end());
                            c->v.assign(f.velocities.begin(), f.velocities.end());
                            c->w.assign(f.angular_velocities.begin(), f.angular_velocities.end());
                            c->q.assign(f.orientations.begin(), f.orientations.end());
                          });
  }
}

ImageJobs::~ImageJobs() = default;

void ImageJobs::save(sim::Checkpoint& c, size_t cell) const {
  for (size_t j = 0; j < jobs_.size(); ++j) {
    const Capture& k = jobs_[j]->cells[cell];
    const std::string p = "image." + std::to_string(j) + ".";
    // An image after the runs: its moment once chosen (NaN before), so that a resume keeps it.
    if (jobs_[j]->after_run) c.put(p + "moment", std::vector<double>{jobs_[j]->time});
    c.put_int(p + "taken", k.taken ? 1 : 0);
    c.put(p + "state", std::vector<double>{k.time, k.phase, k.offset, k.direction});
    c.put(p + "r", std::span<const double>(k.r.empty() ? nullptr : k.r[0].data(), 3 * k.r.size()));
    c.put(p + "v", std::span<const double>(k.v.empty() ? nullptr : k.v[0].data(), 3 * k.v.size()));
    if (!scene_.cells[cell].gas.rough.any()) continue;  // a smooth gas's checkpoint as it was
    c.put(p + "w", std::span<const double>(k.w.empty() ? nullptr : k.w[0].data(), 3 * k.w.size()));
    std::vector<double> q;
    for (const auto& o : k.q) q.insert(q.end(), {o.w(), o.x(), o.y(), o.z()});
    c.put(p + "q", q);
  }
}

void ImageJobs::restore(const sim::Checkpoint& c, size_t cell) {
  for (size_t j = 0; j < jobs_.size(); ++j) {
    Capture& k = jobs_[j]->cells[cell];
    const std::string p = "image." + std::to_string(j) + ".";
    if (c.has(p + "moment")) jobs_[j]->time = c.real(p + "moment");
    k.taken = c.integer(p + "taken") != 0;
    const auto& state = c.reals(p + "state", 4);
    k.time = state[0], k.phase = state[1], k.offset = state[2], k.direction = state[3];
    const size_t n = k.taken ? 3 * static_cast<size_t>(scene_.cells[cell].gas.n) : 0;
    const auto& r = c.reals(p + "r", n);
    const auto& v = c.reals(p + "v", n);
    k.r.resize(n / 3), k.v.resize(n / 3);
    for (size_t i = 0; i < n / 3; ++i) {
      k.r[i] = sim::Vec3(r[3 * i], r[3 * i + 1], r[3 * i + 2]);
      k.v[i] = sim::Vec3(v[3 * i], v[3 * i + 1], v[3 * i + 2]);
    }
    k.w.clear(), k.q.clear();
    if (!scene_.cells[cell].gas.rough.any()) continue;
    const auto& w = c.reals(p + "w", n);
    const auto& q = c.reals(p + "q", n / 3 * 4);
    for (size_t i = 0; i < n / 3; ++i) {
      k.w.emplace_back(w[3 * i], w[3 * i + 1], w[3 * i + 2]);
      k.q.push_back(stored_orientation(&q[4 * i], "checkpoint: an image's orientation"));
    }
  }
}

bool ImageJobs::finish(const std::vector<sim::Kernel*>& kernels, bool quiet, const std::atomic<bool>& interrupted) {
  if (jobs_.empty()) return true;
  // Images after the runs: the first such phase at or after the end of every cell's run.
  double end = 0;
  for (const sim::Kernel* k : kernels) end = std::max(end, k->time());
  for (const auto& job : jobs_)
    if (job->after_run) {
      if (std::isnan(job->time))
        job->time = next_phase_time(kernels[0]->law(), end,
                                    phase_of(kernels[0]->law(), moment_names().value(job->moment)));
      schedule(*job, kernels);
    }
  // Captures still due: run those kernels on until the moment (past the end of their run).
  for (const auto& job : jobs_)
    for (size_t i = 0; i < kernels.size(); ++i)
      if (!job->cells[i].taken) {
        // A little past the moment: the capture's own time was rounded when it was scheduled.
        const double margin = 1e-9 * kernels[i]->law().period();
        if (!run_until(*kernels[i], std::max(job->time, kernels[i]->time()) + margin, interrupted, i)) return false;
      }
  std::unique_ptr<render::GlContext> context = render::make_context(scene_.render.backend, scene_.render.device);
  render::Renderer renderer(*context);
  if (!quiet) render::log_context(*context);
  std::string seeds;
  for (const auto& c : scene_.cells) seeds += (seeds.empty() ? "" : ",") + std::to_string(c.gas.seed);
  const render::TextChunks text = {{"Software", vibrobox::kSoftware}, {"scene", scene_.resolved_toml()}, {"seed", seeds}};
  for (const auto& job : jobs_) {
    const ImageSpec& spec = *job->spec;
    std::vector<CellState> cells;
    for (size_t i = 0; i < kernels.size(); ++i) {
      const Capture& c = job->cells[i];
      if (!c.taken) throw std::runtime_error("image " + spec.name + ": no frame at t = " + fmt("%g", job->time));
      cells.push_back({c.r, c.v, c.time, c.phase, c.offset, c.direction, c.w, c.q});
    }
    const render::Picture p = picture_of(scene_, spec, kernels, cells, job->moment);
    // The moment drawn, per cell: absolute time, drive phase, lab z of the lower wall.
    render::TextChunks chunks = text;
    std::string times, phases, offsets;
    for (const CellState& c : cells) {
      const std::string sep = times.empty() ? "" : ",";
      times += sep + fmt("%.17g", c.time), phases += sep + fmt("%.17g", c.phase), offsets += sep + fmt("%.17g", c.offset);
    }
    chunks.insert(chunks.end(), {{"time", times}, {"phase", phases}, {"wall_offset", offsets}});
    render::write_png(job->file->temp_path().string(), renderer.render(p), chunks);
    job->file->commit();
    if (!quiet) std::fprintf(stderr, "vibrobox: wrote %s\n", job->file->final_path().string().c_str());
  }
  return true;
}

}  // namespace app
