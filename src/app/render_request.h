// Rendering, by the sliderlab-render executable beside the running one, so that a process
// of the application layer never links libOSMesa and starts without loading LLVM:
//
//   run folders (trace.csv each) + labels + options → sliderlab-render lanes ... (its
//     stdout and stderr kept aside) → what it said, or its error rethrown here as the
//     exception it was in the child
//   `sliderlab render ARGS` → sliderlab-render render ARGS (its output is the caller's)
//
// A SIGINT or SIGTERM received while the child runs is passed on to it once (it leads its
// own process group, so a terminal's ^C reaches it only through us); it stops at its next
// frame and removes its temporaries, then the call throws util::Interrupted.
#pragma once

#include <filesystem>
#include <string>
#include <vector>

#include "render/render.h"  // the options only (GL-free)

namespace sliderlab::app {

// One run folder holding trace.csv, drawn as a lane named label.
struct RenderLane {
  std::string label;
  std::filesystem::path dir;
};

struct RenderRequest {
  std::vector<RenderLane> lanes;
  render::RenderOptions options;  // out_dir: where the frames and the video go
};

struct RenderOutcome {
  std::string printed;   // "rendered N frames -> VIDEO\n" (none when quiet)
  std::string warnings;  // what the renderer warned of (e.g. no ffmpeg), lines
};

// Renders the lanes into request.options.out_dir. Throws InputError (bad lanes or
// options), std::runtime_error with the renderer's one-line message, or util::Interrupted.
RenderOutcome render_lanes(const RenderRequest& request, bool quiet = false);

// Runs `sliderlab-render render args` with our stdout and stderr; returns its exit status.
int run_render_command(const std::vector<std::string>& args);

// sliderlab-render beside the running executable (/proc/self/exe). Throws
// std::runtime_error naming where it looked when it is not there.
std::filesystem::path render_executable();

}  // namespace sliderlab::app
