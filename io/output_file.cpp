#include "io/output_file.h"

#include <signal.h>
#include <unistd.h>

#include <cerrno>
#include <stdexcept>

namespace io {
namespace {

// Removes the temporary files of this output left by runs that were killed (their process is
// gone), so that a killed run leaves nothing behind once the next one starts.
void remove_stale_temps(const std::filesystem::path& final_path) {
  const std::string prefix = "." + final_path.filename().string() + ".part-";
  std::error_code ec;
  const std::filesystem::path dir = final_path.parent_path().empty() ? "." : final_path.parent_path();
  for (const auto& entry : std::filesystem::directory_iterator(dir, ec)) {
    const std::string name = entry.path().filename().string();
    if (name.rfind(prefix, 0) != 0) continue;
    const std::string pid = name.substr(prefix.size());
    if (pid.empty() || pid.size() > 9 || pid.find_first_not_of("0123456789") != std::string::npos) continue;
    if (kill(static_cast<pid_t>(std::stol(pid)), 0) != 0 && errno == ESRCH) std::filesystem::remove(entry.path(), ec);
  }
}

}  // namespace

OutputFile::OutputFile(std::filesystem::path final_path, bool force) : final_(std::move(final_path)) {
  if (std::filesystem::exists(final_) && !force)
    throw std::runtime_error(final_.string() + " exists; use --force to overwrite it");
  temp_ = final_.parent_path() /
          ("." + final_.filename().string() + ".part-" + std::to_string(getpid()));
  remove_stale_temps(final_);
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

}  // namespace io
