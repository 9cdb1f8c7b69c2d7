#include "scenario/validate.h"

#include <algorithm>
#include <cmath>

#include "friction/registry.h"
#include "scenario/build.h"
#include "scenario/keys.h"
#include "util/decimal.h"
#include "util/field_error.h"
#include "util/work_limits.h"

namespace sliderlab::scenario {

namespace {

constexpr double kMaxBaselineGain = 1e9;

// a delay's ticks are slots of a delay line: counted in double first, so a huge value is
// an error and never a wrapped integer
void require_delay_ticks(double seconds, double dt, const Sources& sources,
                         const std::string& key) {
  sources.require(seconds >= 0, key, "must be >= 0 (got " + util::shortest_decimal(seconds) + ")");
  sources.require(std::isfinite(seconds), key, "must be finite");
  const double slots = util::work_limits().delay_slots;
  sources.require(seconds / dt <= slots, key,
                  util::shortest_decimal(seconds) + " s is " +
                      util::shortest_decimal(seconds / dt) +
                      " ticks of dt = " + util::shortest_decimal(dt) + " s; at most " +
                      util::shortest_decimal(slots) + " (--force allows 100 times more)");
  const double ticks = seconds / dt;
  const double rounded = std::round(ticks);
  sources.require(std::abs(ticks - rounded) <= 1e-9 * std::max(1.0, ticks), key,
                  util::shortest_decimal(seconds) + " s is not a whole number of ticks of dt = " +
                      util::shortest_decimal(dt) + " s");
}

void validate_signal(const sim::SignalSpec& spec, const std::string& section,
                     const Sources& sources) {
  try {
    sim::Signal signal(spec);
  } catch (const util::FieldError& e) {
    sources.fail(section + "." + e.field(), e.what());
  }
}

void validate_friction(const Scenario& s, const FrictionSection& section, const Sources& sources) {
  const friction::ModelInfo& model = *friction::find_model(s.*section.model);
  const std::string prefix = section.name + ".";
  for (const auto& [key, value] : s.*section.parameters) {
    // named capture: clang 14 (the fuzz build) cannot capture a structured binding
    const auto spec = std::find_if(model.parameters.begin(), model.parameters.end(),
                                   [&wanted = key](const auto& p) { return p.key == wanted; });
    friction::Coefficient c;
    try {
      c = friction::Coefficient::parse(value);
    } catch (const std::invalid_argument& e) {
      sources.fail(prefix + key, e.what());
    }
    try {
      // an expression is checked at every tick time of the run
      friction::check_parameter(*spec, c, s.duration, s.dt);
    } catch (const std::invalid_argument& e) {
      // the registry names the parameter alone; the load's carries its section
      std::string what = e.what();
      if (what.rfind("friction.", 0) == 0)
        what = prefix + what.substr(std::string("friction.").size());
      throw ScenarioError(sources.of(prefix + key) + ": " + what);
    }
  }
}

// the spring to an anchor and the two-mass rig (sim/spring.h, sim/two_mass_rig.h)
void validate_compliance(const Scenario& s, const Sources& sources) {
  validate_signal(s.anchor, "anchor", sources);
  try {
    sim::Spring spring(s.spring);
  } catch (const util::FieldError& e) {
    sources.fail("spring." + e.field(), e.what());
  }
  try {
    sim::check_two_mass(s.two_mass, s.mass, s.dt);
  } catch (const util::FieldError& e) {
    sources.fail("load." + e.field(), e.what());
  }
  sources.require(s.benchmark.slip_speed > 0, "benchmark.slip_speed", "must be > 0");
  if (s.two_mass_rig() && s.observer_enabled && s.observer_type == ObserverType::fixed)
    sources.fail("observer.type", "fixed compensation knows one body's law, not a two-mass rig's");
}

void validate_observer(const Scenario& s, const Sources& sources) {
  sources.require(s.fixed_error > -1, "observer.fixed_error", "must be > -1");
  if (s.observer_enabled && s.observer_type == ObserverType::fixed)
    sources.require(
        friction::find_model(s.friction_model)->static_law, "observer.type",
        "fixed compensation needs a static friction model, not '" + s.friction_model + "'");
  sources.require(s.observer_k > 0, "observer.k", "must be > 0");
  sources.require(s.observer_mu > 0, "observer.mu", "must be > 0");
  sources.require(s.observer_n > 0, "observer.n", "must be > 0");
}

// a whole number of ticks of `tick`, >= 1
bool whole_multiple(double seconds, double tick) {
  const double ratio = seconds / tick;
  return ratio >= 1 - 1e-9 && std::abs(ratio - std::round(ratio)) <= 1e-9 * std::max(1.0, ratio);
}

void validate_servo(const Scenario& s, const Sources& sources) {
  if (s.sample_time) {
    const double ts = *s.sample_time;
    sources.require(std::isfinite(ts) && whole_multiple(ts, s.dt), "controller.sample_time",
                    util::shortest_decimal(ts) +
                        " s is not a whole multiple (>= 1) of "
                        "scenario.dt = " +
                        util::shortest_decimal(s.dt) + " s");
    sources.require(s.controller_delay() == 0 || whole_multiple(s.controller_delay(), ts),
                    "controller.sample_time",
                    "the controller's model delay " + util::shortest_decimal(s.controller_delay()) +
                        " s is not a whole number of samples of " + util::shortest_decimal(ts) +
                        " s");
  }
  if (s.u_max) sources.require(*s.u_max > 0, "actuator.u_max", "must be > 0");
  if (s.slew_rate) sources.require(*s.slew_rate > 0, "actuator.slew_rate", "must be > 0");
  if ((s.u_max || s.slew_rate) && s.observer_enabled)
    sources.require(s.compensation == sim::CompensationPlacement::command,
                    s.u_max ? "actuator.u_max" : "actuator.slew_rate",
                    "not with observer.compensation = actuator: there F_hat joins after the "
                    "delay, so the drive would limit u(t - Td) + F_hat(t), and the share of u "
                    "it cut would be known only Td after the controller issued u, when the "
                    "Smith predictors' windows already hold it; set observer.compensation = "
                    "command (the limit on u + F_hat as issued)");
  const sim::SensorSpec& sensor = s.sensor;
  sources.require(sensor.resolution >= 0, "sensor.resolution", "must be >= 0");
  sources.require(sensor.noise >= 0, "sensor.noise", "must be >= 0");
  sources.require(s.sensor_seed >= 0 && s.sensor_seed <= 9007199254740992.0 &&
                      s.sensor_seed == std::floor(s.sensor_seed),
                  "sensor.seed", "must be a whole number from 0 to 2^53");
  require_delay_ticks(sensor.delay, s.dt, sources, "sensor.delay");
  if (sensor.velocity == sim::VelocitySource::filtered)
    sources.require(sensor.velocity_cutoff > 0, "sensor.velocity_cutoff",
                    "must be > 0 for sensor.velocity = filtered");
  sources.require(s.observer_velocity_deadband >= 0, "observer.velocity_deadband", "must be >= 0");
}

}  // namespace

std::vector<DesignedLoop> validate(const Scenario& s, const Sources& src) {
  src.require(!s.name.empty(), "scenario.name",
              "is empty; give a short name (it names the output folder)");
  src.require(s.duration > 0, "scenario.duration", "must be > 0");
  src.require(std::isfinite(s.duration), "scenario.duration", "must be finite");
  src.require(s.dt > 0, "scenario.dt", "must be > 0");
  src.require(std::isfinite(s.dt), "scenario.dt", "must be finite");
  src.require(s.dt <= s.duration, "scenario.dt", "must not exceed scenario.duration");
  const double max_ticks = util::work_limits().ticks;
  src.require(
      s.duration / s.dt <= max_ticks,
      src.rank("scenario.dt") < src.rank("scenario.duration") ? "scenario.dt" : "scenario.duration",
      util::shortest_decimal(s.duration) + " s at dt = " + util::shortest_decimal(s.dt) + " s is " +
          util::shortest_decimal(s.duration / s.dt) + " ticks; at most " +
          util::shortest_decimal(max_ticks) +
          " (shorten the run, raise dt, or --force for 100 times more)");
  src.require(s.mass > 0, "plant.mass", "must be > 0 (got " + util::shortest_decimal(s.mass) + ")");
  require_delay_ticks(s.delay, s.dt, src, "plant.delay");
  if (s.model_mass) src.require(*s.model_mass > 0, "controller.model_mass", "must be > 0");
  if (s.model_delay) {
    require_delay_ticks(*s.model_delay, s.dt, src, "controller.model_delay");
  }
  for (const FrictionSection& section : friction_sections()) validate_friction(s, section, src);
  src.require(s.gravity > 0, "plant.gravity", "must be > 0");
  validate_compliance(s, src);
  validate_observer(s, src);
  validate_servo(s, src);
  if (s.controller_type == ControllerType::p_p || s.controller_type == ControllerType::pi_pi)
    for (const auto& [section, loop] : {std::pair{"velocity_loop", &s.velocity_loop},
                                        std::pair{"position_loop", &s.position_loop}}) {
      const std::string prefix = section;
      // a negative gain is positive feedback; beyond 1e9 no frequency analysis is meaningful
      src.require(loop->P > 0 && loop->P <= kMaxBaselineGain, prefix + ".P",
                  "must be > 0 and at most 1e9 (got " + util::shortest_decimal(loop->P) + ")");
      src.require(loop->I >= 0 && loop->I <= kMaxBaselineGain, prefix + ".I",
                  "must be >= 0 and at most 1e9 (got " + util::shortest_decimal(loop->I) + ")");
    }
  src.require(s.velocity_loop.K > 0, "velocity_loop.K", "must be > 0");
  src.require(s.position_loop.K > 0, "position_loop.K", "must be > 0");
  std::vector<DesignedLoop> loops;
  if (s.controller_type == ControllerType::smith) loops = design_loops(s, src);
  validate_signal(s.position_reference, "position_reference", src);
  validate_signal(s.velocity_reference, "velocity_reference", src);
  validate_signal(s.disturbance, "disturbance", src);
  src.require(s.max_position > 0, "limits.max_position", "must be > 0");
  src.require(s.max_velocity > 0, "limits.max_velocity", "must be > 0");
  return loops;
}

}  // namespace sliderlab::scenario
