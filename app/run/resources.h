// Requests that would exhaust the machine, refused before any work.
#pragma once

#include <filesystem>

#include "app/scene/scene.h"

namespace app {

// Refuses a run whose data would not fit: the trajectory on the disk, the statistics'
// per-snapshot sums in memory. Throws std::runtime_error with the estimate and what to change.
void check_resources(const Scene& scene, const std::filesystem::path& dir);

}  // namespace app
