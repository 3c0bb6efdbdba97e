#include "app/output.h"

#include <unistd.h>

#include <stdexcept>

namespace app {

OutputFile::OutputFile(std::filesystem::path final_path, bool force) : final_(std::move(final_path)) {
  if (std::filesystem::exists(final_) && !force)
    throw std::runtime_error(final_.string() + " exists; use --force to overwrite it");
  temp_ = final_.parent_path() /
          ("." + final_.filename().string() + ".part-" + std::to_string(getpid()));
}

OutputFile::~OutputFile() {
  if (!committed_) {
    std::error_code ignored;
    std::filesystem::remove(temp_, ignored);
  }
}

void OutputFile::commit() {
  std::filesystem::rename(temp_, final_);
  committed_ = true;
}

}  // namespace app
