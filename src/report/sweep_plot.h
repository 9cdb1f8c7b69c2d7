// A sweep's figure, through gnuplot (plot.h's gnuplot_png):
//
//   one axis (or zipped axes): the metric against the axis' values, a line with points
//     (numbers on a linear axis, log when the values span over two decades and are
//     positive; other values evenly spaced under their labels)
//   two axes: a heat map of the metric over the grid (the thesis' Fig. 4.12), cells in
//     grid order under the axes' values, empty where the metric has no value
//
// A metric without a value (no settling time where a run does not settle) is NaN: a gap
// in the line, an empty cell in the map.
#pragma once

#include <filesystem>
#include <string>
#include <vector>

namespace sliderlab::report {

struct SweepPlotAxis {
  std::string key;
  std::vector<std::string> values;
};

// The gnuplot commands (after the terminal). values holds one number per point: for one
// axis, per value; for two, the first axis slowest. Throws std::invalid_argument for
// zero or more than two axes, or values of the wrong count.
std::string sweep_plot_script(const std::vector<SweepPlotAxis>& axes,
                              const std::vector<double>& values, const std::string& metric,
                              const std::string& title);

// Writes png atomically; throws std::runtime_error when gnuplot fails.
void plot_sweep(const std::vector<SweepPlotAxis>& axes, const std::vector<double>& values,
                const std::string& metric, const std::string& title,
                const std::filesystem::path& png);

}  // namespace sliderlab::report
