#include "util/atomic_file.h"

#include <stdexcept>
#include <system_error>

namespace sliderlab::util {

StagedPath::StagedPath(std::filesystem::path target)
    : target_(std::move(target)),
      temporary_(target_.parent_path() / ("." + target_.filename().string() + ".partial")) {}

StagedPath::~StagedPath() {
  if (committed_) return;
  std::error_code ignored;
  std::filesystem::remove(temporary_, ignored);
}

void StagedPath::commit() {
  std::error_code error;
  std::filesystem::rename(temporary_, target_, error);
  if (error) throw std::runtime_error(target_.string() + ": " + error.message());
  committed_ = true;
}

AtomicFile::AtomicFile(std::filesystem::path target) : staged_(std::move(target)) {
  out_.open(staged_.temporary(), std::ios::binary | std::ios::trunc);
  if (!out_) throw std::runtime_error(staged_.target().string() + ": cannot open for writing");
}

void AtomicFile::commit() {
  out_.flush();
  if (!out_) throw std::runtime_error(staged_.target().string() + ": write failed");
  out_.close();
  if (!out_) throw std::runtime_error(staged_.target().string() + ": write failed");
  staged_.commit();
}

void write_file_atomically(const std::filesystem::path& target, const std::string& contents) {
  AtomicFile file(target);
  file.stream() << contents;
  file.commit();
}

}  // namespace sliderlab::util
