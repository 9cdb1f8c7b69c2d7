#include "render/frame_timeline.h"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <stdexcept>
#include <string>

namespace sliderlab::render {
namespace {

std::string format(const char* pattern, double value) {
  char buffer[64];
  std::snprintf(buffer, sizeof buffer, pattern, value);
  return buffer;
}

void check(bool ok, const std::string& what) {
  if (!ok) throw std::runtime_error("render: " + what);
}

// Checks every lane's rows; returns the time of the latest last row, s.
double checked_trace_end(const std::vector<Lane>& lanes) {
  if (lanes.empty()) throw std::runtime_error("render: no lanes to render");
  double trace_end = -INFINITY;
  for (const Lane& lane : lanes) {
    const std::string name = "lane '" + lane.label + "'";
    if (lane.label.empty()) throw std::runtime_error("render: a lane has no label");
    if (lane.trace.rows.empty())
      throw std::runtime_error("render: " + name + ": trace has no rows");
    double previous = -INFINITY;
    for (const sim::TraceRow& row : lane.trace.rows) {
      for (const double value : {row.t, row.r_p, row.p, row.u, row.u_delayed, row.F, row.F_hat})
        if (!std::isfinite(value))
          throw std::runtime_error("render: " + name +
                                   ": non-finite value at t = " + format("%g", row.t));
      if (!(row.t > previous))
        throw std::runtime_error("render: " + name +
                                 ": time does not increase at t = " + format("%g", row.t));
      previous = row.t;
    }
    trace_end = std::max(trace_end, lane.trace.rows.back().t);
  }
  return trace_end;
}

}  // namespace

Timeline make_timeline(const std::vector<Lane>& lanes, const RenderOptions& options) {
  const double trace_end = checked_trace_end(lanes);
  check(options.width >= 16 && options.width <= 8192,
        "width must be 16..8192 px, not " + std::to_string(options.width));
  check(options.height >= 16 && options.height <= 8192,
        "height must be 16..8192 px, not " + std::to_string(options.height));
  check(!options.video || (options.width % 2 == 0 && options.height % 2 == 0),
        "width and height must be even for a yuv420p video (" + std::to_string(options.width) +
            "x" + std::to_string(options.height) + ")");
  check(options.height / static_cast<int>(lanes.size()) >= 16,
        "height " + std::to_string(options.height) + " px is too small for " +
            std::to_string(lanes.size()) + " lanes");
  check(std::isfinite(options.fps) && options.fps > 0 && options.fps <= 1000,
        "fps must be in (0, 1000], not " + format("%g", options.fps));
  check(std::isfinite(options.speed) && options.speed > 0,
        "speed must be > 0, not " + format("%g", options.speed));
  check(std::isfinite(options.start) && options.start >= 0,
        "start must be >= 0 s, not " + format("%g", options.start));
  const double end = options.end < 0 ? trace_end : options.end;
  check(std::isfinite(end), "end must be finite");
  check(end > options.start, "end (" + format("%g", end) + " s) must be after start (" +
                                 format("%g", options.start) + " s)");
  check(options.start < trace_end, "start (" + format("%g", options.start) +
                                       " s) is past the traces' end (" + format("%g", trace_end) +
                                       " s)");
  Timeline timeline;
  timeline.start = options.start;
  timeline.end = end;
  timeline.step = options.speed / options.fps;
  // the 1e-9 keeps a frame that lands on end by arithmetic but rounds a hair past it
  const double frames = std::floor((end - options.start) / timeline.step + 1e-9) + 1;
  check(frames <= kMaxFrames, format("%.0f", frames) + " frames is too many (at most " +
                                  std::to_string(kMaxFrames) + "); raise speed or lower fps");
  timeline.frames = static_cast<int>(frames);
  return timeline;
}

}  // namespace sliderlab::render
