#include "bench/bench.h"

namespace bench {

int run(const std::string& what, std::ostream& out) {
  if (what == "kernel") kernel(out);
  return 0;
}

}  // namespace bench
