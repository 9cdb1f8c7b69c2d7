// An H.264 encoder in a child process: raw RGB frames are written to ffmpeg's stdin.
// ffmpeg is started from an argument vector (posix_spawn), never through a shell.
#pragma once

#include <cstdint>
#include <filesystem>
#include <optional>
#include <string>

namespace sliderlab::render {

// Full path of an executable found on PATH, if any.
std::optional<std::filesystem::path> find_on_path(const char* program);

class FfmpegPipe {
 public:
  // Starts ffmpeg writing an mp4 (H.264 with the given x264 preset, yuv420p) to `output`
  // from frames of width x height at fps. Its diagnostics go to `log`. Throws
  // std::runtime_error if it cannot start.
  FfmpegPipe(const std::filesystem::path& ffmpeg, const std::filesystem::path& output,
             const std::filesystem::path& log, int width, int height, double fps,
             const std::string& preset);
  // Without finish(), stops ffmpeg and waits for it (the caller removes the output).
  ~FfmpegPipe();
  FfmpegPipe(const FfmpegPipe&) = delete;
  FfmpegPipe& operator=(const FfmpegPipe&) = delete;

  // One frame: width * height * 3 bytes, top row first. Throws if ffmpeg has gone away.
  void write(const std::uint8_t* rgb);
  // Closes the input and waits; throws with ffmpeg's first error line unless it succeeded.
  void finish();

 private:
  [[noreturn]] void fail(const std::string& what);

  std::filesystem::path log_;
  size_t frame_bytes_;
  int input_ = -1;  // write end of ffmpeg's stdin
  int pid_ = -1;
};

}  // namespace sliderlab::render
