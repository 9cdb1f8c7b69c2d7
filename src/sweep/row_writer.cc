#include "sweep/row_writer.h"

#include <fcntl.h>
#include <unistd.h>

#include <cerrno>
#include <cstring>
#include <stdexcept>

namespace sliderlab::sweep {
namespace fs = std::filesystem;

namespace {

[[noreturn]] void fail(const fs::path& path, const std::string& what) {
  throw std::runtime_error(path.string() + ": " + what + ": " + std::strerror(errno));
}

}  // namespace

RowWriter::RowWriter(fs::path partial, const std::string& header) : partial_(std::move(partial)) {
  fd_ = ::open(partial_.c_str(), O_WRONLY | O_CREAT | O_APPEND | O_CLOEXEC, 0644);
  if (fd_ < 0) fail(partial_, "cannot open");
  if (::lseek(fd_, 0, SEEK_END) == 0) append(header);
}

RowWriter::~RowWriter() {
  if (fd_ >= 0) ::close(fd_);
}

void RowWriter::append(const std::string& line) {
  const char* at = line.data();
  size_t left = line.size();
  while (left > 0) {
    const ssize_t written = ::write(fd_, at, left);
    if (written < 0 && errno == EINTR) continue;
    if (written <= 0) fail(partial_, "cannot write");
    at += written;
    left -= static_cast<size_t>(written);
  }
}

void RowWriter::finish(const fs::path& target) {
  if (::fsync(fd_) != 0) fail(partial_, "cannot sync");
  if (::close(fd_) != 0) {
    fd_ = -1;
    fail(partial_, "cannot close");
  }
  fd_ = -1;
  std::error_code error;
  fs::rename(partial_, target, error);
  if (error)
    throw std::runtime_error(target.string() + ": cannot rename into place: " + error.message());
}

}  // namespace sliderlab::sweep
