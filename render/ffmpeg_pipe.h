// An H.264 encoder in a child process: raw RGB frames are written to ffmpeg's stdin.
//
//   frame (width x height x 3 bytes, top row first) -> [util::ChildProcess ffmpeg] -> mp4
//
// ffmpeg is started from an argument vector (posix_spawn), never through a shell; its
// diagnostics go to a log file whose first line explains a failure.
#pragma once

#include <cstdint>
#include <filesystem>
#include <optional>
#include <string>

#include "util/child_process.h"

namespace sliderlab::render {

class FfmpegPipe {
 public:
  // Starts ffmpeg (a path, or a name looked up on PATH) writing an mp4 (H.264 with the
  // given x264 preset, yuv420p) to `output` from frames of width x height px at fps
  // frames/s. Its diagnostics go to `log`. Throws std::runtime_error if it cannot start.
  FfmpegPipe(const std::filesystem::path& ffmpeg, const std::filesystem::path& output,
             const std::filesystem::path& log, int width, int height, double fps,
             const std::string& preset);
  // Without finish(), ffmpeg is stopped and reaped (the caller removes the output).
  ~FfmpegPipe() = default;
  FfmpegPipe(const FfmpegPipe&) = delete;
  FfmpegPipe& operator=(const FfmpegPipe&) = delete;

  // One frame: width * height * 3 bytes, top row first. Throws if ffmpeg has gone away.
  void write(const std::uint8_t* rgb);
  // Closes the input and waits; throws with ffmpeg's first error line unless it succeeded.
  void finish();

 private:
  std::filesystem::path log_;
  size_t frame_bytes_;
  std::optional<util::ChildProcess> ffmpeg_;  // empty once finished or failed
};

}  // namespace sliderlab::render
