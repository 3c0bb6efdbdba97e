// The movies a scene asks for ([[movie]]): frames streamed from the kernels (every cell advanced
// to each frame's time in turn) through the renderer into the H.264 encoder, which runs on a
// second thread with a short queue, so rendering and encoding overlap. No image files, bounded
// memory however long the movie.
#pragma once

#include <atomic>
#include <filesystem>
#include <vector>

#include "app/scene.h"
#include "sim/kernel.h"

namespace app {

// Makes every movie of the scene, advancing the kernels (already warmed up) as far as the movies
// need. Returns false when interrupted (each movie then holds the frames encoded so far and is
// kept: a valid MP4).
bool make_movies(const Scene& scene, const std::vector<sim::Kernel*>& kernels,
                 const std::filesystem::path& dir, bool force, bool quiet,
                 const std::atomic<bool>& interrupted);

}  // namespace app
