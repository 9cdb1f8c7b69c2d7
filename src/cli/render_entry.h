// The commands of the sliderlab-render executable, which holds the OSMesa renderer so that
// sliderlab itself never loads libOSMesa (and the LLVM it pulls in, some 70 ms and 50 MB
// at every process start):
//
//   sliderlab render ARGS        → sliderlab-render render ARGS     → render_command_main
//   sliderlab run|compare --render → trace.csv per run folder
//                                → sliderlab-render lanes ...       → render_lanes_main
//
// render_command_main is `sliderlab render` as the user sees it (its help, messages and
// exit codes). render_lanes_main replays the run folders a run or compare has just written,
// each under the lane label the command gives it, and prints what --render prints; it is
// not meant to be typed by hand.
#pragma once

#include <string>
#include <vector>

namespace sliderlab::render {

// `sliderlab render DIR [DIR ...] [--out DIR] [--width N] [--height N] [--fps F]
//  [--speed S] [--start T] [--end T] [--no-png] [--no-video] [--at T] [--help]`: recorded
// runs replayed to PNG frames and an mp4.
//
// Each DIR holds a trace.csv and becomes one lane, or is a compare folder whose cases
// become the lanes, or a sweep folder whose kept points do. --out defaults to the first
// DIR + "/render". With --at T only the frame at T is written, as one PNG: --out when it
// ends in .png, --out/frame_at_T.png for another --out, else first DIR/frame_at_T.png
// (T with three decimals); --fps, --speed, --no-png and --no-video are refused with it.
// Lanes and options are checked before anything is written.
//
// args are the words after "render"; returns 0. Throws cli::UsageError for bad input (a
// missing or malformed trace, a bad option) and std::runtime_error when rendering or
// encoding fails, for the guarded entry to report.
int render_command_main(const std::vector<std::string>& args);

// `lanes --out=DIR --width=N --height=N --fps=F --speed=S --start=T --end=T --preset=P
//  [--no-png] [--no-video] [--quiet] --lane=LABEL --dir=DIR [--lane=LABEL --dir=DIR ...]`:
// DIR/trace.csv of each run as a lane named LABEL (pairs in order), rendered to --out;
// prints "rendered N frames -> VIDEO" unless --quiet. Throws as render_command_main.
int render_lanes_main(const std::vector<std::string>& args);

}  // namespace sliderlab::render
