// Where a command writes, and undoing it when the command fails:
//
//   --out PATH, or out/<sanitised scenario name><suffix>
//     → [check: new, empty, or marked as written by sliderlab before]   (else exit 2)
//     → open(): the folder with its marker, an earlier content set aside
//     → commit(): keep it, drop the earlier content
//       or, on any failure or interrupt, the destructor: the folder as it was before
//
// A name from a scenario file may hold "../", "/", newlines or control characters; the
// default folder is built from a sanitised name, so it always stays one folder under out/.
#pragma once

#include <filesystem>
#include <optional>
#include <string>
#include <string_view>

namespace sliderlab::app {

// name's characters outside [A-Za-z0-9._+-] become '_', a leading '.' too, and the
// result is cut to 80 bytes; "" gives "unnamed". Always one harmless path component.
std::string safe_folder_name(std::string_view name);

// out/<safe_folder_name(name)><suffix>
std::filesystem::path default_output_folder(std::string_view name, std::string_view suffix);

// The file a command puts in every folder it writes, so a later run may replace it.
inline constexpr const char* kOutputMarker = ".sliderlab";

// Throws InputError ("command line: --out: ...") unless path may be written: new, an
// empty folder, or a folder holding the marker. An empty path and "/" are refused.
void check_output_folder(const std::filesystem::path& path);

class OutputFolder {
 public:
  // Checks path (check_output_folder); creates nothing yet.
  explicit OutputFolder(std::filesystem::path path);
  // Unless committed: removes what was written and puts the earlier content back.
  ~OutputFolder();
  OutputFolder(const OutputFolder&) = delete;
  OutputFolder& operator=(const OutputFolder&) = delete;

  const std::filesystem::path& path() const { return path_; }
  // Creates the folder (and its missing parents) with the marker; an earlier content is
  // moved aside. Throws std::runtime_error naming the folder.
  void open();
  // The new content stays; the earlier one is removed.
  void commit();

 private:
  std::filesystem::path path_;
  std::optional<std::filesystem::path> first_created_;  // the outermost folder open() made
  std::optional<std::filesystem::path> earlier_;        // where the earlier content waits
  bool opened_ = false;
  bool committed_ = false;
};

}  // namespace sliderlab::app
