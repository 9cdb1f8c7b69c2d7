// Loading a scenario: its sources parsed (Boost.Program_options), merged by precedence,
// bound to a Scenario through the key table (keys.h), then validated (validate.h).
//
// Sources, highest precedence first: overrides (e.g. a compare case), the command line
// (--section.key=value), the scenario file, the rig file it names ([scenario] rig, a path
// relative to the scenario file), and the defaults (spec.h). A rig's parameters for its
// own friction model are dropped when a stronger source switches the model.
//
// An override never silently beats the command line: a key both give with different
// values is an error naming both. Every key some source gave is kept with its source in
// Scenario::given, so the keys a run leaves unused can be named (unused.h).
#pragma once

#include <filesystem>
#include <string>
#include <utility>
#include <vector>

#include "scenario/spec.h"

namespace sliderlab::scenario {

struct LoadOptions {
  std::vector<std::string> command_line;  // "--section.key=value" or "--section.key value"
  std::vector<std::pair<std::string, std::string>> overrides;  // key, value; win over all
  std::string overrides_source = "override";
  std::string overrides_hint = "drop one of them";  // how to resolve a clash with the command line
};

// Parses and validates; throws ScenarioError.
Scenario load(const std::filesystem::path& file, const LoadOptions& options = {});
// The text of a scenario file: a regular file of at most 4 MiB. Throws ScenarioError.
std::string read_scenario_text(const std::filesystem::path& file);

// "unknown key 'KEY'" with a near spelling or keys whose meaning names its words.
std::string unknown_key_message(std::string key);

// The same from INI text (scenario only, no rig file unless it names one).
Scenario load_text(const std::string& ini, const std::string& source_name,
                   const LoadOptions& options = {});

}  // namespace sliderlab::scenario
