#include "bench/bench.h"

namespace bench {

int run(const std::string& what, std::ostream& out) {
  if (what == "kernel") kernel(out);
  if (what == "render") render(out);
  if (what == "plot") plot(out);
  if (what == "movie") movie(out);
  if (what == "tradeoff") tradeoff(out);
  if (what == "checkpoint") checkpoint(out);
  return 0;
}

}  // namespace bench
