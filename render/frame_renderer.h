// Draws frames of a render into memory: for each lane, the rail and slider in 3D with the
// reference ghost and force arrows, a HUD and strip charts of position and friction.
// The GL side of render_lanes; tests and benchmarks use it to look at frames directly.
#pragma once

#include <memory>
#include <vector>

#include "render/image.h"
#include "render/render.h"
#include "render/scene_layout.h"

namespace sliderlab::render {

// The sim times of a render's frames: time(k) = start + k * step for k < frames.
struct Timeline {
  double start = 0;  // s
  double end = 0;    // s, the last frame is at or just before it
  double step = 0;   // sim seconds per frame (speed / fps)
  int frames = 0;
  double time(int frame) const { return start + frame * step; }
};

// Checks lanes (labelled, with rows, times finite and increasing) and options; throws
// std::runtime_error with a one-line message naming the lane or option.
Timeline make_timeline(const std::vector<Lane>& lanes, const RenderOptions& options);

class FrameRenderer {
 public:
  // Validates as make_timeline does, then creates the GL context current on this thread;
  // render() must be called on the same thread.
  FrameRenderer(const std::vector<Lane>& lanes, const RenderOptions& options);
  ~FrameRenderer();
  FrameRenderer(const FrameRenderer&) = delete;
  FrameRenderer& operator=(const FrameRenderer&) = delete;

  const Timeline& timeline() const;
  const SceneLayout& layout() const;
  // Draws every lane at sim time t (s) into image (resized to the frame size).
  void render(double t, Image& image);
  void render_frame(int frame, Image& image) { render(timeline().time(frame), image); }

 private:
  struct Impl;
  std::unique_ptr<Impl> impl_;
};

}  // namespace sliderlab::render
