#include "render/ffmpeg_pipe.h"

#include <fstream>
#include <stdexcept>
#include <string>
#include <vector>

#include "util/decimal.h"

namespace sliderlab::render {
namespace {

std::string first_line_of(const std::filesystem::path& path) {
  std::ifstream in(path);
  std::string line;
  while (std::getline(in, line))
    if (!line.empty()) return line;
  return "no message";
}

}  // namespace

FfmpegPipe::FfmpegPipe(const std::filesystem::path& ffmpeg, const std::filesystem::path& output,
                       const std::filesystem::path& log, int width, int height, double fps,
                       const std::string& preset)
    : log_(log), frame_bytes_(static_cast<size_t>(width) * height * 3) {
  const std::vector<std::string> args = {
      ffmpeg.string(), "-hide_banner", "-nostats", "-loglevel", "error", "-y",
      // input: raw frames on stdin
      "-f", "rawvideo", "-pixel_format", "rgb24", "-video_size",
      std::to_string(width) + "x" + std::to_string(height), "-framerate",
      util::shortest_decimal(fps), "-i", "pipe:0", "-an",
      // output: H.264 in yuv420p, which browsers and most players need
      "-c:v", "libx264", "-preset", preset, "-crf", "20", "-pix_fmt", "yuv420p", "-movflags",
      "+faststart", "-f", "mp4", output.string()};
  try {
    // a larger pipe lets a whole row band through per wake-up
    ffmpeg_.emplace(
        args, util::ChildOptions{
                  .stdout_path = "/dev/null", .stderr_path = log, .stdin_pipe_bytes = 1 << 20});
  } catch (const std::exception& e) {
    throw std::runtime_error(std::string("render: ") + e.what());
  }
}

void FfmpegPipe::write(const std::uint8_t* rgb) {
  if (!ffmpeg_) throw std::logic_error("render: ffmpeg: write after finish");
  const std::error_code error = ffmpeg_->write(rgb, frame_bytes_);
  if (!error) return;
  // ffmpeg stopped reading: collect its exit and report its own reason first
  try {
    ffmpeg_->wait();
  } catch (const std::exception&) {
    // its log still says why
  }
  ffmpeg_.reset();
  throw std::runtime_error("render: ffmpeg stopped (" + error.message() +
                           "): " + first_line_of(log_));
}

void FfmpegPipe::finish() {
  if (!ffmpeg_) throw std::logic_error("render: ffmpeg: finished twice");
  int status = 0;
  try {
    status = ffmpeg_->wait();
  } catch (const std::exception& e) {
    ffmpeg_.reset();
    throw std::runtime_error(std::string("render: ") + e.what());
  }
  ffmpeg_.reset();
  if (status != 0) throw std::runtime_error("render: ffmpeg failed: " + first_line_of(log_));
}

}  // namespace sliderlab::render
