// `sliderlab render DIR [DIR ...] [--out DIR] [--width N] [--height N] [--fps F]
//  [--speed S] [--start T] [--end T] [--no-png] [--no-video] [--at T] [--help]`: recorded
// runs replayed to PNG frames and an mp4 by the render library (render/render.h).
//
// Each DIR holds a trace.csv and becomes one lane, or is a compare folder whose cases
// become the lanes, or a sweep folder whose kept points do. --out defaults to the first
// DIR + "/render". With --at T only the frame at T is written, as one PNG: --out when it
// ends in .png, --out/frame_at_T.png for another --out, else first DIR/frame_at_T.png
// (T with three decimals); --fps, --speed, --no-png and --no-video are refused with it.
// Lanes and options are checked before anything is written.
#pragma once

#include <string>
#include <vector>

namespace sliderlab::cli {

// args are the words after "render"; returns 0. Throws UsageError for bad input (a
// missing or malformed trace, a bad option) and std::runtime_error when rendering or
// encoding fails, for the guarded entry to report.
int render_main(const std::vector<std::string>& args);

}  // namespace sliderlab::cli
