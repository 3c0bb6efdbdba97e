// libFuzzer target for the scene reader and validator: TOML text in, a scene or a SceneError
// out. Anything else (another exception, a crash, a sanitizer report, a hang) is a bug; inputs
// that ever found one go into tests/fuzz/corpus/ and are replayed by every fuzz run.
#include <cstddef>
#include <cstdint>
#include <string>

#include "app/scene/param_reader.h"
#include "app/scene/scene.h"

extern "C" int LLVMFuzzerTestOneInput(const uint8_t* data, size_t size) {
  const std::string text(reinterpret_cast<const char*>(data), size);
  try {
    const app::Scene scene = app::parse_scene(text, "fuzz.toml");
    // A valid scene must resolve to a scene that reads back the same.
    const std::string resolved = scene.resolved_toml();
    if (app::parse_scene(resolved, "fuzz.toml").resolved_toml() != resolved) __builtin_trap();
  } catch (const app::SceneError&) {
    // A clear refusal: fine.
  }
  return 0;
}
