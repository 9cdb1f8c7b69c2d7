// A scenario's feedback loops as the linear models `sliderlab analyze` studies.
//
//   smith      L_v = C_v P (3.24), L_p = C_p T_v / s
//   p-p/pi-pi  L_v = scale C_v P, L_p = C_p T_v / s, and the cascade broken at the force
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

// The baselines' C(s): P, or (P s + I)/s for pi-pi.
control::TransferFunction baseline_controller(const Scenario& scenario, const LoopSpec& loop);
// The velocity baseline's force scale: the model mass on the mass-normalised plant, else 1.
double baseline_force_scale(const Scenario& scenario);

}  // namespace sliderlab::scenario
