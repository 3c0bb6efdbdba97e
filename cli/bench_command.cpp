// `vibrobox bench NAME [--case TEXT]`: the benchmarks of bench/, by the names
// bench::benchmarks() gives them.
#include <filesystem>
#include <iostream>
#include <memory>
#include <stdexcept>
#include <string>
#include <vector>

#include "bench/bench.h"
#include "cli/commands.h"

namespace cli {

Command add_bench(CLI::App& root) {
  auto what = std::make_shared<std::string>();
  auto options = std::make_shared<bench::Options>();
  std::vector<std::string> names;
  for (const bench::Benchmark& b : bench::benchmarks()) names.push_back(b.name);
  CLI::App* c = root.add_subcommand("bench", "print benchmark figures");
  c->add_option("what", *what, "which benchmark")->required()->check(CLI::IsMember(names));
  c->add_option("--case", options->only, "kernel: only the cases whose name contains this text");
  return {c, [what, options] {
            const bench::Benchmark& b = bench::find(*what);
            if (!options->only.empty() && !b.filters)
              throw std::invalid_argument("--case " + options->only + ": only `vibrobox bench kernel` takes --case");
            options->self = std::filesystem::read_symlink("/proc/self/exe").string();
            b.run(std::cout, *options);
            return 0;
          }};
}

}  // namespace cli
