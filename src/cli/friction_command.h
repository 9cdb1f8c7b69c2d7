// `sliderlab friction RIG.ini`: the rig's friction curves, the way a rig is identified.
//
// Writes OUT/curve.csv (v,F: the steady-state friction at each constant speed, Fig. 2.1),
// for dynamic models OUT/hysteresis.csv (x,F: the pre-sliding loop), and OUT/friction.png.
#pragma once

#include <string>
#include <vector>

namespace sliderlab::cli {

int friction_main(const std::vector<std::string>& args);

}  // namespace sliderlab::cli
