// `vibrobox render DATA.h5 ...`: movies and images of stored runs, without simulating.
#include <memory>
#include <optional>
#include <string>
#include <vector>

#include "app/products/stored_render.h"
#include "cli/commands.h"

namespace cli {
namespace {

struct RenderArgs {
  app::RenderRequest request;
  bool movie = false, image = false;
  std::string from, to, out_dir;
  int64_t preview = 0;
};

int render(RenderArgs& a) {
  app::RenderRequest& r = a.request;
  for (const auto& f : r.files) check_data_input(f);
  check_out_folder("--out", a.out_dir);
  r.images = a.image;
  if (!a.from.empty()) r.from = a.from;
  if (!a.to.empty()) r.to = a.to;
  if (a.preview) r.preview = a.preview;
  if (!a.out_dir.empty()) r.out_dir = a.out_dir;
  return app::render_stored(r);
}

}  // namespace

Command add_render(CLI::App& root) {
  auto a = std::make_shared<RenderArgs>();
  CLI::App* c = root.add_subcommand("render", "movies and images of stored runs (data files with a trajectory), "
                                              "without simulating");
  c->add_option("files", a->request.files, "data files (.h5); several: the cells of one picture")->required();
  auto* movie = c->add_flag("--movie", a->movie, "the scene's [[movie]]s, or one of every stored snapshot (the default)");
  c->add_flag("--image", a->image, "the scene's [[image]]s, or one at perigee")->excludes(movie);
  c->add_option("--from", a->from, "movies start at this simulated time, or drive periods: 40, 10T (default: the first snapshot)");
  c->add_option("--to", a->to, "movies end at this time or period, instead of their duration");
  c->add_flag("--snapshots", a->request.snapshots,
              "movies of one frame per stored snapshot (their pace the file's, to its last snapshot unless --to)");
  c->add_option("--preview", a->preview, "write frame K (from 1) of each movie as a PNG, and no movie")
      ->check(CLI::PositiveNumber);
  c->add_option("--set", a->request.overrides,
                "change a key of the stored scene's [[image]], [[movie]] or [render]: image.1.size=[1920,1080], "
                "movie.1.color=\"speed\" (K one past the end adds an entry; repeatable)");
  c->add_option("--out", a->out_dir, "output folder (default: render/ beside the first file)");
  c->add_flag("--force", a->request.force, "overwrite existing outputs");
  c->add_flag("--quiet", a->request.quiet, "no log or progress on stderr");
  return {c, [a] { return render(*a); }};
}

}  // namespace cli
