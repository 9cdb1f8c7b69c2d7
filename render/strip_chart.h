// The strip charts of a lane: a value range shared by every lane, and each signal decimated
// to the plot's pixel columns.
//
//   column c covers t in [start + c·w, start + (c+1)·w), w = (end - start) / plot width;
//   it draws a vertical line at the column's centre through four values: the one in effect
//   at its left edge, its first extreme, its second (min and max in the order they occur)
//   and the one in effect at its right edge, where the next column starts. So spikes
//   narrower than a pixel survive, neighbouring columns join with a horizontal segment at
//   a value that occurred, and a force (held over its tick: trace_sample) is drawn as the
//   steps it is, never through a value between two ticks' forces
//
// No GL: the polylines are built once per render, then uploaded and drawn up to the
// frame's cursor column by frame_renderer.
#pragma once

#include <vector>

#include "render/render.h"
#include "render/scene_geometry.h"
#include "render/scene_layout.h"

namespace sliderlab::render {

struct Range {
  double lo = 0;
  double hi = 0;
};

// The range of the fields over every lane's rows in [start, end] (s) and their values at
// start (a force held from an earlier row), widened about its
// middle to at least minimum_span and padded by 8 % each side so lines clear the frame.
// Shared over lanes so the charts compare at a glance.
Range value_range(const std::vector<Lane>& lanes, double start, double end,
                  std::initializer_list<double sim::TraceRow::*> fields, double minimum_span);

inline constexpr int kChartVerticesPerColumn = 4;

// kChartVerticesPerColumn vertices (x, y in image px) per plot column of the field over [start,
// end] (s); values map linearly from range onto the plot's height (hi at the top), clamped to it.
std::vector<float> chart_polyline(const sim::Trace& trace, double sim::TraceRow::*field,
                                  double start, double end, const PixelRect& plot,
                                  const Range& range);

// The plot inside a chart panel: room on the left for the axis values and below for the
// times and legend, both in a font of font_px.
PixelRect plot_area(const PixelRect& panel, int font_px);

// The columns drawn at sim time t (s) of a chart over [start, end]: 1 at start, the plot's
// width at end, the cursor in the last of them.
int chart_columns(const PixelRect& plot, double start, double end, double t);

struct ChartSeries {
  Color color{};
  std::vector<float> xy;  // chart_polyline
};

struct StripChart {
  PixelRect panel;
  PixelRect plot;
  Range range;
  bool friction = false;            // F and F̂ in N; else p and r_p in m
  std::vector<ChartSeries> series;  // drawn in order
};

}  // namespace sliderlab::render
