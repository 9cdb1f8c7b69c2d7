// The folders sliderlab writes, named in one place: every command that writes them and
// every reader (render, report) takes the names from here.
//
//   run:      OUT/trace.csv, metrics.json, scenario.ini, plot.png [, render/]
//   compare:  OUT/<case>/ (a run folder each), comparison.csv, comparison.md,
//             comparison.png [, render/]
//   sweep:    OUT/sweep.json, sweep.csv (.partial while it runs), sweep.md, sweep.png
//             [, point_NNN/ (a run folder each, with --traces)]
//   analysis: OUT/nyquist_<loop>.csv, bode_<loop>.csv, margins.csv, analysis.json,
//             nyquist.png, bode.png
#pragma once

#include <array>
#include <cstddef>
#include <string>
#include <string_view>
#include <vector>

namespace sliderlab::report::layout {

// a run folder
inline constexpr const char* kTrace = "trace.csv";
inline constexpr const char* kMetrics = "metrics.json";
inline constexpr const char* kResolvedScenario = "scenario.ini";
inline constexpr const char* kPlot = "plot.png";
inline constexpr const char* kRender = "render";

// a compare folder: stem of its table files, the files, and its overlaid figure
inline constexpr const char* kComparison = "comparison";
inline constexpr const char* kComparisonTable = "comparison.csv";
inline constexpr const char* kComparisonMarkdown = "comparison.md";
inline constexpr const char* kComparisonPlot = "comparison.png";

// a sweep folder
inline constexpr const char* kSweepManifest = "sweep.json";
inline constexpr const char* kSweepTable = "sweep.csv";
inline constexpr const char* kSweepPartial = "sweep.csv.partial";
inline constexpr const char* kSweepMarkdown = "sweep.md";
inline constexpr const char* kSweepPlot = "sweep.png";
// what a new sweep removes before it starts (its manifest first)
inline constexpr std::array<const char*, 5> kSweepFiles = {
    kSweepManifest, kSweepTable, kSweepPartial, kSweepMarkdown, kSweepPlot};
inline constexpr std::string_view kPointPrefix = "point_";

// an analysis folder
inline std::string nyquist_file(const std::string& loop) {
  return "nyquist_" + loop + ".csv";
}
inline std::string bode_file(const std::string& loop) {
  return "bode_" + loop + ".csv";
}
inline constexpr const char* kMargins = "margins.csv";
inline constexpr const char* kAnalysis = "analysis.json";
inline constexpr const char* kNyquistPlot = "nyquist.png";
inline constexpr const char* kBodePlot = "bode.png";

// "point_007": the folder of a sweep point's kept trace (--traces)
std::string point_folder(std::size_t index);
// what point_index gives for a name that is not a point folder's
inline constexpr std::size_t kNotAPoint = static_cast<std::size_t>(-1);
// the point index of a point folder's name ("point_007" → 7), else kNotAPoint
std::size_t point_index(std::string_view folder_name);

// How many of a sweep.csv header's columns come before the metrics: "point" and the grid
// keys (the header's size when it has no metric columns).
std::size_t sweep_label_columns(const std::vector<std::string>& header);

}  // namespace sliderlab::report::layout
