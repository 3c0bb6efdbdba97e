// Output files are written under a temporary name beside their final one and renamed when
// complete; an existing file is kept unless --force. Temporary files left by a failed or
// interrupted run are removed when the OutputFile goes away uncommitted.
#pragma once

#include <filesystem>
#include <string>

namespace app {

class OutputFile {
 public:
  // Throws std::runtime_error if final_path exists and force is false.
  OutputFile(std::filesystem::path final_path, bool force);
  ~OutputFile();
  OutputFile(const OutputFile&) = delete;
  OutputFile& operator=(const OutputFile&) = delete;

  const std::filesystem::path& temp_path() const { return temp_; }
  const std::filesystem::path& final_path() const { return final_; }
  void commit();  // rename the finished file into place

 private:
  std::filesystem::path final_, temp_;
  bool committed_ = false;
};

}  // namespace app
