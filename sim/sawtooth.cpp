#include "sim/sawtooth.h"

namespace sim {
namespace {

std::vector<Piece> sawtooth_pieces(double b, double period, double alpha) {
  const double v1 = 2.0 * b / (alpha * period);          // rising speed
  const double v2 = 2.0 * b / ((1.0 - alpha) * period);  // falling speed
  return {{0.0, alpha, -b, v1, 0.0}, {alpha, 1.0, b, -v2, 0.0}};
}

}  // namespace

Sawtooth::Sawtooth(WallContact contact, double amplitude, double period, double asymmetry,
                   double e_wall)
    : PiecewiseLaw(contact, period, e_wall, sawtooth_pieces(amplitude, period, asymmetry)),
      alpha_(asymmetry) {}

}  // namespace sim
