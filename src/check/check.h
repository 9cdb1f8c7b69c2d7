// A scenario's thesis claims, checked: its cases run, each claim evaluated on their metrics.
//
//   SCENARIO.ini → [cases (scenario/cases.h) loaded, claims (scenario/sections.h) compiled,
//     every name checked] → PreparedCheck (bad input stops here, nothing has run)
//     → [each case simulated: metrics only, or through a caller's runner that also writes]
//     → [each claim evaluated (claim.h)] → ScenarioCheck
//
// A claim expected not to hold is evaluated all the same, so a change that makes it hold
// is noticed as surely as one that breaks a claim that held. Nothing here prints: the
// check command and the HTML report present the result.
#pragma once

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

struct ClaimResult {
  std::string name, reference, text, expression;
  std::string reason;  // what is measured instead, for a claim expected not to hold
  bool expected_holds = true;
  bool observed_holds = false;
  std::optional<double> margin;  // claim.h: > 0 holds by, < 0 fails by; none for flags
  bool as_expected() const { return expected_holds == observed_holds; }
};

struct CaseResult {
  std::string name, meaning, figure;
  report::Metrics metrics;
};

struct ScenarioCheck {
  std::string path, name, description;
  std::vector<std::string> case_names;  // in the order they ran
  std::vector<CaseResult> cases;        // the same order
  std::vector<ClaimResult> claims;      // in file order
  bool as_expected() const;             // every claim's observed verdict is the expected one
};

// Runs one case: the default measures it only (no trace); a caller may write its folder.
using CaseRunner =
    std::function<report::Metrics(const std::string& case_name, const scenario::Scenario&)>;

struct CheckOptions {
  std::vector<std::string> command_line;  // --section.key=value for every case
  CaseRunner run_case;                    // empty: metrics only
};

// A scenario ready to run: every case loaded, every claim's names known.
struct PreparedCheck {
  std::filesystem::path path;
  std::vector<scenario::Case> cases;
  std::vector<scenario::Scenario> scenarios;  // one per case
  std::vector<scenario::ClaimSection> claims;
};

// The cases run: the file's own, else the built-in defaults and any built-in a claim
// names. Throws ScenarioError naming file, claim and name for an unknown case or metric.
PreparedCheck prepare_check(const std::filesystem::path& scenario_file,
                            const CheckOptions& options = {});
// Runs the cases in order (polling for interrupts) and evaluates the claims.
ScenarioCheck run_check(const PreparedCheck& prepared, const CheckOptions& options = {});

inline ScenarioCheck check_scenario(const std::filesystem::path& scenario_file,
                                    const CheckOptions& options = {}) {
  return run_check(prepare_check(scenario_file, options), options);
}

// The scenario files of a folder (*.ini, in natural order: 4_2 before 4_10), or the file.
std::vector<std::filesystem::path> scenario_files(const std::filesystem::path& file_or_folder);

}  // namespace sliderlab::check
