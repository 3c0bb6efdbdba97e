// Output files are written under a temporary name beside their final one and renamed when
// complete; an existing file is kept unless --force. Temporary files left by a failed or
// interrupted run are removed when the OutputFile goes away uncommitted.
//
// The data file of a checkpointed run is resumable: written under a temporary name until it
// holds its first checkpoint, then as <stem>.partial.h5 (keep()), which stays when the run
// stops before its end and is what `run --resume` continues.
#pragma once

#include <filesystem>
#include <memory>
#include <string>

namespace io {

class OutputFile {
 public:
  // Throws std::runtime_error if final_path exists and force is false.
  OutputFile(std::filesystem::path final_path, bool force);
  // A resumable file. Fresh (resume false): also refuses an existing partial file without
  // force. Resumed: the partial file, which must exist, is written on.
  static std::unique_ptr<OutputFile> resumable(std::filesystem::path final_path, std::filesystem::path partial,
                                               bool force, bool resume);
  ~OutputFile();
  OutputFile(const OutputFile&) = delete;
  OutputFile& operator=(const OutputFile&) = delete;

  const std::filesystem::path& temp_path() const { return temp_; }
  const std::filesystem::path& final_path() const { return final_; }
  void keep();    // a resumable file now holds a checkpoint: under its partial name, kept
  void commit();  // rename the finished file into place

 private:
  std::filesystem::path final_, temp_, partial_;
  bool committed_ = false, kept_ = false;
};

}  // namespace io
