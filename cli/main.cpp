// `vibrobox`: parses the command line, runs the one subcommand asked for, and turns every error
// into one message on stderr and an exit code (2: a usage or scene error, 1: any other).
#include <CLI/CLI.hpp>
#include <algorithm>
#include <cstdio>
#include <exception>
#include <string>
#include <vector>

#include "app/scene/param_reader.h"
#include "app/scene/text.h"
#include "cli/commands.h"
#include "vibrobox/version.h"

int main(int argc, char** argv) {
  CLI::App root{"vibrobox: event-driven simulation and movies of vibrated granular gases"};
  root.set_version_flag("--version", vibrobox::kSoftware);
  root.require_subcommand(1);
  const std::vector<cli::Command> commands = {cli::add_run(root),    cli::add_check(root), cli::add_plot(root),
                                              cli::add_sweep(root),  cli::add_thumbs(root), cli::add_render(root), cli::add_stats(root),
                                              cli::add_bench(root)};
  if (argc > 1 && argv[1][0] != '-') {  // a command that is not one: say the nearest
    std::vector<std::string> names;
    for (const cli::Command& c : commands) names.push_back(c.app->get_name());
    if (std::find(names.begin(), names.end(), argv[1]) == names.end()) {
      const std::string list = app::join(names, ", ");
      const auto hint = app::nearest(argv[1], names);
      std::fprintf(stderr, "vibrobox: %s: no such command%s; the commands: %s (vibrobox --help)\n", argv[1],
                   hint ? (" (did you mean " + *hint + "?)").c_str() : "", list.c_str());
      return 2;
    }
  }
  try {
    root.parse(argc, argv);
  } catch (const CLI::ParseError& e) {
    if (e.get_exit_code() == 0) return root.exit(e);  // --help, --version
    std::fprintf(stderr, "vibrobox: %s\n", cli::usage_message(root, e.what()).c_str());
    return 2;
  }
  try {
    for (const cli::Command& c : commands)
      if (*c.app) return c.run();
  } catch (const app::SceneError& e) {
    std::fprintf(stderr, "vibrobox: %s\n", e.what());
    return 2;
  } catch (const std::exception& e) {
    std::fprintf(stderr, "vibrobox: error: %s\n", e.what());
    return 1;
  }
  return 0;
}
