#include "render/colormap.h"

#include <algorithm>
#include <cmath>

namespace render {
namespace {

template <size_t N>
Rgb interpolate(const std::array<Rgb, N>& stops, double t) {
  t = std::clamp(t, 0.0, 1.0) * (N - 1);
  const size_t k = std::min(N - 2, static_cast<size_t>(std::floor(t)));
  const double f = t - k;
  Rgb c;
  for (int i = 0; i < 3; ++i) c[i] = static_cast<float>(stops[k][i] * (1 - f) + stops[k + 1][i] * f);
  return c;
}

}  // namespace

Rgb diverging(double t) {
  static const std::array<Rgb, 5> stops = {Rgb{0.19f, 0.25f, 0.72f}, Rgb{0.48f, 0.62f, 0.94f},
                                           Rgb{0.87f, 0.87f, 0.87f}, Rgb{0.94f, 0.55f, 0.43f},
                                           Rgb{0.70f, 0.05f, 0.13f}};
  return interpolate(stops, 0.5 * (t + 1.0));
}

Rgb sequential(double t) {
  static const std::array<Rgb, 5> stops = {Rgb{0.27f, 0.00f, 0.33f}, Rgb{0.23f, 0.32f, 0.55f},
                                           Rgb{0.13f, 0.57f, 0.55f}, Rgb{0.37f, 0.79f, 0.38f},
                                           Rgb{0.99f, 0.91f, 0.14f}};
  return interpolate(stops, t);
}

}  // namespace render
