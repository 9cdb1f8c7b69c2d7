// `sliderlab analyze`: linear stability analysis of a scenario's loops, with their exact delays.
//
//   sliderlab analyze SCENARIO [--out DIR] [--no-plot] [--json] [--section.key=value ...]
//
// For each loop (velocity; position in position mode): gain margin and the phase-crossover
// frequency, phase margin and the gain-crossover frequency, delay margin, the number of
// unstable closed-loop roots, the rightmost roots, the Nyquist cross-check and the verdict.
// For the p-p and pi-pi baselines also the critical gain of each loop (the factor on its
// gains, the other loop fixed, where stability is lost), confirmed at 0.99x and 1.01x.
// Friction and the friction observer are not part of the linear model.
//
// Writes DIR/nyquist_<loop>.csv (omega,re,im; omega in rad/s), DIR/bode_<loop>.csv and
// DIR/margins.csv (analyze_bode.h), DIR/analysis.json and, with gnuplot on PATH and without
// --no-plot, DIR/nyquist.png and DIR/bode.png; DIR defaults to
// out/<scenario name>-analysis. Every file is written atomically, and only after the whole
// analysis succeeded. Bad input: one line on stderr naming the file or key, exit 2.
#pragma once

#include <string>
#include <vector>

namespace sliderlab::cli {

// args are the words after "analyze"; returns the process exit code.
int analyze_main(const std::vector<std::string>& args);

}  // namespace sliderlab::cli
