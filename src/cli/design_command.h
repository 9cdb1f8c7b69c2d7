// `sliderlab design`: prints the controllers a run uses, or one Smith design from flags.
//
//   sliderlab design SCENARIO [--json] [--discrete] [--section.key=value ...]
//   sliderlab design --objective TEXT --K X --delay X [--alpha4 X] [--alpha5 X] [--wd X]
//                    [--loop velocity|position] [--json]
//
// With a scenario: exactly the controllers its run builds. For smith, each loop's design as
// scenario::design_loops makes it (so position_loop.plant = velocity_loop prints the
// true-plant design): C0(s), the structure of C_v or C_p, T(s) = T0(s) e^{-Td s}, the poles
// of T0 and the residual of every interpolation condition. For p-p and pi-pi, each loop's
// C(s) = P or (P s + I)/s with its force scale and the closed loop on the rig without the
// delay, with its poles. For open_loop there is no controller (and no JSON object).
// --json prints one object per loop, coefficients highest power first.
//
// Bad input: one line on stderr naming the flag or the scenario key, exit 2.
#pragma once

#include <string>
#include <vector>

namespace sliderlab::cli {

// args are the words after "design"; returns the process exit code (cli/exit_codes.h).
int design_main(const std::vector<std::string>& args);

}  // namespace sliderlab::cli
