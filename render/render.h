// Off-screen rendering of recorded runs to PNG sequences and H.264 videos.
//
// traces (one lane per case) → [sample at frame times] → [OSMesa scene + HUD + charts]
//   → out_dir/frame_000000.png … and out_dir/video.mp4
//
// Rendering replays traces; it runs no physics and needs no display or GPU (Mesa llvmpipe).
// Frame k shows sim time t_k = start + k * speed / fps, for every t_k <= end.
#pragma once

#include <filesystem>
#include <string>
#include <vector>

#include "report/trace.h"

namespace sliderlab::render {

struct RenderOptions {
  // Directory the render owns: it is replaced as a whole when the render succeeds, and
  // must not exist or hold only a previous render's output (frame_*.png, video.mp4).
  std::filesystem::path out_dir;
  int width = 1280;    // px, 16…8192, even when a video is written
  int height = 720;    // px, 16…8192, even when a video is written
  double fps = 30;     // video frames per video second
  double speed = 1.0;  // sim seconds per video second: < 1 slow motion, > 1 time lapse
  double start = 0;    // s, sim time of the first frame
  double end = -1;     // s, sim time of the last frame; < 0: the end of the longest trace
  bool png = true;     // write frame_000000.png … (zlib level 1, SUB filter)
  bool video = true;   // write video.mp4 (H.264, yuv420p) when ffmpeg is on PATH
  // x264 preset: ultrafast keeps encoding cheap next to rendering on a small machine, at
  // about three times the file size of veryfast (some 2.5 Mbit/s at 1280x720)
  std::string video_preset = "ultrafast";
  // a progress line on stderr for a render over a second (util/progress); off where the
  // caller captures stderr (run and compare --render read it back for errors)
  bool progress = false;
};

// One case drawn as a horizontal band of the frame; lanes are stacked top to bottom.
struct Lane {
  std::string label;
  sim::Trace trace;
};

struct RenderResult {
  int frames = 0;
  std::filesystem::path out_dir;            // empty when nothing was written
  std::vector<std::filesystem::path> pngs;  // out_dir/frame_000000.png …; empty without PNGs
  std::filesystem::path video;              // out_dir/video.mp4; empty without a video
  bool ffmpeg_missing = false;              // a video was asked for but ffmpeg is not on PATH
};

// Renders the lanes on one time base. Output appears only complete: frames and video are
// written under a temporary name next to out_dir and renamed into place at the end; on
// failure nothing is left behind. Throws std::runtime_error with a one-line message.
RenderResult render_lanes(const std::vector<Lane>& lanes, const RenderOptions& options);

// Checks lanes and options as render_lanes does, without rendering; throws the same errors.
void validate_render(const std::vector<Lane>& lanes, const RenderOptions& options);

// Renders the one frame at sim time t (s) to the PNG file `png` (written under a temporary
// name and renamed into place); the charts span the timeline the options give, as in a
// render_lanes frame at t. t must lie in that timeline's [start, end]: else, or when the
// lanes or options are bad, throws std::runtime_error with a one-line message and writes
// nothing. options.out_dir, png and video are not used.
// Checks what render_snapshot checks, without rendering; throws the same errors.
void validate_snapshot(const std::vector<Lane>& lanes, const RenderOptions& options, double t);
void render_snapshot(const std::vector<Lane>& lanes, const RenderOptions& options, double t,
                     const std::filesystem::path& png);

// Reads the lanes of run directories: each holds trace.csv and becomes a lane labelled with
// its last path component. A compare output directory (comparison.csv plus one subdirectory
// per case) expands into its cases: no_friction, uncompensated, compensated, then any other
// case subdirectories in name order. A sweep output directory (sweep.csv plus point_NNN/
// for the points whose traces were kept, `sweep --traces`) expands into its kept points in
// point order, each labelled with its name and grid values ("point_001 observer.k=5"); one
// with no kept trace is an error that says to run the sweep with --traces. Throws
// std::runtime_error naming the bad file.
std::vector<Lane> load_lanes(const std::vector<std::filesystem::path>& dirs);

}  // namespace sliderlab::render
