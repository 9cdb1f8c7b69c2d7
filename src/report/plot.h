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
// Writes png atomically; throws std::runtime_error when gnuplot fails.
void plot_cases(const std::vector<PlotCase>& cases, const std::string& title, TrackedSignal tracked,
                const std::filesystem::path& png);

}  // namespace sliderlab::report
