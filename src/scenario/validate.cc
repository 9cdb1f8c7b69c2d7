#include "scenario/validate.h"

#include <algorithm>
#include <cmath>

#include "friction/registry.h"
#include "scenario/build.h"
#include "util/decimal.h"
#include "util/field_error.h"

namespace sliderlab::scenario {

namespace {

void require_whole_ticks(double seconds, double dt, const Sources& sources,
                         const std::string& key) {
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

void validate_friction(const Scenario& s, const Sources& sources) {
  const friction::ModelInfo& model = *friction::find_model(s.friction_model);
  for (const auto& [key, value] : s.friction_parameters) {
    // named capture: clang 14 (the fuzz build) cannot capture a structured binding
    const auto spec = std::find_if(model.parameters.begin(), model.parameters.end(),
                                   [&wanted = key](const auto& p) { return p.key == wanted; });
    friction::Coefficient c;
    try {
      c = friction::Coefficient::parse(value);
    } catch (const std::invalid_argument& e) {
      sources.fail("friction." + key, e.what());
    }
    try {
      // an expression is checked at every tick time of the run
      friction::check_parameter(*spec, c, s.duration, s.dt);
    } catch (const std::invalid_argument& e) {
      throw ScenarioError(sources.of("friction." + key) + ": " + e.what());
    }
  }
  sources.require(s.gravity > 0, "plant.gravity", "must be > 0");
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

}  // namespace

void validate(const Scenario& s, const Sources& src) {
  src.require(s.duration > 0, "scenario.duration", "must be > 0");
  src.require(s.dt > 0, "scenario.dt", "must be > 0");
  src.require(s.dt <= s.duration, "scenario.dt", "must not exceed scenario.duration");
  // the trace holds every tick in memory (about 100 bytes each)
  src.require(s.duration / s.dt <= 1e7, "scenario.duration",
              "more than 1e7 ticks of dt; shorten the run or raise dt");
  src.require(s.mass > 0, "plant.mass", "must be > 0 (got " + util::shortest_decimal(s.mass) + ")");
  src.require(s.delay >= 0, "plant.delay",
              "must be >= 0 (got " + util::shortest_decimal(s.delay) + ")");
  require_whole_ticks(s.delay, s.dt, src, "plant.delay");
  if (s.model_mass) src.require(*s.model_mass > 0, "controller.model_mass", "must be > 0");
  if (s.model_delay) {
    src.require(*s.model_delay >= 0, "controller.model_delay", "must be >= 0");
    require_whole_ticks(*s.model_delay, s.dt, src, "controller.model_delay");
  }
  validate_friction(s, src);
  validate_observer(s, src);
  src.require(s.velocity_loop.K > 0, "velocity_loop.K", "must be > 0");
  src.require(s.position_loop.K > 0, "position_loop.K", "must be > 0");
  if (s.controller_type == ControllerType::smith) design_loops(s, src);
  validate_signal(s.position_reference, "position_reference", src);
  validate_signal(s.velocity_reference, "velocity_reference", src);
  validate_signal(s.disturbance, "disturbance", src);
  src.require(s.max_position > 0, "limits.max_position", "must be > 0");
  src.require(s.max_velocity > 0, "limits.max_velocity", "must be > 0");
}

}  // namespace sliderlab::scenario
