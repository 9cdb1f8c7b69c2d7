#include "scenario/loop_models.h"

#include "control/feedback_loop.h"

namespace sliderlab::scenario {

control::TransferFunction baseline_controller(const Scenario& s, const LoopSpec& loop) {
  return control::FeedbackLoop::pi(loop.P,
                                   s.controller_type == ControllerType::pi_pi ? loop.I : 0.0);
}

double baseline_force_scale(const Scenario& s) {
  return s.velocity_loop.mass_normalised ? s.controller_mass() : 1.0;
}

namespace {

ScenarioLoops loops_on(const Scenario& s, const control::PlantModel& plant) {
  const bool position = s.position_mode();
  if (s.controller_type == ControllerType::smith) {
    const auto designed = design_loops(s);
    const control::LoopDesign& v = designed.front().design;
    ScenarioLoops loops{control::smith_velocity_loop(v.C0, plant), {}, {}};
    if (position)
      loops.position = control::smith_position_loop(designed.back().design.C0, v.C0, v.T0, plant);
    return loops;
  }
  if (s.controller_type == ControllerType::open_loop)
    throw ScenarioError(s.file.empty() ? std::string("scenario") : s.file.string(),
                        "controller.type",
                        "'open_loop' has no feedback loop to analyse (smith, p-p or pi-pi)");
  const control::TransferFunction cv = baseline_controller(s, s.velocity_loop);
  const double scale = baseline_force_scale(s);
  ScenarioLoops loops{control::classical_velocity_loop(cv, scale, plant), {}, {}};
  if (position) {
    const control::TransferFunction cp = baseline_controller(s, s.position_loop);
    loops.position = control::classical_position_loop(cp, cv, scale, plant);
    loops.actuator = control::classical_actuator_loop(cp, cv, scale, plant);
  }
  return loops;
}

control::PlantModel rigid_plant(const Scenario& s) {
  return {s.rigid_mass(), s.delay, s.controller_mass(), s.controller_delay()};
}

}  // namespace

ScenarioLoops loop_models(const Scenario& s) {
  // a two-mass rig is modelled as its rigid body (app/two_mass_note.h says what that leaves out)
  return loops_on(s, rigid_plant(s));
}

std::optional<ScenarioLoops> two_mass_loop_models(const Scenario& s) {
  if (!s.two_mass_rig()) return std::nullopt;
  control::PlantModel plant = rigid_plant(s);
  control::set_two_mass_compliance(plant, s.mass, s.two_mass.load_mass, s.two_mass.stiffness,
                                   s.two_mass.damping,
                                   s.two_mass.encoder == sim::EncoderSide::load);
  return loops_on(s, plant);
}

}  // namespace sliderlab::scenario
