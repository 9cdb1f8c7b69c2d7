// `analyze` as typed calls: linear stability analysis of a scenario's loops, with their
// exact delays (no friction, no observer).
//
//   Scenario → each loop's model (velocity; position in position mode) → margins, the
//     closed-loop roots, the Nyquist cross-check, the verdict; for the p-p and pi-pi
//     baselines the critical gain of each loop; on a two-mass rig the same controllers
//     around the compliant plant → Analysis
//   → write_analysis: DIR/nyquist_<loop>.csv, bode_<loop>.csv, margins.csv (app/
//     analyze_bode.h), analysis.json and, with plot, nyquist.png and bode.png
#pragma once

#include <filesystem>
#include <optional>
#include <string>
#include <vector>

#include "app/analyze_bode.h"
#include "app/two_mass_note.h"
#include "control/stability_verdict.h"
#include "scenario/scenario.h"

namespace sliderlab::app {

// A loop analysed, with what its gain means for the critical-gain search.
struct LoopReport {
  control::LoopAnalysis analysis;
  // classical baselines: the loop whose gain margin is the factor on this loop's gains
  std::optional<control::LoopModel> gain_loop;
  std::vector<std::string> gain_names;  // e.g. {"Pv"} or {"Pv", "Iv"}, one per gain
  std::vector<double> gains;
  std::optional<control::CriticalGain> critical;    // of gain_loop
  std::optional<LoopAtCompliance> compliance = {};  // a two-mass rig's coupling (rigid model)
};

struct Analysis {
  scenario::Scenario scenario;
  std::vector<LoopReport> loops;           // inner to outer
  std::vector<LoopReport> two_mass_loops;  // the same loops around the compliant plant
  std::vector<BodeLoop> bode;              // one per loop
};

// Throws InputError (a frequency grid over its limit) or std::runtime_error naming the
// scenario file when the analysis fails.
Analysis analyze(const scenario::Scenario& scenario);

// The text `sliderlab analyze` prints, and one JSON object per loop.
std::string analysis_text(const Analysis& analysis);
std::string analysis_json_lines(const Analysis& analysis);

// Writes the files into dir (which exists); throws std::runtime_error naming dir.
void write_analysis(const Analysis& analysis, const std::filesystem::path& dir, bool plot);

}  // namespace sliderlab::app
