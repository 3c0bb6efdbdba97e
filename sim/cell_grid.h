// Cell lists over the region ball centres can reach (the box, extended along z by the walls'
// reach). Cells are at least one diameter wide, so a ball's partners before it leaves its cell lie
// in the 27 cells around it. A ghost layer of empty cells makes neighbour offsets constant.
#pragma once

#include <array>
#include <cstdint>
#include <vector>

#include "sim/checkpoint.h"
#include "sim/types.h"

namespace sim {

class CellGrid {
 public:
  // Cells cover [origin, origin + extent); each is at least min_size wide.
  CellGrid(const Vec3& origin, const Vec3& extent, double min_size);

  int cell_of(const Vec3& r) const;
  int count() const { return static_cast<int>(head_.size()); }
  // Lower edge of the cell's real index along an axis (1-based: 0 is the ghost layer).
  double lower_edge(int axis, int index) const { return origin_[axis] + (index - 1) * size_[axis]; }
  int index(int cell, int axis) const { return coords_[cell][axis]; }
  // Walls of a cell's slab along an axis for crossing times: -inf / +inf at the outer cells,
  // which a ball never leaves that way.
  double crossing_lo(int axis, int index) const { return cross_lo_[axis][index]; }
  double crossing_hi(int axis, int index) const { return cross_hi_[axis][index]; }
  int real_cells(int axis) const { return dims_[axis] - 2; }
  int stride(int axis) const { return stride_[axis]; }
  double size(int axis) const { return size_[axis]; }

  // Offsets from a cell to its 27 neighbours (itself included).
  const std::array<int, 27>& neighbours() const { return neighbours_; }
  // Offsets from a cell to the 9 cells that become neighbours as a ball moves into it along axis
  // by dir (+1 or -1): its layer one further on.
  const std::array<int, 9>& new_layer(int axis, int dir) const {
    return layers_[2 * axis + (dir > 0)];
  }

  // Doubly linked lists of balls per cell.
  void clear(int balls);
  void insert(int ball, int cell);
  void remove(int ball);
  int head(int cell) const { return head_[cell]; }
  int next(int ball) const { return next_[ball]; }
  int cell(int ball) const { return cell_[ball]; }

  // The lists as they are (their order decides which of equal-time candidates wins), and back.
  void save(Checkpoint& c, const std::string& prefix) const;
  void restore(const Checkpoint& c, const std::string& prefix);

 private:
  Vec3 origin_, size_;
  std::array<int, 3> dims_{}, stride_{};
  std::array<int, 27> neighbours_{};
  std::array<std::array<int, 9>, 6> layers_{};
  std::vector<int32_t> head_, next_, prev_, cell_;
  std::vector<std::array<int16_t, 3>> coords_;  // per cell: its index along each axis
  std::array<std::vector<double>, 3> cross_lo_, cross_hi_;
};

}  // namespace sim
