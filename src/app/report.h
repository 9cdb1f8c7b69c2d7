// `report` as a typed call: every scenario of a folder as one self-contained HTML page.
//
//   DIR/*.ini (each loaded and checked first) + DIR/report_sweeps.cfg (app/report_sweeps.h)
//     → OutputFolder OUT (new, empty or marked; a failure or an interrupt leaves it as it
//       was) → per scenario, in natural order: report_experiment (app/report_sections.h)
//       under OUT/<stem>/ and its claims → OUT/index.html (report/html_page.h), every link
//       checked to exist → committed
//
// OUT defaults to out/report. Bad input (no folder, no scenario in it, a bad scenario or
// sweeps file): InputError or ScenarioError, nothing written.
#pragma once

#include <cstddef>
#include <filesystem>
#include <map>
#include <string>
#include <utility>
#include <vector>

#include "app/listener.h"
#include "app/report_sections.h"
#include "app/run.h"
#include "check/check.h"
#include "report/html_page.h"

namespace sliderlab::app {

struct ReportRequest {
  std::filesystem::path dir;  // a folder of scenario files
  std::filesystem::path out = "out/report";
  ReportRunOptions run = {};  // render, video size
};

struct ReportResult {
  std::filesystem::path page;  // OUT/index.html
  std::size_t experiments = 0;
};

// Throws InputError, ScenarioError, util::Interrupted, std::runtime_error.
ReportResult report(const ReportRequest& request, Listener& listener = silent());

// The experiment's [claim] sections as check/check.h evaluates them, one row each; none
// (the page says "no claims encoded") for a file without claims; and the points of each
// [sweep] a claim reads. run_case gives each case's metrics (default: measured again).
struct ExperimentClaims {
  std::vector<report::ClaimRow> rows;
  std::vector<check::SweepResult> sweeps;
};
ExperimentClaims experiment_claims(const ReportExperiment& experiment,
                                   const check::CaseRunner& run_case = {});

// Each sweep's points as the page shows them: a table (the grid's keys, then each metric
// the claims read; "-" where a metric has no value) and, under out/<stem>/claim_sweeps/,
// NAME.csv with the points and, where gnuplot is installed, NAME_METRIC.png: the metric
// against the axis (one axis) or its heat map (two axes). files gets the CSVs' links.
std::vector<report::ClaimSweep> claim_sweeps(const std::vector<check::SweepResult>& sweeps,
                                             const std::string& stem,
                                             const std::filesystem::path& out,
                                             std::vector<report::Link>& files);

// The metrics compare measured for the cases of the experiments reported so far, by
// scenario file and case; a case not among them (a built-in only a claim names, a case
// of an experiment not yet reported) is measured on its own.
class ComparedMetrics {
 public:
  void add(const std::filesystem::path& scenario_file, const std::vector<Run>& runs);
  report::Metrics operator()(const check::PreparedCase& c) const;
  std::size_t reused() const { return reused_; }
  std::size_t measured() const { return measured_; }

 private:
  std::map<std::pair<std::filesystem::path, std::string>, report::Metrics> by_case_;
  mutable std::size_t reused_ = 0, measured_ = 0;
};

}  // namespace sliderlab::app
