#include "scenario/describe.h"

#include "control/observer_function.h"
#include "friction/registry.h"
#include "util/decimal.h"

namespace sliderlab::scenario {

namespace {

std::string controller(const Scenario& s) {
  const std::string mode = s.position_mode() ? "position control" : "velocity control";
  switch (s.controller_type) {
    case ControllerType::smith:
      return "Smith-predictor " + mode;
    case ControllerType::p_p:
    case ControllerType::pi_pi:
      return std::string(util::enum_name(s.controller_type)) + " " + mode;
    case ControllerType::open_loop:
      return "open-loop drive (" + std::string(util::enum_name(s.drive.signal)) + ")";
  }
  return "";
}

std::string friction(const Scenario& s) {
  const friction::ModelInfo& model = *friction::find_model(s.friction_model);
  if (model.parameters.empty()) return "no friction (" + s.friction_model + ")";
  const std::string behaviour =
      model.static_law ? std::string(util::enum_name(s.zero_speed)) + " at v = 0" : "dynamic";
  return s.friction_model + " friction (" + behaviour + ")";
}

std::string observer(const Scenario& s) {
  if (!s.observer_enabled) return "observer off";
  std::string what;
  if (s.observer_type == ObserverType::fixed) {
    what = "fixed compensation, the rig's law";
    if (s.fixed_error != 0)
      what += " " + std::string(s.fixed_error > 0 ? "+" : "") +
              util::shortest_decimal(100 * s.fixed_error) + " %";
  } else {
    what = "adaptive, " + s.observer_function +
           " g(v) = " + control::find_observer_function(s.observer_function)->formula;
    if (s.observer_input == sim::ObserverInput::undelayed) what += ", integrating u(t)";
  }
  if (s.compensation == sim::CompensationPlacement::actuator) what += ", F_hat at the actuator";
  return "observer on (" + what + ")";
}

// the spring and the load body, when there are any
std::string compliance(const Scenario& s) {
  std::string what;
  if (s.two_mass_rig()) {
    const sim::TwoMassSpec& t = s.two_mass;
    const friction::ModelInfo& model = *friction::find_model(s.load_friction_model);
    what += ", two-mass rig (load " + util::shortest_decimal(t.load_mass) + " kg at " +
            util::shortest_decimal(t.stiffness) + " N/m, encoder on the " +
            std::string(util::enum_name(t.encoder)) + ", load friction " +
            (model.parameters.empty() ? std::string("none") : s.load_friction_model) + ")";
  }
  if (s.spring.active())
    what += ", spring " + util::shortest_decimal(s.spring.stiffness) + " N/m, " +
            util::shortest_decimal(s.spring.damping) + " N s/m to a " +
            std::string(util::enum_name(s.anchor.shape)) + " anchor";
  return what;
}

}  // namespace

std::string describe_run(const Scenario& s) {
  return controller(s) + ", " + friction(s) + compliance(s) + ", " + observer(s);
}

}  // namespace sliderlab::scenario
