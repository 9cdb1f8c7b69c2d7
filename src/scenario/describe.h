// What a scenario's run actually is, in one line: the controller and what it tracks, the
// friction model with its zero-speed behaviour only where a static law has one, and the
// observer (type and function) or its absence. The run summary leads with it, so it
// names what ran, not what a key was set to.
#pragma once

#include <string>

#include "scenario/spec.h"

namespace sliderlab::scenario {

// e.g. "Smith-predictor position control, lugre friction (dynamic), observer on (adaptive,
// power g(v) = k |v|^mu)"
std::string describe_run(const Scenario& s);

}  // namespace sliderlab::scenario
