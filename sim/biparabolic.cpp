#include "sim/biparabolic.h"

namespace sim {
namespace {

std::vector<Piece> biparabolic_pieces(double b, double period, double alpha) {
  const double v = 8.0 * b / period;  // peak wall speed
  const double tau1 = alpha * period, tau2 = (1.0 - alpha) * period;
  const double g1 = 2.0 * v / tau1, g2 = 2.0 * v / tau2;
  const double s_turn = -b + v * tau1 / 4.0;  // offset where the acceleration changes sign
  const double h = alpha / 2.0;
  return {{0.0, h, -b, 0.0, g1},            // perigee: speeding up from 0 to +V
          {h, 1.0 - h, s_turn, v, -g2},     // through apogee: +V to -V
          {1.0 - h, 1.0, s_turn, -v, g1}};  // back to perigee: -V to 0
}

}  // namespace

Biparabolic::Biparabolic(WallContact contact, double amplitude, double period, double asymmetry,
                         double e_wall)
    : PiecewiseLaw(contact, period, e_wall, biparabolic_pieces(amplitude, period, asymmetry)) {}

}  // namespace sim
