// What the Slurm jobs of a sweep run (internal modes of `vibrobox sweep`, written into the
// scripts by the Slurm backend): a task of the array runs its cases, and the assembling job
// writes the study's report from what the case folders hold.
#pragma once

#include <filesystem>
#include <string>

namespace app {

struct Sweep;

// --run-cases FILE --task N --cases-per-task K: runs lines N*K+1 .. N*K+K of FILE, one
// `vibrobox run` each, as the local backend does, recording each as done or failed. Returns 0,
// or 1 if a case failed.
int run_slurm_task(const Sweep& sweep, const std::filesystem::path& out,
                   const std::filesystem::path& cases_file, int task, int cases_per_task,
                   const std::string& self, bool quiet);

// --assemble: summary figures, manifest.json and index.html from the case folders; runs nothing.
// Returns 0, or 1 if a case is not done.
int assemble_sweep(const Sweep& sweep, const std::filesystem::path& out, bool quiet);

}  // namespace app
