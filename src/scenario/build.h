// From a validated scenario to the parts of a run: the loop designs, the rig's friction
// model, and the whole fixed-step loop (sim::SimulationSetup).
// See also: load.h (which yields the scenario), validate.h (which checks the designs).
#pragma once

#include <memory>
#include <string>
#include <vector>

#include "control/design.h"
#include "friction/friction_model.h"
#include "scenario/sources.h"
#include "scenario/spec.h"
#include "sim/simulation.h"

namespace sliderlab::scenario {

// The designed loops of a Smith scenario: "velocity", then "position" in position mode,
// the position loop designed against the plant its spec names. Throws ScenarioError
// naming the key of a design that cannot be made.
// A scenario's designed_loops are returned as they are while its loops' specs equal theirs.
struct DesignedLoop {
  LoopRole loop = LoopRole::velocity;
  control::LoopDesignSpec spec;
  bool through_velocity_loop = false;  // a position loop designed on the closed velocity loop
  control::LoopDesign design;
};
std::vector<DesignedLoop> design_loops(const Scenario& scenario);
// the same, blaming the sources that set the keys
std::vector<DesignedLoop> design_loops(const Scenario& scenario, const Sources& sources);

// The rig's friction model of a validated scenario, with its parameters in newtons.
std::unique_ptr<friction::FrictionModel> make_friction_model(const Scenario& scenario,
                                                             friction::ZeroSpeedMode mode);

// Builds the loop from a validated scenario.
sim::SimulationSetup build_simulation(const Scenario& scenario);

// The trace's optional column groups the scenario's servo parts add (none by default).
sim::TraceExtras trace_extras(const Scenario& scenario);

}  // namespace sliderlab::scenario
