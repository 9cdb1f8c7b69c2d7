// `check` as a typed call: each scenario's cases run and its [claim NAME] sections
// evaluated on their metrics (check/ does the claims; this runs the cases).
//
//   files or folders (a folder stands for its *.ini) → every scenario prepared (bad input
//     stops here, nothing run) → each case measured, or run into KEEP/<scenario>/<case>/
//     → the verdicts → JSON (json given), written atomically
#pragma once

#include <filesystem>
#include <optional>
#include <string>
#include <vector>

#include "app/listener.h"
#include "check/check.h"

namespace sliderlab::app {

struct CheckRequest {
  std::vector<std::string> inputs;     // SCENARIO.ini files or folders of them
  std::vector<std::string> keys = {};  // "--section.key=value", for every case and point
  std::optional<std::vector<std::string>> cases = {};  // run only these; claims on others skip
  std::optional<std::filesystem::path> keep = {};      // each case's run folder kept under it
  std::optional<std::filesystem::path> json = {};      // the verdicts as JSON
};

struct CheckResult {
  std::vector<check::ScenarioCheck> checks;
  std::vector<std::string> unexpected;  // "scenario/claim" of each verdict not as expected
};

// Throws InputError, ScenarioError, util::Interrupted.
CheckResult check(const CheckRequest& request, Listener& listener = silent());

}  // namespace sliderlab::app
