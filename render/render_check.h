// What a render is checked against before anything is drawn, without GL:
//
//   lanes + RenderOptions → [timeline, x264 preset, output folder] → ok, or a one-line error
//
// Kept apart from the drawing (and so from libOSMesa and the LLVM it loads) so that a
// command can refuse bad --render options before it simulates, in a process that never
// renders: the drawing runs in the sliderlab-render executable.
#pragma once

#include <filesystem>

#include "render/render.h"

namespace sliderlab::render {

inline constexpr const char* kVideoName = "video.mp4";

// out_dir is replaced as a whole, so it must not exist or hold only an earlier render's
// frame_NNNNNN.png and video.mp4. Throws std::runtime_error naming the folder and the
// foreign entry.
void check_out_dir(const std::filesystem::path& out_dir);

}  // namespace sliderlab::render
