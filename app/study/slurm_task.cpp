#include "app/study/slurm_task.h"

#include <signal.h>

#include <atomic>
#include <csignal>
#include <cstdio>
#include <stdexcept>

#include "app/study/process.h"
#include "app/study/slurm.h"
#include "app/study/study_report.h"
#include "app/study/sweep.h"
#include "app/study/sweep_case.h"

namespace app {

namespace fs = std::filesystem;

namespace {

// SIGTERM (Slurm at a task's time limit): passed on to the case being run, which checkpoints and
// stops; the task then records it and runs no further case.
std::atomic<pid_t> running_case{-1};
std::atomic<bool> terminated{false};

extern "C" void on_sigterm(int) {
  terminated = true;
  const pid_t pid = running_case;
  if (pid > 0) kill(pid, SIGTERM);
}

std::string run_case_forwarding_sigterm(const std::string& self, const fs::path& dir, const SweepCase& c) {
  prepare_case(dir, c);
  if (terminated) return "not started (SIGTERM)";  // nothing recorded: the case stays pending
  const pid_t pid = spawn_case(self, dir);
  running_case = pid;
  if (terminated && pid > 0) kill(pid, SIGTERM);  // arrived while it was being started
  std::string message = pid < 0 ? "cannot start " + self : wait_child(pid);
  running_case = -1;
  if (terminated && !message.empty()) message += " (stopped by SIGTERM; its checkpoint is kept, submit again to resume)";
  record_end(dir, c, message);
  return message;
}

}  // namespace

int run_slurm_task(const Sweep& sw, const fs::path& out, const fs::path& cases_file, int task,
                   int per_task, const std::string& self, bool quiet) {
  const std::vector<std::string> names = read_case_list(cases_file);
  if (names.empty()) throw std::runtime_error("no cases in " + cases_file.string());
  const size_t first = static_cast<size_t>(task) * per_task;
  if (task < 0 || first >= names.size())
    throw std::runtime_error("task " + std::to_string(task) + " is past the " +
                             std::to_string(names.size()) + " cases of " + cases_file.string());
  std::signal(SIGTERM, on_sigterm);
  bool failed = false;
  for (size_t k = first; k < std::min(names.size(), first + per_task) && !terminated; ++k) {
    // The case as the sweep file says now (its folder and scene written again).
    const SweepCase* c = nullptr;
    for (const auto& sc : sw.cases)
      if (sc.name == names[k]) c = &sc;
    if (!c) {
      std::fprintf(stderr, "vibrobox sweep: %s is no longer a case of %s\n", names[k].c_str(),
                   sw.file.c_str());
      failed = true;
      continue;
    }
    const std::string message = run_case_forwarding_sigterm(self, case_dir(out, *c), *c);
    failed |= !message.empty();
    if (!quiet)
      std::fprintf(
          stderr, "vibrobox sweep: %s %s%s\n", c->name.c_str(), message.empty() ? "done" : "failed",
          message.empty()
              ? ""
              : (": " + message + ", see " + (case_dir(out, *c) / "case.log").string()).c_str());
  }
  if (terminated) return 128 + SIGTERM;
  return failed ? 1 : 0;
}

int assemble_sweep(const Sweep& sw, const fs::path& out, bool quiet) {
  const std::vector<CaseStatus> st = case_states(sw, out);
  size_t done = 0;
  for (const auto& s : st) done += s.state == "done";
  write_study_report(sw, st, out, quiet);
  if (!quiet)
    std::fprintf(stderr, "vibrobox sweep: %zu of %zu cases done\n", done, sw.cases.size());
  return done == sw.cases.size() ? 0 : 1;
}

}  // namespace app
