// `vibrobox run` and `vibrobox check`.
#include <cstdio>
#include <memory>
#include <string>
#include <vector>

#include "app/run/pipeline.h"
#include "app/scene/param_reader.h"
#include "app/scene/scene.h"
#include "app/study/sweep.h"
#include "cli/commands.h"

namespace cli {
namespace {

struct RunArgs {
  std::string scene;
  std::vector<std::string> overrides;
  app::RunOptions options;
  std::string out_dir;
};

int run(const RunArgs& a) {
  if (app::is_sweep_file(a.scene))
    throw app::SceneError(a.scene + ": a sweep file (it names a base scene): use vibrobox sweep");
  check_out_folder("--out", a.out_dir);
  const app::Scene scene = app::load_scene(a.scene, a.overrides);
  app::RunOptions o = a.options;
  o.out_dir = a.out_dir;
  o.overrides = a.overrides;
  return app::run_scene(scene, o);
}

int check(const std::string& path, const std::vector<std::string>& overrides) {
  if (app::is_sweep_file(path)) {
    if (!overrides.empty()) throw app::SceneError("--set applies to scenes, not to sweep files");
    const app::Sweep sw = app::load_sweep(path);  // validates every case
    std::printf("%s: ok (a sweep of %zu cases over %s)\n", path.c_str(), sw.cases.size(),
                sw.base.string().c_str());
    return 0;
  }
  const app::Scene scene = app::load_scene(path, overrides);
  for (const std::string& w : scene.warnings) std::fprintf(stderr, "vibrobox: warning: %s\n", w.c_str());
  std::printf("%s: ok (%s, N = %d, e = %g, drive %s, V_e = %g)\n", path.c_str(), scene.name.c_str(),
              scene.gas.n, scene.gas.e, sim::law_name(scene.drive.law).c_str(), scene.drive.v_scale());
  return 0;
}

}  // namespace

Command add_run(CLI::App& root) {
  auto a = std::make_shared<RunArgs>();
  CLI::App* c = root.add_subcommand("run", "simulate a scene and write its outputs");
  c->add_option("scene", a->scene, "scene file (TOML)")->required();
  c->add_option("--out", a->out_dir, "output folder (default out/<scene name>)");
  c->add_option("--set", a->overrides, "override a scene key: KEY=VALUE (repeatable)");
  c->add_flag("--quiet", a->options.quiet, "no progress on stderr");
  c->add_flag("--force", a->options.force, "overwrite existing outputs");
  c->add_flag("--resume", a->options.resume,
              "continue an interrupted run from its last checkpoint (<name>.partial.h5)");
  return {c, [a] { return run(*a); }};
}

Command add_check(CLI::App& root) {
  auto path = std::make_shared<std::string>();
  auto overrides = std::make_shared<std::vector<std::string>>();
  CLI::App* c = root.add_subcommand("check", "validate a scene and exit");
  c->add_option("scene", *path, "scene file (TOML)")->required();
  c->add_option("--set", *overrides, "override a scene key: KEY=VALUE (repeatable)");
  return {c, [path, overrides] { return check(*path, *overrides); }};
}

}  // namespace cli
