// Basic types shared by the simulator: vectors, wall sides, infinity.
#pragma once

#include <Eigen/Core>
#include <Eigen/Geometry>
#include <cstdint>
#include <limits>

namespace sim {

using Vec3 = Eigen::Vector3d;

inline constexpr double kInf = std::numeric_limits<double>::infinity();

// The two moving walls of the cell, normal to z.
enum class Side : uint8_t { Lower = 0, Upper = 1 };

}  // namespace sim
