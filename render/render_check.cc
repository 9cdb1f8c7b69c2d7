#include "render/render_check.h"

#include <algorithm>
#include <stdexcept>
#include <string>
#include <vector>

#include "render/frame_timeline.h"

namespace sliderlab::render {
namespace {

namespace fs = std::filesystem;

bool is_render_output(const fs::path& entry) {
  const std::string name = entry.filename().string();
  // frame_DDDDDD.png
  const bool frame =
      name.size() == 16 && name.rfind("frame_", 0) == 0 && name.compare(12, 4, ".png") == 0 &&
      std::all_of(name.begin() + 6, name.begin() + 12, [](char c) { return c >= '0' && c <= '9'; });
  return fs::is_regular_file(entry) && (name == kVideoName || frame);
}

}  // namespace

void check_out_dir(const fs::path& out_dir) {
  if (out_dir.empty()) throw std::runtime_error("render: no output directory given");
  std::error_code error;
  const fs::file_status status = fs::status(out_dir, error);
  if (!fs::exists(status)) return;
  if (!fs::is_directory(status))
    throw std::runtime_error(out_dir.string() + ": exists and is not a directory");
  for (const fs::directory_entry& entry : fs::directory_iterator(out_dir))
    if (!is_render_output(entry.path()))
      throw std::runtime_error(out_dir.string() + ": holds " + entry.path().filename().string() +
                               ", which a render did not write; choose another output directory");
}

void validate_render(const std::vector<Lane>& lanes, const RenderOptions& options) {
  make_timeline(lanes, options);
  const std::vector<std::string> presets = {"ultrafast", "superfast", "veryfast", "faster",  "fast",
                                            "medium",    "slow",      "slower",   "veryslow"};
  if (options.video &&
      std::find(presets.begin(), presets.end(), options.video_preset) == presets.end())
    throw std::runtime_error("render: unknown x264 preset '" + options.video_preset + "'");
  if (options.png || options.video) check_out_dir(options.out_dir);
}

}  // namespace sliderlab::render
