// `sliderlab run SCENARIO.ini [options] [--section.key=value ...]`: one scenario, headless.
//
// Writes OUT/trace.csv, OUT/metrics.json, OUT/scenario.ini (every key as used) and
// OUT/plot.png, prints a summary, and with --render the frames and mp4 in OUT/render.
// OUT defaults to out/<scenario.name>.
#pragma once

#include <string>
#include <vector>

namespace sliderlab::cli {

// args are the words after "run"; returns 0, or 3 when the run diverged. Throws on bad
// input (UsageError, ScenarioError) and on failure, for the guarded entry to report.
int run_main(const std::vector<std::string>& args);

}  // namespace sliderlab::cli
