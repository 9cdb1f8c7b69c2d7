// One experiment of `sliderlab report`: a scenario's runs under OUT/<stem>/ and the page
// section describing them.
//
//   scenario file → its comment head (section, figure numbers, words)
//     → app::compare → OUT/<stem>/compare/: comparison.png (the cases overlaid), the
//       metrics table from the cases' metrics
//     → each sweep of report_sweeps.cfg: app::sweep → OUT/<stem>/sweep_<name>/: sweep.png
//       (heat map or line), and for an overlay the points' time responses in overlay.png
//     → p-p and pi-pi baselines: app::analyze → OUT/<stem>/analysis/: nyquist.png,
//       bode.png, the margins as text
//     → render: the compare cases as lanes of OUT/<stem>/render/video.mp4 (no frames kept)
//   → report::Section (links relative to OUT), claims left empty for a checker to fill
#pragma once

#include <filesystem>
#include <string>
#include <vector>

#include "app/listener.h"
#include "app/report_sweeps.h"
#include "app/run.h"
#include "check/check.h"
#include "report/html_page.h"
#include "scenario/scenario.h"

namespace sliderlab::app {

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
  int video_width = 640;   // px
  int video_height = 360;  // px
};

// Runs the experiment under out/<stem>/ and returns its section; compared gets the runs
// of each case compare ran. Warnings (unused keys, the renderer's) go to the listener,
// each once, when the experiment succeeds or fails, none when it is interrupted. Throws
// what the calls throw (bad input, failure, util::Interrupted).
report::Section report_experiment(const ReportExperiment& experiment,
                                  const std::filesystem::path& out, const ReportRunOptions& options,
                                  std::vector<Run>& compared, Listener& listener = silent());

// The cases' metrics as the page's table: the case, then the report's metrics (fewer
// columns than comparison.csv) at four significant digits, "-" for none.
report::Table metrics_table(const std::vector<Run>& runs);

}  // namespace sliderlab::app
