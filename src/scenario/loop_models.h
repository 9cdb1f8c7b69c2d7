// A scenario's feedback loops as the linear models `sliderlab analyze` studies.
//
//   smith      L_v = C_v P (3.24), L_p = C_p T_v / s
//   p-p/pi-pi  L_v = scale C_v P, L_p = C_p T_v / s, and the cascade broken at the force
//   with P the rigid body e^{-Td s}/(M s) the designs assume, or on a two-mass rig also
//   the compliant plant the controllers really drive
#pragma once

#include <optional>

#include "control/loop_model.h"
#include "scenario/scenario.h"

namespace sliderlab::scenario {

struct ScenarioLoops {
  control::LoopModel velocity;
  std::optional<control::LoopModel> position;  // position mode
  std::optional<control::LoopModel> actuator;  // baselines in position mode: broken at u
};

// Throws ScenarioError for a controller without a feedback loop (open_loop).
ScenarioLoops loop_models(const Scenario& scenario);

// On a two-mass rig, the same controllers around the plant they really drive: the motor
// and load coupled by the spring-damper, the velocity read on the encoder's side
// (control::set_two_mass_compliance); nullopt on a one-mass rig.
std::optional<ScenarioLoops> two_mass_loop_models(const Scenario& scenario);

// The baselines' C(s): P, or (P s + I)/s for pi-pi.
control::TransferFunction baseline_controller(const Scenario& scenario, const LoopSpec& loop);
// The velocity baseline's force scale: the model mass on the mass-normalised plant, else 1.
double baseline_force_scale(const Scenario& scenario);

}  // namespace sliderlab::scenario
