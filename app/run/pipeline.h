// The scene pipeline: build the kernel from a scene, attach the outputs it asks for as frame
// subscribers, run, and put every finished file in place.
#pragma once

#include <filesystem>
#include <string>
#include <vector>

#include "app/scene/scene.h"

namespace app {

struct RunOptions {
  std::filesystem::path out_dir;  // empty: out/<scene name>
  bool force = false;
  bool quiet = false;
  bool resume = false;  // continue from the partial data files' last checkpoint
  std::vector<std::string> overrides;  // the --set options as given: the stop message's resume command repeats them
};

// The command that resumes this run: "vibrobox run SCENE --resume --out DIR --set K=V ...", each
// word quoted for a POSIX shell where it needs it.
std::string resume_command(const Scene& scene, const RunOptions& options);

// Runs the scene; returns the process exit code (0, or 128 + the signal when stopped by SIGINT
// or SIGTERM: 130, 143).
int run_scene(const Scene& scene, const RunOptions& options);

}  // namespace app
