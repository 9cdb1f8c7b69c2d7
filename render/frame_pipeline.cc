#include "render/frame_pipeline.h"

#include <cstdio>
#include <functional>

namespace sliderlab::render {

std::string png_frame_name(int frame) {
  char name[32];
  std::snprintf(name, sizeof name, "frame_%06d.png", frame);
  return name;
}

FramePipeline::FramePipeline(std::filesystem::path png_dir, FfmpegPipe* video, int png_threads)
    : png_dir_(std::move(png_dir)), video_(video) {
  const int writers = png_dir_.empty() ? 0 : std::max(png_threads, 1);
  // enough buffers that every writer has one while the renderer fills the next
  slots_.resize(static_cast<size_t>(writers) + 3);
  for (size_t i = 0; i < slots_.size(); ++i) free_.push_back(static_cast<int>(i));
  for (int i = 0; i < writers; ++i) threads_.emplace_back([this] { png_writer(); });
  if (video_) threads_.emplace_back([this] { video_writer(); });
}

FramePipeline::~FramePipeline() {
  {
    std::lock_guard lock(mutex_);
    stopping_ = true;
    png_queue_.clear();
    video_queue_.clear();
  }
  changed_.notify_all();
  for (std::thread& thread : threads_) thread.join();
}

Image& FramePipeline::next_buffer() {
  std::unique_lock lock(mutex_);
  changed_.wait(lock, [this] { return !free_.empty() || error_; });
  if (error_) std::rethrow_exception(error_);
  current_ = free_.front();
  free_.pop_front();
  return slots_[static_cast<size_t>(current_)].image;
}

void FramePipeline::submit() {
  {
    std::lock_guard lock(mutex_);
    Slot& slot = slots_[static_cast<size_t>(current_)];
    slot.frame = next_frame_++;
    slot.pending = (png_dir_.empty() ? 0 : 1) + (video_ ? 1 : 0);
    if (!png_dir_.empty()) png_queue_.push_back(current_);
    if (video_) video_queue_.push_back(current_);
    if (slot.pending == 0) free_.push_back(current_);
    current_ = -1;
  }
  changed_.notify_all();
}

void FramePipeline::finish() {
  std::unique_lock lock(mutex_);
  changed_.wait(lock, [this] { return free_.size() == slots_.size() || error_; });
  if (error_) std::rethrow_exception(error_);
}

void FramePipeline::release(int slot) {
  if (--slots_[static_cast<size_t>(slot)].pending == 0) free_.push_back(slot);
}

void FramePipeline::drain(std::deque<int>& queue, const std::function<void(const Slot&)>& work) {
  while (true) {
    int slot = -1;
    {
      std::unique_lock lock(mutex_);
      changed_.wait(lock, [&] { return stopping_ || !queue.empty(); });
      if (stopping_ || error_) return;
      slot = queue.front();
      queue.pop_front();
    }
    std::exception_ptr error;
    try {
      work(slots_[static_cast<size_t>(slot)]);
    } catch (...) {
      error = std::current_exception();
    }
    {
      std::lock_guard lock(mutex_);
      if (error && !error_) error_ = error;
      release(slot);
    }
    changed_.notify_all();
  }
}

void FramePipeline::png_writer() {
  drain(png_queue_, [this](const Slot& frame) {
    write_png(frame.image, png_dir_ / png_frame_name(frame.frame));
  });
}

void FramePipeline::video_writer() {
  drain(video_queue_, [this](const Slot& frame) { video_->write(frame.image.rgb.data()); });
}

}  // namespace sliderlab::render
