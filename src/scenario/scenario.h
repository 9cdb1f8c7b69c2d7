// An experiment as data: the rig, the loop designs, the observer, the signals.
//
// Sources, highest precedence first: overrides (e.g. a compare case), the command line
// (--section.key=value), the scenario file, the rig file it names ([scenario] rig, a
// path relative to the scenario file), and the defaults below. Every key states its
// unit; `sliderlab keys` lists them all.
#pragma once

#include <filesystem>
#include <map>
#include <memory>
#include <optional>
#include <stdexcept>
#include <string>
#include <vector>

#include "control/design.h"
#include "friction/registry.h"
#include "sim/open_loop.h"
#include "sim/signal.h"
#include "sim/simulation.h"

namespace sliderlab::scenario {

// Bad input, already worded as "SOURCE: KEY: what" (SOURCE a file or "command line").
class ScenarioError : public std::runtime_error {
 public:
  using std::runtime_error::runtime_error;
};

struct LoopSpec {
  std::string objective = "step";  // see control::DesignObjective::parse
  double K = 1.0;                  // double closed-loop pole at -K, 1/s
  std::optional<double> alpha4;    // free coefficient of Q's denominator, 1/s
  std::optional<double> alpha5;    // free coefficient of Q's denominator, 1/s^2
  std::optional<double> wd;        // rejected sinusoid's frequency, rad/s
  // position loop only: the plant its design assumes, "integrator" (the thesis: the
  // velocity loop taken as ideal) or "velocity_loop" (its true plant T0v e^{-Td s}/s)
  std::string plant = "integrator";
  // classical baselines (controller.type p-p or pi-pi): C = P or (P s + I)/s
  double P = 1.0;
  double I = 0.0;
  // velocity loop only: the force is M C(e) (gains on the mass-normalised plant 1/s)
  // rather than C(e) (gains on the physical plant 1/(M s))
  bool mass_normalised = true;
};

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

  std::string friction_model = "thesis";
  std::string zero_speed = "naive";         // naive | stick
  std::string friction_given_as = "force";  // force | coefficient (per newton of M g)
  std::map<std::string, std::string> friction_parameters;  // key -> text, as given

  std::string controller_type = "smith";  // smith | p-p | pi-pi | open_loop
  std::string control_mode = "position";  // position | velocity
  std::optional<double> model_mass;       // controller's model of M, kg (default: mass)
  std::optional<double> model_delay;      // controller's model of Td, s (default: delay)
  LoopSpec velocity_loop{"step", 1.0, {}, {}, {}, "integrator", 4.0, 0.0, true};
  LoopSpec position_loop{"step", 3.0, {}, {}, {}, "integrator", 0.75, 0.0, true};

  bool observer_enabled = true;
  std::string observer_type = "adaptive";  // adaptive | fixed
  double fixed_error = 0.0;                // fixed compensation's identification error
  std::string observer_function = "power";
  double observer_k = 5.0;
  double observer_mu = 1.2;
  double observer_n = 1.0;
  std::string observer_input = "delayed";  // delayed | undelayed
  std::string compensation = "command";    // command | actuator
  double observer_initial_estimate = 0.0;  // N

  sim::SignalSpec position_reference{"step", 1.0, 0.0, 0.0, 1.0, 20.0, 1.0, 0.0};
  sim::SignalSpec velocity_reference{"zero", 1.0, 0.0, 0.0, 1.0, 20.0, 1.0, 0.0};
  sim::SignalSpec disturbance{"zero", 1.0, 0.0, 0.0, 1.0, 20.0, 1.0, 0.0};

  sim::DriveSpec drive;  // controller.type = open_loop

  double initial_position = 0.0;  // m
  double initial_velocity = 0.0;  // m/s
  double max_position = 1e3;      // m
  double max_velocity = 1e3;      // m/s

  // every key with its final value, as INI text (for the run's record)
  std::string resolved_ini;
};

// One key of the scenario language.
struct KeyInfo {
  std::string key;
  std::string default_value;
  std::string unit;
  std::string meaning;
};
std::vector<KeyInfo> all_keys();

struct LoadOptions {
  std::vector<std::string> command_line;  // "--section.key=value" or "--section.key value"
  std::vector<std::pair<std::string, std::string>> overrides;  // key, value; win over all
  std::string overrides_source = "override";
};

// Parses and validates; throws ScenarioError.
Scenario load(const std::filesystem::path& file, const LoadOptions& options = {});
// The same from INI text (scenario only, no rig file unless it names one).
Scenario load_text(const std::string& ini, const std::string& source_name,
                   const LoadOptions& options = {});

// The designed loops of a validated scenario: "velocity", then "position" in position
// mode. Throws ScenarioError naming the key of a design that cannot be made.
struct DesignedLoop {
  std::string loop;
  control::LoopDesignSpec spec;
  control::LoopDesign design;
};
std::vector<DesignedLoop> design_loops(const Scenario& scenario);

// The rig's friction model of a validated scenario, with its parameters in newtons.
std::unique_ptr<friction::FrictionModel> make_friction_model(const Scenario& scenario,
                                                             friction::ZeroSpeedMode mode);

// Builds the loop from a validated scenario; throws ScenarioError for a design that
// cannot be made (naming the key).
sim::SimulationSetup build_simulation(const Scenario& scenario);

}  // namespace sliderlab::scenario
