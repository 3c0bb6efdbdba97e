#include "cli/cli.h"

#include <CLI/CLI.hpp>
#include <algorithm>
#include <cstdio>
#include <filesystem>
#include <iostream>

#include "app/products/figures.h"
#include "io/output_file.h"
#include "app/scene/param_reader.h"
#include "app/run/pipeline.h"
#include "app/scene/scene.h"
#include "app/study/slurm.h"
#include "app/study/slurm_task.h"
#include "app/products/summary.h"
#include "app/study/sweep.h"
#include "app/study/sweep_status.h"
#include "app/products/thumbs.h"
#include "render/video.h"
#include "bench/bench.h"

namespace app {

int main_cli(int argc, char** argv) {
  CLI::App cli{"vibrobox: event-driven simulation and movies of vibrated granular gases"};
  cli.require_subcommand(1);

  std::string scene_path, out_dir, bench_what;
  std::vector<std::string> overrides;
  bool quiet = false, force = false;

  CLI::App* run = cli.add_subcommand("run", "simulate a scene and write its outputs");
  run->add_option("scene", scene_path, "scene file (TOML)")->required();
  run->add_option("--out", out_dir, "output folder (default out/<scene name>)");
  run->add_option("--set", overrides, "override a scene key: KEY=VALUE (repeatable)");
  run->add_flag("--quiet", quiet, "no progress on stderr");
  run->add_flag("--force", force, "overwrite existing outputs");
  bool resume = false;
  run->add_flag("--resume", resume, "continue an interrupted run from its last checkpoint (<name>.partial.h5)");

  CLI::App* check = cli.add_subcommand("check", "validate a scene and exit");
  check->add_option("scene", scene_path, "scene file (TOML)")->required();
  check->add_option("--set", overrides, "override a scene key: KEY=VALUE (repeatable)");

  std::vector<std::string> plot_files;
  std::string figure, format = "png";
  CLI::App* plot = cli.add_subcommand("plot", "draw a figure from data files, without simulating");
  plot->add_option("files", plot_files, "data files (.h5)")->required();
  std::vector<std::string> all_figures = figure_names();
  for (const auto& n : animated_figure_names()) all_figures.push_back(n);
  plot->add_option("--figure", figure, "figure name")->required()->check(CLI::IsMember(all_figures));
  plot->add_option("--format", format, "png, pdf, svg; mp4 for the phase animations")
      ->check(CLI::IsMember({"png", "pdf", "svg", "mp4"}));
  int cycles = 4, fps = 12;
  plot->add_option("--cycles", cycles, "mp4: drive cycles shown")->check(CLI::Range(1, 1000));
  plot->add_option("--fps", fps, "mp4: frames per second")->check(CLI::Range(1, 120));
  plot->add_option("--out", out_dir, "output folder (default: the first file's)");
  plot->add_flag("--force", force, "overwrite an existing figure");

  std::string sweep_path;
  int jobs = 0;
  CLI::App* sweep = cli.add_subcommand("sweep", "run a study: many cases, one figure set");
  sweep->add_option("sweep", sweep_path, "sweep file (TOML)")->required();
  sweep->add_option("--out", out_dir, "output folder (default out/<sweep name>)");
  sweep->add_option("--jobs", jobs, "cases at once (default: one per core)")->check(CLI::Range(1, 256));
  sweep->add_flag("--quiet", quiet, "no progress on stderr");
  std::string backend = "local";
  SlurmOptions slurm;
  bool sweep_status = false, assemble = false;
  std::string run_cases;
  int task = -1;
  sweep->add_option("--backend", backend, "local (default) or slurm (a job array through sbatch)")
      ->check(CLI::IsMember({"local", "slurm"}));
  sweep->add_option("--partition", slurm.partition, "slurm: the partition");
  sweep->add_option("--time", slurm.time, "slurm: time limit per task (sbatch --time)");
  sweep->add_option("--mem", slurm.mem, "slurm: memory per task (sbatch --mem)");
  sweep->add_option("--cases-per-task", slurm.cases_per_task, "slurm: cases run by one array task (default 1)")
      ->check(CLI::Range(1, 100000));
  sweep->add_option("--emit-script", slurm.emit_script, "slurm: write the sbatch scripts there, submit nothing");
  sweep->add_flag("--status", sweep_status, "print each case's state (done, running, queued, failed, pending)");
  // Internal: what the Slurm jobs run.
  sweep->add_option("--run-cases", run_cases)->group("");
  sweep->add_option("--task", task)->group("");
  sweep->add_flag("--assemble", assemble)->group("");

  std::vector<std::string> thumb_inputs;
  std::string size = "320x180", thumb_phase = "perigee";
  CLI::App* thumbs = cli.add_subcommand("thumbs", "batch thumbnails of scenes or data files");
  thumbs->add_option("inputs", thumb_inputs, "scenes (.toml) or data files (.h5)")->required();
  thumbs->add_option("--size", size, "WxH (default 320x180)");
  thumbs->add_option("--out", out_dir, "output folder (default out/thumbs)");
  thumbs->add_option("--phase", thumb_phase, "scenes: perigee or apogee")->check(CLI::IsMember({"perigee", "apogee"}));
  thumbs->add_flag("--force", force, "overwrite existing thumbnails");
  thumbs->add_flag("--quiet", quiet, "no summary on stderr");

  std::string data_path;
  CLI::App* stats = cli.add_subcommand("stats", "summarise the statistics of a data file");
  stats->add_option("file", data_path, "data file (.h5)")->required();

  CLI::App* bench = cli.add_subcommand("bench", "print benchmark figures");
  bench->add_option("what", bench_what, "kernel")->required()->check(CLI::IsMember({"kernel", "render", "plot", "movie", "tradeoff", "checkpoint"}));

  try {
    cli.parse(argc, argv);
  } catch (const CLI::ParseError& e) {
    return cli.exit(e);
  }

  try {
    if (*run) {
      if (is_sweep_file(scene_path))
        throw SceneError(scene_path + ": a sweep file (it names a base scene): use vibrobox sweep");
      const Scene scene = load_scene(scene_path, overrides);
      return run_scene(scene, {out_dir, force, quiet, resume});
    }
    if (*check) {
      if (is_sweep_file(scene_path)) {
        if (!overrides.empty()) throw SceneError("--set applies to scenes, not to sweep files");
        const Sweep sw = load_sweep(scene_path);  // validates every case
        std::printf("%s: ok (a sweep of %zu cases over %s)\n", scene_path.c_str(), sw.cases.size(),
                    sw.base.string().c_str());
        return 0;
      }
      const Scene scene = load_scene(scene_path, overrides);
      for (const std::string& w : scene.warnings)
        std::fprintf(stderr, "vibrobox: warning: %s\n", w.c_str());
      std::printf("%s: ok (%s, N = %d, e = %g, drive %s, V_e = %g)\n", scene_path.c_str(),
                  scene.name.c_str(), scene.gas.n, scene.gas.e, scene.drive.law.c_str(),
                  scene.drive.v_scale());
      return 0;
    }
    if (*plot) {
      std::vector<RunData> runs;
      for (const auto& f : plot_files) runs.push_back(read_run_data(f));
      const std::filesystem::path dir =
          out_dir.empty() ? std::filesystem::path(plot_files[0]).parent_path() : std::filesystem::path(out_dir);
      const bool animated = std::find(animated_figure_names().begin(), animated_figure_names().end(), figure) !=
                            animated_figure_names().end();
      if (animated != (format == "mp4"))
        throw std::runtime_error(animated ? "figure " + figure + " is a movie: use --format mp4"
                                          : "--format mp4 is for the phase animations (" +
                                                animated_figure_names()[0] + ", " + animated_figure_names()[1] + ")");
      if (animated) {
        if (runs.size() != 1) throw std::runtime_error("figure " + figure + " takes 1 data file");
        const auto frames = make_animation(figure, runs[0]);
        const std::filesystem::path dir =
            out_dir.empty() ? std::filesystem::path(plot_files[0]).parent_path() : std::filesystem::path(out_dir);
        if (!dir.empty()) std::filesystem::create_directories(dir);
        io::OutputFile file(dir / (figure + ".mp4"), force);
        render::VideoEncoder video(file.temp_path().string(),
                                   {frames[0].width, frames[0].height, fps, 20, "veryfast"});
        for (int c = 0; c < cycles; ++c)
          for (const auto& f : frames) video.add(render::rasterize(f));
        video.finish();
        file.commit();
        std::printf("%s\n", file.final_path().string().c_str());
        return 0;
      }
      const render::Figure fig = make_figure(figure, runs);  // refuses unfit inputs first
      warn_if_empty(fig, figure);
      if (!dir.empty()) std::filesystem::create_directories(dir);
      io::OutputFile file(dir / (figure + "." + format), force);
      render::save_figure(fig, file.temp_path().string(), format);
      file.commit();
      std::printf("%s\n", file.final_path().string().c_str());
      return 0;
    }
    if (*thumbs) {
      ThumbOptions o;
      int w = 0, h = 0;
      char x = 0, extra = 0;
      if (std::sscanf(size.c_str(), "%d%c%d%c", &w, &x, &h, &extra) != 3 || x != 'x' || w < 16 || h < 16 ||
          w > 16384 || h > 16384)
        throw std::runtime_error("--size " + size + ": expected WxH, each in [16, 16384], e.g. 320x180");
      o.width = w, o.height = h, o.phase = thumb_phase, o.force = force, o.quiet = quiet;
      if (!out_dir.empty()) o.out_dir = out_dir;
      return make_thumbnails(thumb_inputs, o);
    }
    if (*sweep) {
      const Sweep sw = load_sweep(sweep_path);
      const std::string self = std::filesystem::read_symlink("/proc/self/exe").string();
      const std::filesystem::path out = sweep_out_dir(sw, out_dir);
      if (sweep_status) return print_sweep_status(sw, out);
      if (assemble) return assemble_sweep(sw, out, quiet);
      if (!run_cases.empty()) return run_slurm_task(sw, out, run_cases, task, slurm.cases_per_task, self, quiet);
      if (!slurm.emit_script.empty()) backend = "slurm";
      if (backend == "slurm") return submit_sweep(sw, out, slurm, self);
      for (const char* o : {"--partition", "--time", "--mem", "--cases-per-task"})
        if (sweep->count(o)) throw std::runtime_error(std::string(o) + " is for --backend slurm");
      return run_sweep(sw, {out_dir, jobs, quiet}, self);
    }
    if (*stats) {
      print_stats_summary(data_path, std::cout);
      return 0;
    }
    if (*bench) return bench::run(bench_what, std::cout);
  } catch (const SceneError& e) {
    std::fprintf(stderr, "vibrobox: %s\n", e.what());
    return 2;
  } catch (const std::exception& e) {
    std::fprintf(stderr, "vibrobox: error: %s\n", e.what());
    return 1;
  }
  return 0;
}

}  // namespace app
