// Which scenarios of a report folder are also swept, and over which grid: a small data file
// beside the scenarios (DIR/report_sweeps.cfg), read before anything runs.
//
//   # comment
//   [SCENARIO.ini NAME]            one sweep of that scenario, written to OUT/<stem>/sweep_NAME
//   title = Fig. 4.12: ...         the figure's caption
//   grid = observer.k=1:20:12      an axis, as `sliderlab sweep --grid` takes it (one or two)
//   set = observer.mu=1            a key held fixed for this sweep (any number)
//   overlay = true                 also the time responses of its points, overlaid (one axis,
//                                  at most kMaxOverlayPoints points)
//
// Every sweep is bounded (kMaxReportSweepPoints), so a report's time stays predictable.
// Bad input: one line naming the file, its line and the key; exit 2 before anything runs.
#pragma once

#include <cstddef>
#include <filesystem>
#include <string>
#include <vector>

namespace sliderlab::app {

inline constexpr std::size_t kMaxReportSweepPoints = 400;
inline constexpr std::size_t kMaxOverlayPoints = 8;
inline constexpr const char* kReportSweepsFile = "report_sweeps.cfg";

struct ReportSweep {
  std::string scenario;           // the scenario's file name in the folder: "4_1_step.ini"
  std::string name;               // [A-Za-z0-9_-]: the folder sweep_<name>
  std::string title;              // caption
  std::vector<std::string> grid;  // "observer.k=1:20:12"
  std::vector<std::string> set;   // "observer.mu=1"
  bool overlay = false;           // also the points' time responses, overlaid
  std::size_t points = 0;         // the grid's size
};

// The sweeps of text (named source in errors), in file order. Throws InputError.
std::vector<ReportSweep> parse_report_sweeps(const std::string& text, const std::string& source);

// DIR/report_sweeps.cfg when it exists (else none), each naming one of scenario_files (file
// names). Throws InputError.
std::vector<ReportSweep> load_report_sweeps(const std::filesystem::path& dir,
                                            const std::vector<std::string>& scenario_files);

}  // namespace sliderlab::app
