#include "app/scene/file_hint.h"

#include <filesystem>
#include <optional>
#include <system_error>
#include <vector>

#include "app/scene/param_reader.h"

namespace app {

std::string no_such_file(const std::string& path) {
  namespace fs = std::filesystem;
  const fs::path p(path);
  const fs::path dir = p.parent_path();
  std::error_code ec;
  if (!dir.empty() && !fs::is_directory(dir, ec)) return path + ": no such file (no folder " + dir.string() + ")";
  std::vector<std::string> names;
  for (const auto& entry : fs::directory_iterator(dir.empty() ? fs::path(".") : dir, ec))
    names.push_back(entry.path().filename().string());
  // The name without its extension (paper-study for paper-study.toml) first, then the nearest.
  std::optional<std::string> hint;
  for (const auto& n : names)
    if (fs::path(n).stem() == p.filename() && fs::path(n).has_extension()) hint = n;
  if (!hint) hint = nearest(p.filename().string(), names);
  return path + ": no such file" + (hint ? " (did you mean " + (dir / *hint).string() + "?)" : "");
}

}  // namespace app
