#include "app/study/sweep_status.h"

#include <unistd.h>

#include <cstdio>
#include <map>
#include <sstream>

#include "app/study/process.h"
#include "app/study/slurm.h"
#include "app/study/sweep.h"
#include "app/study/sweep_case.h"

namespace app {
namespace {

namespace fs = std::filesystem;

// array job id -> task -> Slurm state (RUNNING, PENDING, COMPLETED, TIMEOUT, ...).
using TaskStates = std::map<std::string, std::map<int, std::string>>;

// Lines "A|T|STATE" (squeue) or "A_T|STATE" (sacct) of the recorded arrays; ranges are skipped.
void parse_line(const std::string& line, const std::map<std::string, bool>& wanted,
                TaskStates& into) {
  std::string a = line, t, state;
  const size_t bar = line.rfind('|');
  if (bar == std::string::npos) return;
  state = line.substr(bar + 1);
  a = line.substr(0, bar);
  const size_t sep = a.find_first_of("|_");
  if (sep == std::string::npos) return;
  t = a.substr(sep + 1), a = a.substr(0, sep);
  if (!wanted.count(a) || t.empty() || t.find_first_not_of("0123456789") != std::string::npos)
    return;
  state = state.substr(0, state.find(' '));  // sacct: "CANCELLED by 0"
  into[a][std::stoi(t)] = state;
}

TaskStates ask(const std::vector<std::string>& args, const std::map<std::string, bool>& wanted,
               std::vector<std::string>* notes) {
  TaskStates states;
  if (find_on_path(args[0]).empty()) {
    if (notes) notes->push_back(args[0] + ": not on PATH");
    return states;
  }
  const CommandResult r = run_command(args);
  if (r.status != 0) {
    if (notes) notes->push_back(args[0] + ": " + r.err.substr(0, r.err.find('\n')));
    return states;
  }
  std::istringstream in(r.out);
  for (std::string line; std::getline(in, line);) parse_line(line, wanted, states);
  return states;
}

bool is_live(const std::string& s) {
  return s != "COMPLETED" && s.find("FAIL") == std::string::npos && s != "TIMEOUT" &&
         s != "CANCELLED" && s != "OUT_OF_MEMORY" && s != "PREEMPTED" && s != "DEADLINE" &&
         s != "BOOT_FAIL";
}

std::string state_of(const TaskStates& states, const std::string& array, int task) {
  const auto a = states.find(array);
  if (a == states.end()) return "";
  const auto t = a->second.find(task);
  return t == a->second.end() ? "" : t->second;
}

}  // namespace

std::vector<CaseStatus> slurm_case_states(const Sweep& sw, const fs::path& out,
                                          std::vector<std::string>* notes) {
  std::vector<CaseStatus> st = case_states(sw, out);
  const std::vector<SlurmJob> jobs = read_jobs(out);
  if (jobs.empty()) return st;
  std::map<std::string, bool> wanted;
  std::string ids;
  for (const auto& j : jobs)
    wanted[j.array_id] = true, ids += (ids.empty() ? "" : ",") + j.array_id;
  // Live tasks from squeue (one line per array task), ended ones from sacct where it works.
  const TaskStates live =
      ask({"squeue", "-h", "-r", "-u", std::to_string(getuid()), "-o", "%F|%K|%T"}, wanted, notes);
  const TaskStates ended =
      ask({"sacct", "-n", "-P", "-X", "-j", ids, "-o", "JobID,State"}, wanted, notes);
  // Each case's latest submission: the recorded job and the task it is in.
  std::map<std::string, std::pair<const SlurmJob*, int>> latest;
  for (const auto& j : jobs) {
    const std::vector<std::string> names = read_case_list(out / "slurm" / j.cases_file);
    for (size_t k = 0; k < names.size(); ++k)
      latest[names[k]] = {&j, static_cast<int>(k) / j.cases_per_task};
  }
  for (size_t i = 0; i < sw.cases.size(); ++i) {
    const auto it = latest.find(sw.cases[i].name);
    if (it == latest.end() || st[i].state == "done") continue;
    const auto& [job, task] = it->second;
    const std::string q = state_of(live, job->array_id, task),
                      e = state_of(ended, job->array_id, task);
    if (!q.empty() && is_live(q)) {
      // A failure already recorded in this task stays failed; the rest waits or runs.
      if (st[i].state != "failed") st[i].state = q == "PENDING" ? "queued" : "running";
    } else if (st[i].state == "pending" && !e.empty() && !is_live(e) && e != "COMPLETED") {
      st[i].state = "failed";  // the task ended without recording the case: killed by Slurm
      st[i].message = "Slurm task " + job->array_id + "_" + std::to_string(task) + " " + e;
    }
  }
  return st;
}

int print_sweep_status(const Sweep& sw, const fs::path& out) {
  std::vector<std::string> notes;
  const std::vector<CaseStatus> st = slurm_case_states(sw, out, &notes);
  std::map<std::string, int> count;
  for (size_t i = 0; i < sw.cases.size(); ++i) {
    ++count[st[i].state];
    std::printf("%-32s %s%s\n", sw.cases[i].name.c_str(), st[i].state.c_str(),
                st[i].message.empty() ? "" : (" (" + st[i].message + ")").c_str());
  }
  std::printf("%zu cases: %d done, %d running, %d queued, %d failed, %d pending\n", sw.cases.size(),
              count["done"], count["running"], count["queued"], count["failed"], count["pending"]);
  for (const auto& n : notes) std::fprintf(stderr, "vibrobox sweep: %s\n", n.c_str());
  return 0;
}

}  // namespace app
