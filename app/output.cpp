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

std::unique_ptr<OutputFile> OutputFile::resumable(std::filesystem::path final_path, std::filesystem::path partial,
                                                  bool force, bool resume) {
  auto f = std::make_unique<OutputFile>(std::move(final_path), force);
  f->partial_ = std::move(partial);
  if (resume) {
    if (!std::filesystem::exists(f->partial_)) throw std::runtime_error(f->partial_.string() + " is missing");
    f->temp_ = f->partial_;
    f->kept_ = true;
  } else if (std::filesystem::exists(f->partial_) && !force) {
    throw std::runtime_error(f->partial_.string() +
                             " exists: an interrupted run; continue it with --resume, or start again with --force");
  }
  return f;
}

OutputFile::~OutputFile() {
  if (!committed_ && !kept_) {
    std::error_code ignored;
    std::filesystem::remove(temp_, ignored);
  }
}

void OutputFile::keep() {
  if (kept_ || partial_.empty()) return;
  std::filesystem::rename(temp_, partial_);
  temp_ = partial_;
  kept_ = true;
}

void OutputFile::commit() {
  std::filesystem::rename(temp_, final_);
  committed_ = true;
}

}  // namespace app
