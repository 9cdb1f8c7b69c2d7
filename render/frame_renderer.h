// Draws frames of a render into memory: the scenes frame_scene builds, handed to GL
// (OSMesa, llvmpipe) batch by batch, then read back as an RGB image.
//
//   t → SceneBuilder::build → FrameScene → [backdrops | per lane: lit mesh, outlines,
//   overlay | chart lines | text and cursors] → Image (top row first)
//
// The mjr_ half of a MuJoCo-style split and the only code that calls GL: what a frame shows
// is decided GL-free (frame_timeline, frame_scene), so only how it is drawn lives here. The
// GL side of render_lanes; tests and benchmarks use it to look at frames directly.
#pragma once

#include <memory>
#include <vector>

#include "render/frame_scene.h"
#include "render/frame_timeline.h"
#include "render/image.h"
#include "render/render.h"
#include "render/scene_layout.h"

namespace sliderlab::render {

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
  const SceneBuilder& scene_builder() const;
  // Draws every lane at sim time t (s) into image (resized to the frame size).
  void render(double t, Image& image);
  void render_frame(int frame, Image& image) { render(timeline().time(frame), image); }

 private:
  struct Impl;
  std::unique_ptr<Impl> impl_;
};

}  // namespace sliderlab::render
