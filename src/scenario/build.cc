#include "scenario/build.h"

#include <cmath>

#include "control/feedback_loop.h"
#include "control/fixed_compensation.h"
#include "control/friction_observer.h"
#include "control/observer_function.h"
#include "control/smith_position.h"
#include "control/smith_velocity.h"
#include "friction/registry.h"
#include "scenario/keys.h"
#include "scenario/loop_models.h"
#include "util/decimal.h"
#include "util/field_error.h"

namespace sliderlab::scenario {

namespace {

control::LoopDesignSpec loop_spec(const LoopSpec& loop, double delay) {
  control::LoopDesignSpec spec;
  spec.K = loop.K;
  spec.delay = delay;
  spec.objective = control::DesignObjective::parse(loop.objective, loop.wd);
  if (loop.alpha4) spec.q_denominator.push_back(*loop.alpha4);
  if (loop.alpha5) spec.q_denominator.push_back(*loop.alpha5);
  return spec;
}

int ticks_of(double seconds, double dt) {
  return static_cast<int>(std::lround(seconds / dt));
}

std::unique_ptr<control::ForceController> make_controller(const Scenario& s) {
  if (s.controller_type == ControllerType::open_loop)
    return std::make_unique<sim::OpenLoopDrive>(s.drive);
  // the loops run at the controller's sample: designs discretised there
  const double ts = s.controller_sample_time();
  const int model_ticks = ticks_of(s.controller_delay(), ts);
  std::unique_ptr<control::LoopController> position, velocity;
  switch (s.controller_type) {
    case ControllerType::smith: {
      const std::vector<DesignedLoop> loops = design_loops(s);
      const control::LoopDesign& v = loops.front().design;
      velocity = std::make_unique<control::SmithVelocityController>(v.C0, s.controller_mass(),
                                                                    model_ticks, ts);
      if (s.position_mode())
        position = std::make_unique<control::SmithPositionController>(loops.back().design.C0, v.T0,
                                                                      model_ticks, ts);
      break;
    }
    case ControllerType::p_p:
    case ControllerType::pi_pi:
      velocity = std::make_unique<control::FeedbackLoop>(baseline_controller(s, s.velocity_loop),
                                                         baseline_force_scale(s), ts);
      if (s.position_mode())
        position = std::make_unique<control::FeedbackLoop>(baseline_controller(s, s.position_loop),
                                                           1.0, ts);
      break;
    case ControllerType::open_loop:
      break;
  }
  return std::make_unique<control::Cascade>(std::move(position), std::move(velocity));
}

std::unique_ptr<control::FrictionEstimator> make_observer(const Scenario& s) {
  if (!s.observer_enabled) return nullptr;
  switch (s.observer_type) {
    case ObserverType::adaptive: {
      const control::ObserverFunctionParameters parameters{s.observer_k, s.observer_mu,
                                                           s.observer_n};
      return std::make_unique<control::FrictionObserver>(
          control::find_observer_function(s.observer_function)->make(parameters),
          s.controller_mass(), s.controller_sample_time(), s.observer_initial_estimate,
          s.observer_velocity_deadband);
    }
    case ObserverType::fixed: {
      // the identified law is the rig's own, built a second time (it holds no state)
      return std::make_unique<control::FixedCompensation>(
          make_friction_model(s, friction::ZeroSpeedMode::naive), s.fixed_error,
          s.controller_sample_time());
    }
  }
  return nullptr;
}

}  // namespace

namespace {

bool same_request(const DesignedLoop& a, const DesignedLoop& b) {
  return a.loop == b.loop && a.through_velocity_loop == b.through_velocity_loop && a.spec == b.spec;
}

}  // namespace

std::vector<DesignedLoop> design_loops(const Scenario& s, const Sources& sources) {
  std::vector<DesignedLoop> loops;
  // the loops before this one were taken from s.designed_loops (a position loop on the
  // closed velocity loop depends on the velocity loop's design)
  bool reusing = s.designed_loops != nullptr;
  const auto add = [&](LoopRole loop, const LoopSpec& spec) {
    const std::string section = std::string(util::enum_name(loop)) + "_loop";
    try {
      DesignedLoop designed{loop,
                            loop_spec(spec, s.controller_delay()),
                            loop == LoopRole::position && spec.plant == LoopPlant::velocity_loop,
                            {}};
      const std::size_t index = loops.size();
      reusing = reusing && index < s.designed_loops->size() &&
                same_request((*s.designed_loops)[index], designed);
      if (reusing)
        designed.design = (*s.designed_loops)[index].design;
      else
        designed.design =
            designed.through_velocity_loop
                ? control::design_position_loop_true_plant(designed.spec, loops.front().design.T0)
                : control::design_loop(designed.spec);
      loops.push_back(std::move(designed));
    } catch (const util::FieldError& e) {
      sources.fail(section + "." + e.field(), e.what());
    } catch (const std::invalid_argument& e) {
      sources.fail(section + ".objective", e.what());
    }
  };
  add(LoopRole::velocity, s.velocity_loop);
  if (s.position_mode()) add(LoopRole::position, s.position_loop);
  return loops;
}

std::vector<DesignedLoop> design_loops(const Scenario& scenario) {
  return design_loops(scenario, Sources());
}

namespace {

std::unique_ptr<friction::FrictionModel> make_section_model(const Scenario& s,
                                                            const FrictionSection& section,
                                                            friction::ZeroSpeedMode mode) {
  const friction::ModelInfo& model = *friction::find_model(s.*section.model);
  // coefficient form: force-like parameters are per newton of normal load N = M g
  const double normal_load =
      s.friction_given_as == FrictionGivenAs::coefficient ? section.mass(s) * s.gravity : 1.0;
  const auto& parameters = s.*section.parameters;
  friction::ParameterValues values;
  for (const friction::ParameterSpec& spec : model.parameters) {
    const auto given = parameters.find(spec.key);
    const std::string text =
        given != parameters.end() ? given->second : util::shortest_decimal(spec.default_value);
    const bool force_like = spec.unit.find('N') != std::string::npos;
    if (normal_load == 1.0 || !force_like) {
      values.set(spec.key, friction::Coefficient::parse(text));
      continue;
    }
    const friction::Coefficient c = friction::Coefficient::parse(text);
    values.set(spec.key, c.is_constant()
                             ? friction::Coefficient(c(0.0) * normal_load)
                             : friction::Coefficient::parse("(" + text + ")*" +
                                                            util::shortest_decimal(normal_load)));
  }
  return friction::make_model(model, values, mode);
}

}  // namespace

std::unique_ptr<friction::FrictionModel> make_friction_model(const Scenario& s,
                                                             friction::ZeroSpeedMode mode) {
  return make_section_model(s, friction_sections().front(), mode);
}

sim::SimulationSetup build_simulation(const Scenario& s) {
  sim::SimulationSetup setup;
  setup.rig = {.mass = s.mass,
               .dt = s.dt,
               .initial_position = s.initial_position,
               .initial_velocity = s.initial_velocity};
  setup.delay_ticks = ticks_of(s.delay, s.dt);
  setup.duration = s.duration;
  setup.friction = make_friction_model(s, s.zero_speed);
  setup.rig.spring = s.spring_with_anchor();
  setup.rig.two_mass = s.two_mass;
  if (s.two_mass_rig())
    setup.load_friction = make_section_model(s, friction_sections().back(), s.load_zero_speed);
  setup.controller = make_controller(s);
  setup.observer = make_observer(s);
  setup.compensate = s.observer_enabled;
  setup.placement = s.compensation;
  setup.observer_input = s.observer_input;
  // an open-loop drive follows no reference: its metrics measure the displacement
  const bool tracks_position = s.position_mode() && s.controller_type != ControllerType::open_loop;
  setup.position_reference =
      sim::Signal(tracks_position ? s.position_reference : sim::SignalSpec{});
  setup.velocity_reference = sim::Signal(s.velocity_reference);
  setup.disturbance = sim::Signal(s.disturbance);
  setup.max_position = s.max_position;
  setup.max_velocity = s.max_velocity;
  setup.sample_ratio = s.sample_ratio();
  if (s.u_max) setup.actuator.u_max = *s.u_max;
  if (s.slew_rate) setup.actuator.slew_rate = *s.slew_rate;
  setup.actuator.anti_windup = s.anti_windup;
  setup.sensor = s.sensor;
  setup.sensor.seed = static_cast<std::uint64_t>(s.sensor_seed);
  return setup;
}

sim::TraceExtras trace_extras(const Scenario& s) {
  return sim::Simulation::trace_extras(build_simulation(s));
}

int Scenario::sample_ratio() const {
  return static_cast<int>(std::lround(controller_sample_time() / dt));
}

}  // namespace sliderlab::scenario
