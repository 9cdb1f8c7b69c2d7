// A scenario's thesis claims, checked: its cases run, each claim evaluated on their metrics.
//
//   SCENARIO.ini → [cases (scenario/cases.h) loaded, --cases picked, claims
//     (scenario/sections.h) compiled, every name checked; the imported files' cases and
//     the sweeps' points the claims name loaded] → PreparedCheck (bad input stops here,
//     nothing has run)
//     → [each case simulated: metrics only, or through a caller's runner that also writes
//       or already has them; each sweep point measured] → [each claim evaluated (claim.h)]
//     → ScenarioCheck
//
// A claim expected not to hold is evaluated all the same, so a change that makes it hold
// is noticed as surely as one that breaks a claim that held. With --cases a claim that
// names a case left out is not evaluated (counted as skipped). Nothing here prints: the
// check command and the HTML report present the result.
#pragma once

#include <cstddef>
#include <filesystem>
#include <functional>
#include <optional>
#include <string>
#include <vector>

#include "report/metrics.h"
#include "scenario/cases.h"
#include "scenario/scenario.h"
#include "scenario/sections.h"

namespace sliderlab::check {

// At most this many points per [sweep] section, so a check's time stays predictable.
inline constexpr std::size_t kMaxCheckSweepPoints = 64;

struct ClaimResult {
  std::string name, reference, text, expression;
  std::string reason;  // what is measured instead, for a claim expected not to hold
  bool expected_holds = true;
  bool observed_holds = false;
  std::optional<double> margin;  // claim.h: > 0 holds by, < 0 fails by; none for flags
  bool as_expected() const { return expected_holds == observed_holds; }
};

struct CaseResult {
  std::string name, meaning, figure;  // name: CASE, or IMPORT.CASE for an imported one
  report::Metrics metrics;
};

struct SweepResult {
  std::string name, meaning, figure;
  std::vector<std::string> keys;                 // the grid's keys
  std::vector<std::size_t> axis_lengths;         // values per key; the first axis slowest
  std::vector<std::vector<std::string>> values;  // each point's key values
  std::vector<report::Metrics> metrics;          // each point's
  std::vector<std::string> metrics_read;         // those the claims read, in first use
};

struct ScenarioCheck {
  std::string path, name, description;
  std::vector<std::string> case_names;  // in the order they ran
  std::vector<CaseResult> cases;        // the same order
  std::vector<SweepResult> sweeps;      // those the claims name, in file order
  std::vector<ClaimResult> claims;      // in file order
  std::size_t skipped_claims = 0;       // naming a case --cases left out
  bool as_expected() const;             // every claim's observed verdict is the expected one
};

// One case to run: its name in claims, the case (c.file: the file defining it) and its
// scenario, loaded.
struct PreparedCase {
  std::string label;  // CASE, or IMPORT.CASE
  scenario::Case c;
  scenario::Scenario scenario;
  std::filesystem::path file;  // the scenario file it is loaded from
};

// Runs one case: the default measures it only (no trace); a caller may write its folder,
// or hand back metrics it has already.
using CaseRunner = std::function<report::Metrics(const PreparedCase&)>;

struct CheckOptions {
  std::vector<std::string> command_line;  // --section.key=value for every case and point
  std::vector<std::string> cases;         // --cases: the file's cases to run; empty: all
  CaseRunner run_case;                    // empty: metrics only
  std::function<void()> point_done;       // after each sweep point, e.g. progress
};

struct PreparedSweep {
  scenario::SweepSection section;
  std::vector<std::string> keys;
  std::vector<std::size_t> axis_lengths;
  std::vector<std::vector<std::string>> values;  // each point's key values
  std::vector<scenario::Scenario> points;
  std::vector<std::string> metrics_read;  // SWEEP.METRIC.STAT's METRICs, in first use
};

// A scenario ready to run: every case loaded, every claim's names known.
struct PreparedCheck {
  std::filesystem::path path;
  std::vector<PreparedCase> cases;  // the file's, then the imported ones its claims name
  std::vector<PreparedSweep> sweeps;
  std::vector<scenario::ClaimSection> claims;  // those to evaluate
  std::size_t skipped_claims = 0;
};

// The cases run: the file's own (or those --cases picks), else the built-in defaults and
// any built-in a claim names, then each imported case a claim names. Throws ScenarioError
// naming file, section and key for an unknown case, import, sweep, metric or statistic, an
// import whose file cannot be loaded, a bad grid.
PreparedCheck prepare_check(const std::filesystem::path& scenario_file,
                            const CheckOptions& options = {});
// Runs the cases and sweep points in order (polling for interrupts) and evaluates the claims.
ScenarioCheck run_check(const PreparedCheck& prepared, const CheckOptions& options = {});

inline ScenarioCheck check_scenario(const std::filesystem::path& scenario_file,
                                    const CheckOptions& options = {}) {
  return run_check(prepare_check(scenario_file, options), options);
}

// The scenario files of a folder (*.ini, in natural order: 4_2 before 4_10), or the file.
std::vector<std::filesystem::path> scenario_files(const std::filesystem::path& file_or_folder);

}  // namespace sliderlab::check
