#include "bench/bench.h"

#include <stdexcept>

namespace bench {

const std::vector<Benchmark>& benchmarks() {
  static const std::vector<Benchmark> all = {{"kernel", kernel, true}, {"render", render},
                                             {"plot", plot},           {"movie", movie},
                                             {"tradeoff", tradeoff},   {"checkpoint", checkpoint},
                                             {"study", study}, {"study-steady", study_steady}};
  return all;
}

const Benchmark& find(const std::string& name) {
  for (const Benchmark& b : benchmarks())
    if (name == b.name) return b;
  throw std::invalid_argument("no benchmark " + name);
}

}  // namespace bench
