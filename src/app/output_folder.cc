#include "app/output_folder.h"

#include <unistd.h>

#include <stdexcept>

#include "app/input_error.h"
#include "util/atomic_file.h"

namespace sliderlab::app {
namespace fs = std::filesystem;

namespace {

constexpr size_t kMaxFolderName = 80;

bool is_safe(char c) {
  return (c >= 'a' && c <= 'z') || (c >= 'A' && c <= 'Z') || (c >= '0' && c <= '9') || c == '.' ||
         c == '_' || c == '+' || c == '-';
}

std::runtime_error folder_error(const fs::path& path, const std::string& what) {
  return std::runtime_error(path.string() + ": " + what);
}

}  // namespace

std::string safe_folder_name(std::string_view name) {
  std::string safe;
  for (const char c : name.substr(0, kMaxFolderName)) safe += is_safe(c) ? c : '_';
  if (!safe.empty() && safe.front() == '.') safe.front() = '_';
  return safe.empty() ? "unnamed" : safe;
}

fs::path default_output_folder(std::string_view name, std::string_view suffix) {
  return fs::path("out") / (safe_folder_name(name) + std::string(suffix));
}

void check_output_folder(const fs::path& path) {
  const auto refuse = [&](const std::string& why) {
    throw InputError("command line: --out: '" + path.string() + "' " + why, "out");
  };
  if (path.empty())
    throw InputError("command line: --out: empty; name a folder (or drop --out)", "out");
  if (fs::absolute(path).lexically_normal() == fs::absolute(path).root_path())
    refuse("is the root folder; name a new folder");
  std::error_code error;
  const fs::file_status status = fs::status(path, error);
  if (!fs::exists(status)) {
    // a parent that is a file cannot hold it
    for (fs::path parent = fs::absolute(path).parent_path(); !parent.empty();
         parent = parent.parent_path()) {
      if (fs::is_directory(parent)) break;
      if (fs::exists(parent)) refuse("cannot be made: " + parent.string() + " is not a folder");
      if (parent == parent.root_path()) break;
    }
    return;
  }
  if (!fs::is_directory(status)) refuse("exists and is not a folder");
  if (fs::exists(path / kOutputMarker)) return;
  if (fs::directory_iterator(path, error) != fs::directory_iterator())
    refuse("holds files sliderlab did not write; name a new or empty folder");
  if (error) refuse("cannot be read: " + error.message());
}

OutputFolder::OutputFolder(fs::path path) : path_(std::move(path)) {
  check_output_folder(path_);
}

void OutputFolder::open() {
  if (opened_) return;
  std::error_code error;
  for (fs::path p = fs::absolute(path_).lexically_normal(); !p.empty() && !fs::exists(p);
       p = p.parent_path()) {
    first_created_ = p;
    if (p == p.root_path()) break;
  }
  if (fs::exists(path_) && !fs::is_empty(path_)) {
    static int counter = 0;
    const fs::path absolute = fs::absolute(path_).lexically_normal();
    const fs::path aside =
        absolute.parent_path() / ("." + absolute.filename().string() + ".earlier-" +
                                  std::to_string(::getpid()) + "-" + std::to_string(counter++));
    fs::rename(path_, aside, error);
    if (error) throw folder_error(path_, "cannot set the earlier output aside: " + error.message());
    earlier_ = aside;
  }
  opened_ = true;
  fs::create_directories(path_, error);
  if (error) throw folder_error(path_, "cannot create the folder: " + error.message());
  util::write_file_atomically(path_ / kOutputMarker, "written by sliderlab\n");
}

void OutputFolder::commit() {
  committed_ = true;
  std::error_code ignored;
  if (earlier_) fs::remove_all(*earlier_, ignored);
}

OutputFolder::~OutputFolder() {
  if (!opened_ || committed_) return;
  std::error_code ignored;
  if (first_created_) {
    fs::remove_all(*first_created_, ignored);
  } else {
    fs::remove_all(path_, ignored);
    if (!earlier_) fs::create_directory(path_, ignored);  // it was there, empty
  }
  if (earlier_) fs::rename(*earlier_, path_, ignored);
}

}  // namespace sliderlab::app
