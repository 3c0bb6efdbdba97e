// The subcommands of `vibrobox` (README, "Commands"): each adds its options to the command line,
// bound to its own settings, and returns what runs it. main() only dispatches.
#pragma once

#include <CLI/CLI.hpp>
#include <functional>
#include <string>

namespace cli {

struct Command {
  CLI::App* app;             // parsed: this subcommand was asked for
  std::function<int()> run;  // returns the exit code; throws on error (main says it)
};

// A command-line parser's error as one line, with the help of the subcommand it was parsing:
// "--format: jpg not in {png,pdf,svg,mp4} (vibrobox plot --help)".
std::string usage_message(const CLI::App& root, const std::string& what);

// An input where a data file belongs: one that does not exist says so and suggests the nearest
// name in its folder; a scene (.toml) says to run it first. Throws std::runtime_error.
void check_data_input(const std::string& path);

// A number option's check: "--dpi: 5000 not in [30, 1200]" (CLI11's Range prints 30.000000).
CLI::Validator between(double lo, double hi);

// An --out folder: refused (app::SceneError, exit 2) when it names something that is not a folder.
void check_out_folder(const std::string& option, const std::string& path);

Command add_run(CLI::App& root);     // simulate a scene, write its outputs
Command add_check(CLI::App& root);   // validate a scene or sweep file
Command add_plot(CLI::App& root);    // a figure from data files
Command add_sweep(CLI::App& root);   // a study: local, Slurm, status, assembly
Command add_thumbs(CLI::App& root);  // thumbnails in a batch
Command add_render(CLI::App& root);  // movies and images of stored runs
Command add_stats(CLI::App& root);   // the statistics of a data file, as text
Command add_bench(CLI::App& root);   // benchmark figures

}  // namespace cli
