// `vibrobox sweep FILE`: a study, run here (--jobs) or submitted to Slurm; its status; and what
// the Slurm array tasks themselves run (--run-cases, --assemble).
#include <filesystem>
#include <memory>
#include <stdexcept>
#include <string>

#include "app/study/slurm.h"
#include "app/study/slurm_task.h"
#include "app/study/sweep.h"
#include "app/study/sweep_status.h"
#include "cli/commands.h"

namespace cli {
namespace {

struct SweepArgs {
  std::string path, out_dir, backend = "local", run_cases;
  int jobs = 0, task = -1;
  bool quiet = false, status = false, assemble = false;
  app::SlurmOptions slurm;
};

int sweep(const SweepArgs& a, const CLI::App& c) {
  check_out_folder("--out", a.out_dir);
  const app::Sweep sw = app::load_sweep(a.path);
  const std::string self = std::filesystem::read_symlink("/proc/self/exe").string();
  const std::filesystem::path out = app::sweep_out_dir(sw, a.out_dir);
  if (a.status) return app::print_sweep_status(sw, out);
  if (a.assemble) return app::assemble_sweep(sw, out, a.quiet);
  if (!a.run_cases.empty()) return app::run_slurm_task(sw, out, a.run_cases, a.task, a.slurm.cases_per_task, self, a.quiet);
  if (a.backend == "slurm" || !a.slurm.emit_script.empty()) return app::submit_sweep(sw, out, a.slurm, self);
  for (const char* o : {"--partition", "--time", "--mem", "--cases-per-task"})
    if (c.count(o)) throw std::runtime_error(std::string(o) + " is for --backend slurm");
  return app::run_sweep(sw, {a.out_dir, a.jobs, a.quiet}, self);
}

}  // namespace

Command add_sweep(CLI::App& root) {
  auto a = std::make_shared<SweepArgs>();
  CLI::App* c = root.add_subcommand("sweep", "run a study: many cases, one figure set");
  c->add_option("sweep", a->path, "sweep file (TOML)")->required();
  c->add_option("--out", a->out_dir, "output folder (default out/<sweep name>)");
  c->add_option("--jobs", a->jobs, "cases at once (default: one per core)")->check(CLI::Range(1, 256));
  c->add_flag("--quiet", a->quiet, "no progress on stderr");
  c->add_option("--backend", a->backend, "local (default) or slurm (a job array through sbatch)")
      ->check(CLI::IsMember({"local", "slurm"}));
  c->add_option("--partition", a->slurm.partition, "slurm: the partition");
  c->add_option("--time", a->slurm.time, "slurm: time limit per task (sbatch --time)");
  c->add_option("--mem", a->slurm.mem, "slurm: memory per task (sbatch --mem)");
  c->add_option("--cases-per-task", a->slurm.cases_per_task, "slurm: cases run by one array task (default 1)")
      ->check(CLI::Range(1, 100000));
  c->add_option("--emit-script", a->slurm.emit_script, "slurm: write the sbatch scripts there, submit nothing");
  c->add_flag("--status", a->status, "print each case's state (done, running, queued, failed, pending)");
  // Internal: what the Slurm jobs run.
  c->add_option("--run-cases", a->run_cases)->group("");
  c->add_option("--task", a->task)->group("");
  c->add_flag("--assemble", a->assemble)->group("");
  return {c, [a, c] { return sweep(*a, *c); }};
}

}  // namespace cli
