#include "app/study/slurm.h"

#include <unistd.h>

#include <cstdio>
#include <fstream>
#include <sstream>
#include <stdexcept>

#include "app/study/process.h"
#include "app/study/sweep.h"
#include "app/study/sweep_case.h"
#include "app/study/sweep_status.h"

namespace app {
namespace {

namespace fs = std::filesystem;

std::string trim(std::string s) {
  while (!s.empty() && std::isspace(static_cast<unsigned char>(s.back()))) s.pop_back();
  size_t k = 0;
  while (k < s.size() && std::isspace(static_cast<unsigned char>(s[k]))) ++k;
  return s.substr(k);
}

// Creates DIR/slurm and checks a file can be written there (the nodes write into DIR).
fs::path slurm_dir(const fs::path& out) {
  const fs::path dir = out / "slurm";
  std::error_code ec;
  fs::create_directories(dir, ec);
  if (ec)
    throw std::runtime_error("the output folder " + out.string() +
                             " cannot be made: " + ec.message());
  const fs::path probe = dir / (".probe-" + std::to_string(getpid()));
  if (!std::ofstream(probe) || access(dir.c_str(), W_OK) != 0)
    throw std::runtime_error("the output folder " + out.string() + " is not writable");
  fs::remove(probe, ec);
  return dir;
}

// The sbatch lines every job of the sweep shares.
std::string common_lines(const SlurmOptions& o) {
  std::string s = "#SBATCH --cpus-per-task=1\n";
  if (!o.partition.empty()) s += "#SBATCH --partition=" + o.partition + "\n";
  if (!o.time.empty()) s += "#SBATCH --time=" + o.time + "\n";
  if (!o.mem.empty()) s += "#SBATCH --mem=" + o.mem + "\n";
  return s;
}

struct Scripts {
  std::string array, assemble;
};

Scripts make_scripts(const Sweep& sw, const fs::path& out, const SlurmOptions& o,
                     const std::string& self, const fs::path& cases_file, const std::string& tag,
                     size_t cases) {
  const size_t tasks = (cases + o.cases_per_task - 1) / o.cases_per_task;
  const std::string name = "vibrobox-" + sw.file.stem().string();
  const std::string head =
      "#!/bin/bash\n# vibrobox sweep " + sw.file.string() + ", written by vibrobox.\n";
  const std::string sweep = shell_quote(self) + " sweep " + shell_quote(sw.file.string()) +
                            " --out " + shell_quote(out.string());
  // The nodes must see the output folder and be able to write into it.
  const std::string check = "test -w " + shell_quote(out.string()) +
                            " || { echo \"vibrobox: the output folder " + out.string() +
                            " is not writable on $(hostname)\" >&2; exit 1; }\n";
  Scripts s;
  s.array =
      head + "# " + std::to_string(cases) + " cases, " + std::to_string(o.cases_per_task) +
      " per task: task N runs lines N*K+1 .. N*K+K of the cases file.\n#SBATCH --job-name=" + name +
      "\n#SBATCH --array=0-" + std::to_string(tasks - 1) +
      "\n#SBATCH --output=" + (out / "slurm" / (tag + "-%A_%a.out")).string() + "\n" +
      common_lines(o) + check + "exec " + sweep + " --run-cases " +
      shell_quote(cases_file.string()) + " --task \"$SLURM_ARRAY_TASK_ID\" --cases-per-task " +
      std::to_string(o.cases_per_task) + "\n";
  s.assemble =
      head + "# After the array (afterany): the summary figures, manifest.json and index.html.\n" +
      "#SBATCH --job-name=" + name +
      "-assemble\n#SBATCH --output=" + (out / "slurm" / (tag + "-assemble-%j.out")).string() +
      "\n" + common_lines(o) + check + "exec " + sweep + " --assemble\n";
  return s;
}

void write_file(const fs::path& path, const std::string& text) {
  std::ofstream f(path);
  f << text;
  if (!f.flush()) throw std::runtime_error("cannot write " + path.string());
}

// sbatch --parsable prints "id" or "id;cluster".
std::string sbatch(const std::vector<std::string>& args, const std::string& what) {
  const CommandResult r = run_command(args);
  if (r.status != 0)
    throw std::runtime_error("sbatch refused the " + what + ": " +
                             trim(r.err.empty() ? r.out : r.err));
  const std::string id = trim(r.out.substr(0, r.out.find(';')));
  if (id.empty() || id.find_first_not_of("0123456789") != std::string::npos)
    throw std::runtime_error("sbatch gave no job id for the " + what + ": " + trim(r.out + r.err));
  return id;
}

// A fresh tag per submission: submit-1, submit-2, ...
std::string next_tag(const fs::path& dir) {
  for (int n = 1;; ++n)
    if (!fs::exists(dir / ("submit-" + std::to_string(n) + ".cases")))
      return "submit-" + std::to_string(n);
}

}  // namespace

std::string shell_quote(const std::string& s) {
  std::string q = "'";
  for (char c : s) q += c == '\'' ? std::string("'\\''") : std::string(1, c);
  return q + "'";
}

std::vector<SlurmJob> read_jobs(const fs::path& out) {
  std::vector<SlurmJob> jobs;
  std::ifstream in(out / "slurm" / "jobs");
  std::string line;
  while (std::getline(in, line)) {
    std::istringstream l(line);
    SlurmJob j;
    if (l >> j.array_id >> j.assemble_id >> j.cases_per_task >> j.cases_file &&
        j.cases_per_task > 0)
      jobs.push_back(j);
  }
  return jobs;
}

std::vector<std::string> read_case_list(const fs::path& file) {
  std::vector<std::string> names;
  std::ifstream in(file);
  std::string line;
  while (std::getline(in, line))
    if (!trim(line).empty()) names.push_back(trim(line));
  return names;
}

namespace {

// The cases neither done nor queued or running under an earlier submission; counts the others.
std::vector<size_t> pending_cases(const Sweep& sw, const fs::path& out, size_t& done, size_t& busy) {
  const std::vector<CaseStatus> st = slurm_case_states(sw, out, nullptr);
  std::vector<size_t> pending;
  for (size_t i = 0; i < sw.cases.size(); ++i) {
    if (st[i].state == "done")
      ++done;
    else if (st[i].state == "running" || st[i].state == "queued")
      ++busy;
    else
      pending.push_back(i);
  }
  return pending;
}

// --emit-script: the two scripts written where asked, and how to submit them.
int emit_scripts(const SlurmOptions& o, const Scripts& s, size_t cases, size_t tasks) {
  const fs::path assemble = o.emit_script.string() + ".assemble";
  write_file(o.emit_script, s.array);
  write_file(assemble, s.assemble);
  std::printf(
      "wrote %s (%zu cases in %zu tasks) and %s; submit with:\n  id=$(sbatch --parsable %s) && "
      "sbatch --dependency=afterany:$id %s\n",
      o.emit_script.c_str(), cases, tasks, assemble.c_str(), shell_quote(o.emit_script.string()).c_str(),
      shell_quote(assemble.string()).c_str());
  return 0;
}

// The job array, then the assembling job after it, each recorded in <slurm dir>/jobs.
int submit_jobs(const fs::path& out, const fs::path& dir, const std::string& tag, const SlurmOptions& o,
                const Scripts& s, size_t cases, size_t tasks, size_t done) {
  write_file(dir / (tag + ".sbatch"), s.array);
  write_file(dir / (tag + ".assemble.sbatch"), s.assemble);
  SlurmJob job{sbatch({"sbatch", "--parsable", (dir / (tag + ".sbatch")).string()}, "job array"),
               "-", o.cases_per_task, tag + ".cases"};
  std::ofstream(dir / "jobs", std::ios::app)
      << job.array_id << " - " << job.cases_per_task << " " << job.cases_file << "\n";
  std::printf("submitted job array %s: %zu cases in %zu tasks (%zu done already)\n",
              job.array_id.c_str(), cases, tasks, done);
  job.assemble_id = sbatch({"sbatch", "--parsable", "--dependency=afterany:" + job.array_id,
                            (dir / (tag + ".assemble.sbatch")).string()},
                           "assembling job");
  // The record, now with the assembling job's id.
  std::vector<SlurmJob> jobs = read_jobs(out);
  if (!jobs.empty()) jobs.back().assemble_id = job.assemble_id;
  std::string text;
  for (const auto& j : jobs)
    text += j.array_id + " " + j.assemble_id + " " + std::to_string(j.cases_per_task) + " " +
            j.cases_file + "\n";
  write_file(dir / "jobs", text);
  std::printf("submitted assembling job %s (after %s): %s\n", job.assemble_id.c_str(),
              job.array_id.c_str(), (out / "index.html").c_str());
  return 0;
}

}  // namespace

int submit_sweep(const Sweep& sw, const fs::path& out_dir, const SlurmOptions& o,
                 const std::string& self) {
  const fs::path out = fs::absolute(out_dir).lexically_normal();
  // sbatch first (a clear message, nothing written), then the folder the nodes write into.
  if (o.emit_script.empty() && find_on_path("sbatch").empty())
    throw std::runtime_error(
        "sbatch is not on PATH: --backend slurm runs where Slurm's commands are "
        "(a login node), or use --emit-script FILE");
  const fs::path dir = slurm_dir(out);
  size_t done = 0, busy = 0;
  const std::vector<size_t> pending = pending_cases(sw, out, done, busy);
  if (pending.empty()) {
    std::printf("nothing pending: %zu done, %zu queued or running; nothing submitted\n", done,
                busy);
    return 0;
  }
  // Each pending case gets a fresh folder with its scene, and a line in the cases file.
  const std::string tag = next_tag(dir);
  const fs::path cases_file = dir / (tag + ".cases");
  std::string list;
  for (size_t i : pending) {
    prepare_case(case_dir(out, sw.cases[i]), sw.cases[i]);
    list += sw.cases[i].name + "\n";
  }
  write_file(cases_file, list);
  Sweep abs = sw;
  abs.file = fs::absolute(sw.file).lexically_normal();
  const Scripts s = make_scripts(abs, out, o, self, cases_file, tag, pending.size());
  const size_t tasks = (pending.size() + o.cases_per_task - 1) / o.cases_per_task;
  if (!o.emit_script.empty()) return emit_scripts(o, s, pending.size(), tasks);
  return submit_jobs(out, dir, tag, o, s, pending.size(), tasks, done);
}

}  // namespace app
