// `sliderlab render ...` and `run`/`compare --render`, by the sliderlab-render executable
// beside this one (cli/render_entry.h), so that sliderlab itself never links libOSMesa
// and a command that does not render starts without loading LLVM:
//
//   sliderlab render ARGS  → sliderlab-render render ARGS (its output is ours; its exit code)
//   --render: run folders (trace.csv each) + labels + options
//     → sliderlab-render lanes ... (stderr kept aside) → its error rethrown here, so the
//       guarded entry reports it as if the render had run in this process
//
// A SIGINT or SIGTERM we receive while the child runs is passed on to it once (it leads
// its own process group, so a terminal's ^C reaches it only through us); it stops at its
// next frame and removes its temporaries, then we stop too.
#pragma once

#include <filesystem>
#include <string>
#include <vector>

#include "render/render.h"

namespace sliderlab::cli {

// args are the words after "render"; returns sliderlab-render's exit status (it prints the
// help, messages and errors itself). Throws std::runtime_error when it cannot be started.
int render_main(const std::vector<std::string>& args);

// One run folder holding trace.csv, drawn as a lane named label.
struct RenderLaneFolder {
  std::string label;
  std::filesystem::path dir;
};

// Renders the folders as lanes of one video into options.out_dir and prints what --render
// prints ("rendered N frames -> VIDEO", unless quiet). Throws what rendering in process
// would: UsageError, std::runtime_error with the renderer's one-line message, or
// util::Interrupted when the renderer was stopped by SIGINT or SIGTERM.
void render_lane_folders(const std::vector<RenderLaneFolder>& lanes,
                         const render::RenderOptions& options, bool quiet);

// sliderlab-render beside the running executable (/proc/self/exe). Throws
// std::runtime_error naming where it looked when it is not there.
std::filesystem::path render_executable();

}  // namespace sliderlab::cli
