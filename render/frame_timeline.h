// Which sim time each frame shows, and whether lanes and options can be rendered at all.
//
//   lanes (traces) + RenderOptions → Timeline: t_k = start + k · speed / fps, for every
//   t_k <= end (end < 0: the end of the longest trace)
//
// No GL and no drawing: the first stage of a frame (then frame_scene builds what a frame
// shows, frame_renderer draws it), kept apart so a bad option fails before any context
// exists and the frame times can be checked exactly without one.
#pragma once

#include <vector>

#include "render/render.h"

namespace sliderlab::render {

// The sim times of a render's frames: time(k) = start + k * step for k < frames.
struct Timeline {
  double start = 0;  // s
  double end = 0;    // s, the last frame is at or just before it
  double step = 0;   // sim seconds per frame (speed / fps)
  int frames = 0;
  double time(int frame) const { return start + frame * step; }
};

// Renders stop short of this many frames: a typo in speed or fps must not start a day-long job.
inline constexpr int kMaxFrames = 1'000'000;

// Checks lanes (labelled, with rows, times finite and increasing) and options; throws
// std::runtime_error with a one-line message naming the lane or option.
Timeline make_timeline(const std::vector<Lane>& lanes, const RenderOptions& options);

}  // namespace sliderlab::render
