// Frames from the renderer to their writers on other threads: PNG files (several threads;
// each file depends only on its frame, so output does not depend on scheduling) and the
// video pipe (one thread, frames in order). Buffers are recycled; the renderer waits while
// all are in use, which bounds memory.
#pragma once

#include <condition_variable>
#include <deque>
#include <exception>
#include <filesystem>
#include <functional>
#include <mutex>
#include <thread>
#include <vector>

#include "render/ffmpeg_pipe.h"
#include "render/image.h"

namespace sliderlab::render {

// frame_000000.png, … : the name of frame k in a PNG sequence
std::string png_frame_name(int frame);

class FramePipeline {
 public:
  // png_dir empty: no PNGs; video null: no video.
  FramePipeline(std::filesystem::path png_dir, FfmpegPipe* video, int png_threads);
  // Stops the writers; frames not yet written are dropped.
  ~FramePipeline();
  FramePipeline(const FramePipeline&) = delete;
  FramePipeline& operator=(const FramePipeline&) = delete;

  // A free buffer to render the next frame into; blocks while all are in use.
  // Throws the first error a writer met.
  Image& next_buffer();
  // Hands the buffer from next_buffer() over as the next frame.
  void submit();
  // Waits until every frame is written; throws the first error a writer met.
  void finish();

 private:
  struct Slot {
    Image image;
    int frame = -1;
    int pending = 0;  // writers still to see it
  };
  // takes frames off `queue` and hands each to `work` until stopped or failed
  void drain(std::deque<int>& queue, const std::function<void(const Slot&)>& work);
  void png_writer();
  void video_writer();
  void release(int slot);  // with mutex_ held

  std::filesystem::path png_dir_;
  FfmpegPipe* video_;
  std::vector<Slot> slots_;
  std::deque<int> free_;
  std::deque<int> png_queue_;
  std::deque<int> video_queue_;
  int current_ = -1;
  int next_frame_ = 0;
  bool stopping_ = false;
  std::exception_ptr error_;
  std::mutex mutex_;
  std::condition_variable changed_;
  std::vector<std::thread> threads_;
};

}  // namespace sliderlab::render
