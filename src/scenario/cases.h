// Compare cases: named variations of one scenario, each a few keys set over it.
//
//   scenario file + command line + case keys (winning over the file) → the case's Scenario
//
// A case is domain data, not a command-line choice: `sliderlab compare` runs them side by
// side, a compare folder holds one subfolder per case name, and the order below is the
// order of the thesis' comparisons (no friction, then friction uncompensated, then the
// observer), which is also the order to stack them in.
#pragma once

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
};

// Every known case, in comparison order.
const std::vector<Case>& known_cases();

// The cases `compare` runs when none are named: the thesis' triple of Figs. 4.1 and 4.2.
const std::vector<std::string>& default_case_names();

// The case of that name, or nullptr.
const Case* find_case(std::string_view name);

// base with the case's keys as overrides (they win over the file) and "case 'NAME'" as
// their source in error messages; a command-line key the case sets to another value is
// an error naming both (load.h), never silently overridden.
LoadOptions with_case(LoadOptions base, const Case& c);

}  // namespace sliderlab::scenario
