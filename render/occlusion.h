// Occlusion culling of balls that cannot show: in an orthographic view, a ball all of whose
// pixels lie inside the opaque interior of balls at least a radius nearer is covered, at every one
// of them, by a fragment that replaces whatever it drew there. Leaving it out changes no pixel:
// with equal radii and no overlap, a nearer ball's surface is nearer at every pixel the two share,
// so no earlier fragment can stop the opaque one (tests/render/test_occlusion.cpp checks the
// pixels with and without). It only saves llvmpipe the shading of fragments it would throw
// away: a shader that writes its depth is depth-tested late, after it ran.
#pragma once

#include <cstdint>
#include <vector>

namespace render {

struct BallOnScreen {
  double x = 0.0, y = 0.0;  // centre, in pixels of the viewport (pixel i spans [i, i + 1])
  double depth = 0.0;       // view-space z: larger is nearer the eye
};

// Which balls (indices into balls) are hidden, for balls of `radius` pixels drawn with an
// antialiased edge one pixel wide in a viewport of width x height pixels. `margin` pixels of
// slack on each side absorb the difference between this and the rasteriser's arithmetic; depth
// in view units, with `radius_view` the radius in them.
// `cover` is scratch space (a float per pixel), kept by the caller so that a movie's frames do
// not allocate it again.
std::vector<uint8_t> hidden_balls(const std::vector<BallOnScreen>& balls, double radius, double radius_view,
                                  int width, int height, std::vector<float>& cover, double margin = 1.0);
inline std::vector<uint8_t> hidden_balls(const std::vector<BallOnScreen>& balls, double radius, double radius_view,
                                         int width, int height) {
  std::vector<float> cover;
  return hidden_balls(balls, radius, radius_view, width, height, cover);
}

}  // namespace render
