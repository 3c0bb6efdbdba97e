// The Slurm backend of `vibrobox sweep`: the pending cases go to Slurm as one job array (each
// task runs K cases with `vibrobox run` into the shared output folder and records each as done
// or failed, exactly as the local backend does), followed by a job that assembles the summary
// figures, manifest.json and index.html once the array has ended (afterany). Submissions are
// recorded in DIR/slurm/ so that --status can ask squeue and sacct about them.
#pragma once

#include <filesystem>
#include <string>
#include <vector>

namespace app {

struct Sweep;

struct SlurmOptions {
  std::string partition, time, mem;   // passed to sbatch when set
  int cases_per_task = 1;             // K
  std::filesystem::path emit_script;  // write the scripts there instead of submitting
  bool quiet = false;
};

// One recorded submission: a line of DIR/slurm/jobs.
struct SlurmJob {
  std::string array_id, assemble_id;  // "-" where there is none
  int cases_per_task = 1;
  std::string cases_file;  // under DIR/slurm/: the case names, one a line, in task order
};

// Submits (or, with emit_script, writes the scripts for) the cases that are neither done nor
// running; prints the job ids on stdout. Returns the exit code; throws with Slurm's message when
// sbatch is missing or refuses the job.
int submit_sweep(const Sweep& sweep, const std::filesystem::path& out, const SlurmOptions& options,
                 const std::string& self);

// The submissions recorded in DIR/slurm/jobs, oldest first.
std::vector<SlurmJob> read_jobs(const std::filesystem::path& out);

// The case names of a cases file.
std::vector<std::string> read_case_list(const std::filesystem::path& file);

// A word quoted for bash.
std::string shell_quote(const std::string& s);

}  // namespace app
