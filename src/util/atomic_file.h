// Outputs written under a temporary name beside the target and renamed into place on
// commit(), so a reader never sees a half-written file under the final name; a rename
// within one folder is atomic on POSIX. Without commit() the temporary is removed.
//
//   StagedPath   a temporary name for a writer that opens the file itself (gnuplot)
//   AtomicFile   a StagedPath with a binary ofstream on it
#pragma once

#include <filesystem>
#include <fstream>
#include <string>

namespace sliderlab::util {

class StagedPath {
 public:
  // target's folder must exist; the temporary is ".<name>.partial" in it
  explicit StagedPath(std::filesystem::path target);
  ~StagedPath();  // removes the temporary unless committed
  StagedPath(const StagedPath&) = delete;
  StagedPath& operator=(const StagedPath&) = delete;

  const std::filesystem::path& temporary() const { return temporary_; }
  const std::filesystem::path& target() const { return target_; }
  // renames the temporary onto the target; throws std::runtime_error naming the target
  void commit();

 private:
  std::filesystem::path target_;
  std::filesystem::path temporary_;
  bool committed_ = false;
};

class AtomicFile {
 public:
  // throws std::runtime_error when the temporary cannot be opened
  explicit AtomicFile(std::filesystem::path target);
  ~AtomicFile() = default;  // an uncommitted temporary goes with staged_
  AtomicFile(const AtomicFile&) = delete;
  AtomicFile& operator=(const AtomicFile&) = delete;

  std::ofstream& stream() { return out_; }
  // flushes, checks the stream and renames; throws std::runtime_error on failure
  void commit();

 private:
  StagedPath staged_;  // declared first, destroyed last: the stream is closed before removal
  std::ofstream out_;
};

// whole-file convenience; throws std::runtime_error and leaves no temporary on failure
void write_file_atomically(const std::filesystem::path& target, const std::string& contents);

}  // namespace sliderlab::util
