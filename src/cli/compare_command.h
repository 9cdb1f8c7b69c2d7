// `sliderlab compare SCENARIO.ini [--cases A,B,...] [options] [--section.key=value ...]`:
// the scenario once per compare case (scenario/cases.h), side by side (app/runs.h).
//
// Writes OUT/<case>/ as `run` does for each case, OUT/comparison.csv, OUT/comparison.md
// and OUT/comparison.png, and with --render one lane per case in OUT/render. OUT defaults
// to out/<scenario.name>-compare; the cases default to the file's own `[case NAME]`
// sections in file order, else to no_friction, uncompensated, compensated.
#pragma once

#include <string>
#include <vector>

namespace sliderlab::cli {

// args are the words after "compare"; returns 0, or 3 when a case diverged. Throws on bad
// input and on failure, for the guarded entry to report.
int compare_main(const std::vector<std::string>& args);

}  // namespace sliderlab::cli
