// One case of a sweep on disk, the same for every backend: its folder cases/<name>/ with
// scene.toml, the `vibrobox run` that fills it (log in case.log), and the record of how it ended:
// `done` holding the case's hash, or `failed` holding why.
#pragma once

#include <filesystem>
#include <string>
#include <vector>

#include "app/study/study_report.h"

namespace app {

struct Sweep;
struct SweepCase;

// DIR/cases/<name>/.
std::filesystem::path case_dir(const std::filesystem::path& out, const SweepCase& c);

// Whether the folder holds a done marker with this hash.
bool is_done(const std::filesystem::path& dir, const std::string& hash);

// The failure record's message, or empty if there is none.
std::string failure_of(const std::filesystem::path& dir);

// Empties the folder (a stale case starts afresh; the same case interrupted keeps its partial
// files, which `run --resume` continues) and writes its scene.toml.
void prepare_case(const std::filesystem::path& dir, const SweepCase& c);

// Starts `self run scene.toml --out DIR --force --resume`, logged; the pid, or -1.
pid_t spawn_case(const std::string& self, const std::filesystem::path& dir);

// Records the end of a case: the done marker if message is empty, else the failure record.
void record_end(const std::filesystem::path& dir, const SweepCase& c, const std::string& message);

// Every case's state from its folder: "done", "failed" (with its message) or "pending".
std::vector<CaseStatus> case_states(const Sweep& sweep, const std::filesystem::path& out);

}  // namespace app
