// An experiment as data: the rig, the loop designs, the observer, the signals.
//
// Every field carries its unit and its default, stated here once; a scenario file names
// only what it changes. Choices are enums with one name table each (util/enum_codec.h):
// text becomes an enum at the key table (keys.h) and nowhere else.
#pragma once

#include <array>
#include <filesystem>
#include <map>
#include <memory>
#include <optional>
#include <stdexcept>
#include <string>
#include <vector>

#include "friction/friction_model.h"
#include "sim/benchmark_quantities.h"
#include "sim/open_loop.h"
#include "sim/signal.h"
#include "sim/simulation.h"
#include "sim/spring.h"
#include "sim/two_mass_rig.h"
#include "util/enum_codec.h"

namespace sliderlab::scenario {

// Bad input, worded as "SOURCE: KEY: what" (SOURCE a file or "command line"); key() names
// the key it blames ("" for a file that cannot be read at all).
class ScenarioError : public std::runtime_error {
 public:
  ScenarioError(const std::string& source, const std::string& key, const std::string& what)
      : std::runtime_error(source + ": " + (key.empty() ? "" : key + ": ") + what), key_(key) {}
  // a message already worded in full, blaming no single key
  explicit ScenarioError(const std::string& message) : std::runtime_error(message) {}
  const std::string& key() const { return key_; }

 private:
  std::string key_;
};

enum class ControllerType { smith, p_p, pi_pi, open_loop };
constexpr std::array<util::EnumName<ControllerType>, 4> enum_names(ControllerType) {
  using enum ControllerType;
  return {{{smith, "smith"}, {p_p, "p-p"}, {pi_pi, "pi-pi"}, {open_loop, "open_loop"}}};
}

// the loops of the cascade, inner first
enum class LoopRole { velocity, position };
constexpr std::array<util::EnumName<LoopRole>, 2> enum_names(LoopRole) {
  return {{{LoopRole::velocity, "velocity"}, {LoopRole::position, "position"}}};
}

enum class ControlMode { position, velocity };
constexpr std::array<util::EnumName<ControlMode>, 2> enum_names(ControlMode) {
  return {{{ControlMode::position, "position"}, {ControlMode::velocity, "velocity"}}};
}

enum class ObserverType { adaptive, fixed };
constexpr std::array<util::EnumName<ObserverType>, 2> enum_names(ObserverType) {
  return {{{ObserverType::adaptive, "adaptive"}, {ObserverType::fixed, "fixed"}}};
}

// the plant a position design assumes
enum class LoopPlant {
  integrator,     // the velocity loop taken as ideal (the thesis)
  velocity_loop,  // its true plant T0v e^{-Td s}/s
};
constexpr std::array<util::EnumName<LoopPlant>, 2> enum_names(LoopPlant) {
  return {{{LoopPlant::integrator, "integrator"}, {LoopPlant::velocity_loop, "velocity_loop"}}};
}

enum class FrictionGivenAs {
  force,        // parameters in N
  coefficient,  // force-like parameters per newton of normal load M g (F = mu N)
};
constexpr std::array<util::EnumName<FrictionGivenAs>, 2> enum_names(FrictionGivenAs) {
  return {{{FrictionGivenAs::force, "force"}, {FrictionGivenAs::coefficient, "coefficient"}}};
}

struct LoopSpec {
  std::string objective = "step";               // see control::DesignObjective::parse
  double K = 1.0;                               // closed-loop pole placement, 1/s
  std::optional<double> alpha4 = std::nullopt;  // free coefficient of Q's denominator, 1/s
  std::optional<double> alpha5 = std::nullopt;  // free coefficient of Q's denominator, 1/s^2
  std::optional<double> wd = std::nullopt;      // rejected sinusoid's frequency, rad/s
  LoopPlant plant = LoopPlant::integrator;      // position loop only
  // classical baselines (controller.type p-p or pi-pi): C = P or (P s + I)/s
  double P = 1.0;
  double I = 0.0;
  // velocity loop only: the force is M C(e) (gains on the mass-normalised plant 1/s)
  // rather than C(e) (gains on the physical plant 1/(M s))
  bool mass_normalised = true;
};

struct DesignedLoop;  // build.h

struct Scenario {
  std::string name = "scenario";
  std::string description;
  std::filesystem::path file;      // the scenario file ("" when built in code)
  std::filesystem::path rig_file;  // resolved rig file ("" for none)
  double duration = 20.0;          // s
  double dt = 1e-3;                // tick, s

  double mass = 5.0;      // kg
  double delay = 0.2;     // actuator transport delay, s
  double gravity = 9.81;  // m/s^2, for the normal load of coefficient-form friction

  std::string friction_model = "thesis";  // a name of the friction registry
  friction::ZeroSpeedMode zero_speed = friction::ZeroSpeedMode::naive;
  FrictionGivenAs friction_given_as = FrictionGivenAs::force;
  std::map<std::string, std::string> friction_parameters;  // key -> text, as given

  ControllerType controller_type = ControllerType::smith;
  ControlMode control_mode = ControlMode::position;
  std::optional<double> model_mass;   // controller's model of M, kg (default: mass)
  std::optional<double> model_delay;  // controller's model of Td, s (default: delay)
  LoopSpec velocity_loop{.K = 1.0, .P = 4.0};
  LoopSpec position_loop{.K = 3.0, .P = 0.75};

  bool observer_enabled = true;
  ObserverType observer_type = ObserverType::adaptive;
  double fixed_error = 0.0;                 // fixed compensation's identification error
  std::string observer_function = "power";  // a name of the observer-function registry
  double observer_k = 5.0;
  double observer_mu = 1.2;
  double observer_n = 1.0;
  sim::ObserverInput observer_input = sim::ObserverInput::delayed;
  sim::CompensationPlacement compensation = sim::CompensationPlacement::command;
  double observer_initial_estimate = 0.0;  // N

  sim::SignalSpec position_reference{.shape = sim::SignalShape::step};
  sim::SignalSpec velocity_reference;
  sim::SignalSpec disturbance;

  sim::DriveSpec drive;  // controller.type = open_loop

  double initial_position = 0.0;  // m
  double initial_velocity = 0.0;  // m/s
  double max_position = 1e3;      // m
  double max_velocity = 1e3;      // m/s

  // a real servo, every part off by default (sim/actuator_limits.h, sim/sensor.h)
  std::optional<double> sample_time;  // controller and observer sample, s (default: dt)
  std::optional<double> u_max;        // actuator force limit, N (default: none)
  std::optional<double> slew_rate;    // actuator slew-rate limit, N/s (default: none)
  bool anti_windup = true;            // the loops' models see the limited command
  sim::SensorSpec sensor;
  double sensor_seed = 1;                 // a whole number, for sim::SensorSpec::seed
  double observer_velocity_deadband = 0;  // m/s

  // compliance, off by default: a spring-damper to a moving anchor (the load's, on a
  // two-mass rig), and a load body coupled to the slider (then the motor)
  sim::SpringSpec spring;  // its anchor signal is `anchor` below
  sim::SignalSpec anchor;  // m
  sim::TwoMassSpec two_mass;
  std::string load_friction_model = "none";  // a name of the friction registry
  friction::ZeroSpeedMode load_zero_speed = friction::ZeroSpeedMode::naive;
  std::map<std::string, std::string> load_friction_parameters;  // key -> text, as given

  sim::BenchmarkSpec benchmark;  // the literature's quantities `run` measures (none)

  // every key with its final value, as INI text (for the run's record)
  std::string resolved_ini;
  // every key some source gave (defaults excluded) -> that source, for unused.h
  std::map<std::string, std::string> given;
  // the loop designs validation made (build.h): reused while the scenario asks for the
  // same loops, so a run designs each loop once however often it is built
  std::shared_ptr<const std::vector<DesignedLoop>> designed_loops;

  bool position_mode() const { return control_mode == ControlMode::position; }
  // the rigid body the designs assume: the motor and, on a two-mass rig, the load
  double rigid_mass() const { return mass + two_mass.load_mass; }
  double controller_mass() const { return model_mass.value_or(rigid_mass()); }
  double controller_delay() const { return model_delay.value_or(delay); }
  double controller_sample_time() const { return sample_time.value_or(dt); }
  // controller sample / physics tick (a whole number once validated)
  int sample_ratio() const;

  bool two_mass_rig() const { return two_mass.active(); }
  sim::SpringSpec spring_with_anchor() const {
    sim::SpringSpec with = spring;
    with.anchor = anchor;
    return with;
  }
};

}  // namespace sliderlab::scenario
