// Writes a file under a temporary name and renames it into place on commit(), so a
// reader never sees a half-written output.
#pragma once

#include <filesystem>
#include <fstream>
#include <string>

namespace sliderlab::report {

class AtomicFile {
 public:
  explicit AtomicFile(std::filesystem::path target);
  ~AtomicFile();  // removes the temporary file unless committed
  AtomicFile(const AtomicFile&) = delete;
  AtomicFile& operator=(const AtomicFile&) = delete;

  std::ofstream& stream() { return out_; }
  // flushes, checks the stream and renames; throws std::runtime_error on failure
  void commit();

 private:
  std::filesystem::path target_;
  std::filesystem::path temporary_;
  std::ofstream out_;
  bool committed_ = false;
};

// whole-file convenience
void write_file_atomically(const std::filesystem::path& target, const std::string& contents);

}  // namespace sliderlab::report
