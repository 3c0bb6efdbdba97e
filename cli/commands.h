// The subcommands of `vibrobox` (README, "Commands"): each adds its options to the command line,
// bound to its own settings, and returns what runs it. main() only dispatches.
#pragma once

#include <CLI/CLI.hpp>
#include <functional>

namespace cli {

struct Command {
  CLI::App* app;             // parsed: this subcommand was asked for
  std::function<int()> run;  // returns the exit code; throws on error (main says it)
};

Command add_run(CLI::App& root);     // simulate a scene, write its outputs
Command add_check(CLI::App& root);   // validate a scene or sweep file
Command add_plot(CLI::App& root);    // a figure from data files
Command add_sweep(CLI::App& root);   // a study: local, Slurm, status, assembly
Command add_thumbs(CLI::App& root);  // thumbnails in a batch
Command add_stats(CLI::App& root);   // the statistics of a data file, as text
Command add_bench(CLI::App& root);   // benchmark figures

}  // namespace cli
