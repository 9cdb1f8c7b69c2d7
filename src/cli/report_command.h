// `sliderlab report DIR [--out OUT] [--render] [-q]`: every scenario of a folder as one
// self-contained HTML page.
//
//   DIR/*.ini (each loaded and checked first) + DIR/report_sweeps.cfg (report_sweeps.h)
//     → OutputFolder OUT (new, empty or marked; a failure or an interrupt leaves it as it
//       was) → per scenario, in natural order: report_experiment (report_sections.h) under
//       OUT/<stem>/ and its claims → OUT/index.html (report/html_page.h), every link
//       checked to exist → committed
//
// OUT defaults to out/report. Bad input (no folder, no scenario in it, a bad scenario or
// sweeps file, a bad option): one line, exit 2, nothing written.
#pragma once

#include <string>
#include <vector>

#include "report/html_page.h"

namespace sliderlab::cli {

struct ReportExperiment;

// args are the words after "report"; returns 0. Throws on bad input and on failure, for
// the guarded entry.
int report_main(const std::vector<std::string>& args);

// The experiment's [claim] sections as check/check.h evaluates them, one row each; none
// (the page says "no claims encoded") for a file without claims.
std::vector<report::ClaimRow> experiment_claims(const ReportExperiment& experiment);

// "4_2_pp.ini" before "4_10_fixed.ini": runs of digits compare as numbers.
bool natural_less(const std::string& a, const std::string& b);

}  // namespace sliderlab::cli
