// A drive law made of pieces of constant wall acceleration over the period (the saw-tooth and the
// bi-parabola). On each piece the gap between a free ball and the wall is a quadratic in time, so
// collision times are exact: the search walks the pieces from now to a guaranteed horizon.
#pragma once

#include <vector>

#include "sim/wall_law.h"

namespace sim {

// One piece, over phases [u0, u1): s = s0 + w0 dt + a dt^2 / 2 with dt the time since the piece
// began.
struct Piece {
  double u0, u1;
  double s0, w0, a;
};

class PiecewiseLaw : public WallLaw {
 public:
  double offset(double t) const override;
  double speed(double t) const override;
  double phase(double t) const override;
  double reach() const override { return reach_; }
  double speed_range() const override { return speed_range_; }
  double period() const override { return period_; }
  double acceleration_bound() const override { return acceleration_bound_; }
  double next_break(double t) const override;

  void apply(Vec3& v, double t, Side side, Rng& rng) const override;

  const std::vector<Piece>& pieces() const { return pieces_; }

 protected:
  double search(double z, double vz, double gz, double t, double horizon, Side side) const override;
  PiecewiseLaw(WallContact contact, double period, double e_wall, std::vector<Piece> pieces);

 private:
  int piece_at(double phase) const;
  // t_hit moved by as few ulps as it takes for its phase to fall in piece k (start t_piece).
  double into_piece(double t_hit, int k, double t_piece, double len) const;

  double period_;
  double e_wall_;
  double reach_;
  double acceleration_bound_;  // max |a| over the pieces
  double speed_range_;  // the speed is linear on each piece: its extremes are at the pieces' ends
  std::vector<Piece> pieces_;
};

}  // namespace sim
