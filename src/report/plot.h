// Plots of runs with gnuplot (pngcairo): position and reference, velocity, friction
// and its estimate, one curve per case on a shared time axis.
#pragma once

#include <filesystem>
#include <string>
#include <vector>

#include "report/metrics.h"

namespace sliderlab::report {

struct PlotCase {
  std::string name;
  std::filesystem::path trace_csv;
};

bool plotting_available();  // gnuplot on PATH

// A string as a gnuplot single-quoted literal ('' stands for ').
std::string gnuplot_quote(const std::string& text);
// Runs gnuplot on `commands` after a pngcairo terminal of width x height px that writes
// png under a temporary name; renames it into place, or removes it and throws
// std::runtime_error when gnuplot fails.
void gnuplot_png(const std::filesystem::path& png, int width, int height,
                 const std::string& commands);
// Writes png atomically; throws std::runtime_error when gnuplot fails.
void plot_cases(const std::vector<PlotCase>& cases, const std::string& title, TrackedSignal tracked,
                const std::filesystem::path& png);

}  // namespace sliderlab::report
