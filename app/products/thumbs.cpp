#include "app/products/thumbs.h"

#include "app/control/warmup.h"

#include "app/scene/text.h"

#include <chrono>
#include <cmath>
#include <cstdio>

#include "io/data_file.h"
#include "io/output_file.h"
#include "app/products/picture.h"
#include "app/products/thumb_sheet.h"
#include "app/scene/drive_reader.h"
#include "app/scene/kernel_setup.h"
#include "render/renderer.h"
#include "io/hdf5.h"
#include "vibrobox/version.h"

namespace app {
namespace {


// "ST Sym, N = 1200, e = 0.8"; for several cells, each cell's drive.
std::string cells_caption(const Scene& scene) {
  const CellScene& c = scene.cells[0];
  if (scene.cells.size() == 1)
    return paper_drive_name(c.drive) + ", N = " + std::to_string(c.gas.n) + ", e = " + fmt("%g", c.gas.e);
  std::string out = std::to_string(scene.cells.size()) + " cells:";
  for (size_t i = 0; i < scene.cells.size(); ++i) {
    const CellScene& ci = scene.cells[i];  // its label where it has one, else its drive
    out += (i ? ", " : " ") + (ci.label.empty() ? paper_drive_name(ci.drive) : ci.label);
  }
  return out;
}

// The same from a data file's /parameters.
std::string data_caption(hid_t params) {
  sim::DriveParams d;
  d.law = sim::law_from_name(h5::read_string_attribute(params, "drive.law"));
  if (h5::has_attribute(params, "drive.asymmetry")) d.asymmetry = h5::read_double_attribute(params, "drive.asymmetry");
  const int n = static_cast<int>(h5::read_double_attribute(params, "gas.N"));
  return paper_drive_name(d) + ", N = " + std::to_string(n) + ", e = " + fmt("%g", h5::read_double_attribute(params, "gas.e"));
}

ImageSpec thumb_look(const ThumbOptions& o) {
  ImageSpec look;
  look.width = o.width, look.height = o.height;
  look.camera.preset = o.camera;  // auto: as images are framed, lying in a wide thumbnail
  look.labels = look.legend = look.overlay = false;
  return look;
}

// A scene: warm up every cell, run to the next asked phase, draw.
render::Image scene_thumb(const std::string& path, render::Renderer& renderer, const ThumbOptions& o,
                          render::TextChunks& text, std::vector<std::string>& caption) {
  const Scene scene = load_scene(path);
  std::vector<sim::Kernel> kernels;
  std::vector<sim::Kernel*> ptrs;
  kernels.reserve(scene.cells.size());
  double t0 = 0;
  for (const CellScene& c : scene.cells) {
    kernels.push_back(make_kernel(c));
    warm_up_kernel(kernels.back(), c, [] { return false; }, [](uint64_t) {});
    t0 = std::max(t0, kernels.back().time());
  }
  const sim::WallLaw& law = kernels[0].law();
  const double phase = o.phase == Moment::Apogee ? law.apogee_phase() : 0.0;
  double t = (std::floor(t0 / law.period()) + phase) * law.period();
  if (t < t0) t += law.period();
  std::vector<sim::Frame> frames;
  for (auto& k : kernels) {
    k.run({UINT64_MAX, t - k.time()});
    ptrs.push_back(&k);
  }
  for (auto& k : kernels) frames.push_back(k.frame());
  // The moment shown, as the images of a run say it (cell 1's).
  text.push_back({"time", fmt("%.17g", frames[0].time)});
  text.push_back({"phase", fmt("%.17g", frames[0].phase)});
  caption.push_back(cells_caption(scene));
  caption.push_back(moment_names().name(o.phase) + ", t = " + fmt("%.4g", frames[0].time));
  ImageSpec look = thumb_look(o);
  // Rough balls carry their marking, as in the scene's own pictures.
  for (const auto& c : scene.cells)
    if (c.gas.rough.any()) look.marking = true;
  return renderer.render(picture_of(scene, look, ptrs, frames, moment_names().name(o.phase)));
}

// A data file: its last snapshot, drawn where the cell was then.
render::Image data_thumb(const std::string& path, render::Renderer& renderer, const ThumbOptions& o,
                         std::vector<std::string>& caption) {
  h5::Handle f = io::open_data_file(path);
  std::vector<hsize_t> shape;
  if (!h5::exists(f.id(), "particles/all/position"))
    throw std::runtime_error("no trajectory in this file (its scene had data.trajectory = false): nothing to draw; "
                             "thumbnail the scene instead, or run it with data.trajectory = true");
  const auto r = h5::read_record(f.id(), "/particles/all/position/value", -1, &shape);
  if (shape.size() != 2 || shape[1] != 3) throw std::runtime_error("positions are not [N][3]");
  const auto v = h5::read_record(f.id(), "/particles/all/velocity/value", -1, &shape);
  if (v.size() != r.size()) throw std::runtime_error("velocities do not match positions");
  const auto offset = h5::read_record(f.id(), "/observables/wall_offset/value", -1, nullptr);
  const auto edges = h5::read_record(f.id(), "/particles/all/box/edges/value", -1, nullptr);
  if (offset.size() != 1 || edges.size() != 3) throw std::runtime_error("wall offset or box edges malformed");
  for (double x : r)
    if (!std::isfinite(x)) throw std::runtime_error("positions hold NaN or infinite values");
  h5::Handle params = h5::open_group(f.id(), "parameters");
  caption.push_back(data_caption(params.id()));
  const auto times = h5::read_record(f.id(), "/particles/all/position/time", -1, nullptr);
  const auto phase = h5::read_record(f.id(), "/observables/drive_phase/value", -1, nullptr);
  caption.push_back("last snapshot, t = " + fmt("%.4g", times.empty() ? NAN : times[0]) +
                    (phase.size() == 1 ? ", phase " + fmt("%.2f", phase[0]) : ""));
  double reach = 0.0;
  if (sim::moves(sim::law_from_name(h5::read_string_attribute(params.id(), "drive.law")))) reach = h5::read_double_attribute(params.id(), "drive.amplitude");
  std::vector<sim::Vec3> pos(r.size() / 3), vel(v.size() / 3);
  for (size_t i = 0; i < pos.size(); ++i) {
    pos[i] = sim::Vec3(r[3 * i], r[3 * i + 1], r[3 * i + 2]);
    vel[i] = sim::Vec3(v[3 * i], v[3 * i + 1], v[3 * i + 2]);
  }
  // A rough gas's file: the orientations too (w x y z), for the marking.
  std::vector<Eigen::Quaterniond> orient;
  if (h5::exists(f.id(), "particles/all/orientation")) {
    const auto q = h5::read_record(f.id(), "/particles/all/orientation/value", -1, &shape);
    if (shape.size() != 2 || shape[1] != 4 || q.size() / 4 != pos.size())
      throw std::runtime_error("orientations are not [N][4]");
    for (size_t i = 0; i < pos.size(); ++i) orient.push_back(stored_orientation(&q[4 * i], "an orientation"));
  }
  const ImageSpec look = thumb_look(o);
  render::Picture p;
  p.width = look.width, p.height = look.height;
  p.camera = look.camera;
  p.style.labels = p.style.legend = false;
  render::CellView c;
  c.box = Eigen::Vector3d(edges[0], edges[1], edges[2]);
  c.wall_offset = offset[0];
  c.reach = reach;
  c.positions = pos;
  c.velocities = vel;
  c.orientations = orient;
  p.cells.push_back(c);
  return renderer.render(p);
}

}  // namespace

int make_thumbnails(const std::vector<std::string>& inputs, const ThumbOptions& o) {
  std::filesystem::create_directories(o.out_dir);
  auto context = render::make_context(o.backend);
  render::Renderer renderer(*context);
  if (!o.quiet) std::fprintf(stderr, "vibrobox: rendering with %s\n", context->description().c_str());
  const std::vector<std::string> names = thumb_names(inputs);
  std::vector<Thumb> done;
  const auto start = std::chrono::steady_clock::now();
  for (size_t i = 0; i < inputs.size(); ++i) {
    const std::string& input = inputs[i];
    try {
      Thumb t{input, o.out_dir / names[i], {input}, {}};
      io::OutputFile file(t.file, o.force);
      render::TextChunks text = {{"Software", vibrobox::kSoftware}, {"source", input}};
      t.image = std::filesystem::path(input).extension() == ".toml" ? scene_thumb(input, renderer, o, text, t.caption)
                                                                    : data_thumb(input, renderer, o, t.caption);
      render::write_png(file.temp_path().string(), t.image, text, 1);
      file.commit();
      done.push_back(std::move(t));
    } catch (const std::exception& e) {
      const std::string what = e.what();
      std::fprintf(stderr, "vibrobox thumbs: %s (skipped)\n",
                   (what.rfind(input, 0) == 0 ? what : input + ": " + what).c_str());
    }
  }
  const size_t failed = inputs.size() - done.size();
  if (!o.sheet.empty() && !done.empty()) {
    write_sheet(done, o.sheet, o.force);
    if (!o.quiet) std::fprintf(stderr, "vibrobox thumbs: contact sheet %s (and .html)\n", o.sheet.c_str());
  }
  if (!o.quiet) {
    const double s = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
    std::fprintf(stderr, "vibrobox thumbs: %zu of %zu written to %s in %.2f s\n", done.size(), inputs.size(),
                 o.out_dir.c_str(), s);
  }
  return failed ? 1 : 0;
}

}  // namespace app
