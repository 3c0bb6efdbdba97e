// Where each case of a sweep stands (`vibrobox sweep SWEEP.toml --status`): done (its marker
// holds its hash), failed (its failure record, or Slurm's final state of its task), running or
// queued (its task in squeue, for the submissions recorded in DIR/slurm/jobs), else pending (the
// next submission takes it). squeue and sacct are asked only when they are there and answer.
#pragma once

#include <filesystem>
#include <string>
#include <vector>

#include "app/study/study_report.h"

namespace app {

struct Sweep;

// Every case's state; notes (if given) gets a line for each Slurm command that did not answer.
std::vector<CaseStatus> slurm_case_states(const Sweep& sweep, const std::filesystem::path& out,
                                          std::vector<std::string>* notes);

// Prints a line per case and the counts; returns 0.
int print_sweep_status(const Sweep& sweep, const std::filesystem::path& out);

}  // namespace app
