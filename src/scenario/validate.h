// Checking a loaded scenario: ranges, whole tick counts, friction coefficients over the
// run, designs that can be made. Every error is a ScenarioError naming the key and the
// source that set it. See also: load.h (which calls it), build.h (the designs it checks).
#pragma once

#include <vector>

#include "scenario/build.h"
#include "scenario/sources.h"
#include "scenario/spec.h"

namespace sliderlab::scenario {

// returns the loop designs it checked (none for the baselines), for Scenario::designed_loops
std::vector<DesignedLoop> validate(const Scenario& scenario, const Sources& sources);

}  // namespace sliderlab::scenario
