// One experiment of `sliderlab report`: a scenario's runs under OUT/<stem>/ and the page
// section describing them.
//
//   scenario file → its comment head (section, figure numbers, words)
//     → compare (in process) → OUT/<stem>/compare/: comparison.png (the cases overlaid),
//       comparison.csv → the metrics table
//     → each sweep of report_sweeps.cfg → OUT/<stem>/sweep_<name>/: sweep.png (heat map or
//       line), and for an overlay the points' time responses in overlay.png
//     → p-p and pi-pi baselines: analyze → OUT/<stem>/analysis/: nyquist.png, bode.png,
//       the printed margins
//     → --render: the compare cases as lanes of OUT/<stem>/render/video.mp4 (no frames kept)
//   → report::Section (links relative to OUT), claims left empty for a checker to fill
#pragma once

#include <filesystem>
#include <string>
#include <vector>

#include "check/check.h"
#include "cli/compare_command.h"
#include "cli/report_sweeps.h"
#include "report/html_page.h"
#include "report/trace.h"
#include "scenario/scenario.h"

namespace sliderlab::cli {

struct ReportExperiment {
  std::filesystem::path file;  // the scenario file
  std::string stem;            // its file name without .ini: the folder and the anchor
  scenario::Scenario scenario;
  std::vector<ReportSweep> sweeps;
  check::PreparedCheck claims;  // its cases and claims, every name checked at load
};

// What the scenario file's leading comment says, as words: "Thesis section 4.1: ...".
struct ScenarioHead {
  std::string comment;  // the leading '#' lines joined by spaces
  std::string section;  // "4.1" after "section ", or ""
  std::string figures;  // every "Fig. 4.5" / "Figs. 4.1-4.4" in it, joined by ", "
};
ScenarioHead scenario_head(const std::string& file_text);

struct ReportRunOptions {
  bool render = false;
  bool quiet = false;      // the commands' warnings (unused keys) are not printed
  int video_width = 640;   // px
  int video_height = 360;  // px
};

// Runs the experiment's commands under out/<stem>/ and returns its section; measured gets
// the metrics of each case compare ran. Throws what the commands throw (bad input,
// failure, util::Interrupted).
report::Section report_experiment(const ReportExperiment& experiment,
                                  const std::filesystem::path& out, const ReportRunOptions& options,
                                  std::vector<ComparedCase>& measured);

// comparison.csv as a table with fewer columns and readable numbers
report::Table metrics_table(const std::string& comparison_csv);

}  // namespace sliderlab::cli
