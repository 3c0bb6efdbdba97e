// `vibrobox bench NAME`: the benchmarks of bench/, by the names bench::benchmarks() gives them.
#include <iostream>
#include <memory>
#include <string>
#include <vector>

#include "bench/bench.h"
#include "cli/commands.h"

namespace cli {

Command add_bench(CLI::App& root) {
  auto what = std::make_shared<std::string>();
  std::vector<std::string> names;
  for (const bench::Benchmark& b : bench::benchmarks()) names.push_back(b.name);
  CLI::App* c = root.add_subcommand("bench", "print benchmark figures");
  c->add_option("what", *what, "which benchmark")->required()->check(CLI::IsMember(names));
  return {c, [what] {
            bench::find(*what).run(std::cout);
            return 0;
          }};
}

}  // namespace cli
