// What the subcommands check of the command line before any work: the parser's errors as one
// line, data-file inputs, --out folders.
#include <filesystem>
#include <stdexcept>
#include <system_error>

#include "app/scene/file_hint.h"
#include "app/scene/param_reader.h"
#include "app/scene/text.h"
#include "cli/commands.h"

namespace cli {

std::string usage_message(const CLI::App& root, const std::string& what) {
  std::string line;
  for (char c : what) line += c == '\n' ? ' ' : c;
  while (!line.empty() && line.back() == ' ') line.pop_back();
  std::string command = "vibrobox";
  for (const CLI::App* sub : root.get_subcommands()) command += " " + sub->get_name();
  return line + " (" + command + " --help)";
}

CLI::Validator between(double lo, double hi) {
  const std::string range = "[" + app::fmt("%g", lo) + ", " + app::fmt("%g", hi) + "]";
  return CLI::Validator(
      [lo, hi, range](std::string& text) -> std::string {
        double x = 0.0;
        size_t used = 0;
        try {
          x = std::stod(text, &used);
        } catch (const std::exception&) {
          return text + " is not a number";
        }
        if (used != text.size()) return text + " is not a number";
        return x >= lo && x <= hi ? "" : text + " not in " + range;
      },
      "in " + range);
}

void check_data_input(const std::string& path) {
  namespace fs = std::filesystem;
  std::error_code ec;
  if (fs::path(path).extension() == ".toml") {
    const std::string name = fs::path(path).stem().string();
    throw std::runtime_error(path + " is a scene, not a data file: run it first (vibrobox run " + path +
                             "), then give its data file (out/" + name + "/" + name +
                             ".h5 unless the scene names itself otherwise or --out says)");
  }
  if (!fs::exists(path, ec)) throw std::runtime_error(app::no_such_file(path));
  if (fs::is_directory(path, ec)) throw std::runtime_error(path + ": a folder, not a data file");
}

void check_out_folder(const std::string& option, const std::string& path) {
  std::error_code ec;
  if (!path.empty() && std::filesystem::exists(path, ec) && !std::filesystem::is_directory(path, ec))
    throw app::SceneError(option + " " + path + ": a file, not a folder: give a folder (it is made if missing)");
}

}  // namespace cli
