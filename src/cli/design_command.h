// `sliderlab design`: prints the Smith-predictor internal controllers of the design engine.
//
//   sliderlab design --objective TEXT --K X --delay X [--alpha4 X] [--alpha5 X] [--wd X]
//                    [--loop velocity|position] [--json]
//
// For each loop: C0(s), the structure of C_v or C_p, T(s) = T0(s) e^{-Td s}, the poles of
// T0 and the residual of every interpolation condition. --json prints one object per loop,
// coefficients highest power first.
#pragma once

#include <ostream>
#include <string>
#include <utility>
#include <vector>

#include "control/design.h"

namespace sliderlab::cli {

// args are the words after "design"; returns the process exit code (2 on a usage error,
// reported as one line on stderr naming the option).
int design_main(const std::vector<std::string>& args);

// Designs and prints each (loop name, spec); the name is "velocity" or "position".
// Throws std::invalid_argument from the design engine.
void print_designs(std::ostream& out,
                   const std::vector<std::pair<std::string, control::LoopDesignSpec>>& loops,
                   bool json);

}  // namespace sliderlab::cli
