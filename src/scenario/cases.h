// Compare cases: named variations of one scenario, each a few keys set over it.
//
//   scenario file + command line + case keys (winning over the file) → the case's Scenario
//
// A case is domain data, not a command-line choice: a scenario file lists its own
// (`[case NAME]` sections, sections.h) and `sliderlab compare` and `check` run them side
// by side in file order; a file that lists none has the five built-in cases below, the
// first three by default. A compare folder holds one subfolder per case name, and the
// built-in order is the order of the thesis' comparisons (no friction, then friction
// uncompensated, then the observer), which is also the order to stack them in.
#pragma once

#include <filesystem>
#include <string>
#include <string_view>
#include <utility>
#include <vector>

#include "scenario/scenario.h"

namespace sliderlab::scenario {

struct Case {
  std::string name;     // also the name of the case's output folder
  std::string meaning;  // one line, as `compare --help` shows it
  std::vector<std::pair<std::string, std::string>> keys;  // scenario key, value
  std::string figure{};  // the thesis figure it reproduces ("" for the built-in cases)
  std::string file{};    // the scenario file defining it ("" for the built-in cases)
};

// Every known case, in comparison order.
const std::vector<Case>& known_cases();

// The cases `compare` runs when none are named: the thesis' triple of Figs. 4.1 and 4.2.
const std::vector<std::string>& default_case_names();

// The case of that name, or nullptr.
const Case* find_case(std::string_view name);

// The cases a scenario file offers and the ones run when none are named.
struct CaseSet {
  std::vector<Case> cases;            // the file's cases in file order, else known_cases()
  std::vector<std::string> defaults;  // every file case, else default_case_names()
  bool from_file = false;
  const Case* find(std::string_view name) const;
  std::string names() const;  // "a, b, c": every case on offer
};

// The file's `[case NAME]` sections, or the built-in cases. Throws ScenarioError.
CaseSet cases_of(const std::filesystem::path& scenario_file);
CaseSet cases_of_text(const std::string& text, const std::string& source);

// base with the case's keys as overrides (they win over the file) and "case 'NAME'" as
// their source in error messages; a command-line key the case sets to another value is
// an error naming both (load.h), never silently overridden.
LoadOptions with_case(LoadOptions base, const Case& c);

}  // namespace sliderlab::scenario
