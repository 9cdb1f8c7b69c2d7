// Checking a loaded scenario: ranges, whole tick counts, friction coefficients over the
// run, designs that can be made. Every error is a ScenarioError naming the key and the
// source that set it. See also: load.h (which calls it), build.h (the designs it checks).
#pragma once

#include "scenario/sources.h"
#include "scenario/spec.h"

namespace sliderlab::scenario {

void validate(const Scenario& scenario, const Sources& sources);

}  // namespace sliderlab::scenario
