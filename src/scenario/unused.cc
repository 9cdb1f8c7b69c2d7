#include "scenario/unused.h"

#include <algorithm>
#include <functional>

#include "control/observer_function.h"
#include "friction/registry.h"
#include "scenario/keys.h"

namespace sliderlab::scenario {

namespace {

// "section.name" -> "name"
std::string name_of(const std::string& key) {
  return key.substr(key.find('.') + 1);
}
std::string section_of(const std::string& key) {
  return key.substr(0, key.find('.'));
}

bool among(const std::string& name, std::initializer_list<const char*> names) {
  return std::any_of(names.begin(), names.end(), [&](const char* n) { return name == n; });
}

// why a signal's field is unread for its shape ("" when it is read)
std::string signal_field_unused(const sim::SignalSpec& spec, const std::string& section,
                                const std::string& name) {
  using enum sim::SignalShape;
  const std::string shape = section + ".shape = " + std::string(util::enum_name(spec.shape));
  if (name == "shape") return "";
  if (spec.shape == zero) return shape + " is zero throughout";
  bool read = among(name, {"offset", "start"});
  switch (spec.shape) {
    case step:
      read = read || name == "amplitude";
      break;
    case ramp:
      read = read || name == "slope";
      break;
    case triangle:
    case square:
      read = read || among(name, {"amplitude", "period"});
      break;
    case sine:
      read = read || among(name, {"amplitude", "frequency", "phase"});
      break;
    case zero:
      break;
  }
  return read ? "" : shape + " does not read it";
}

std::string drive_field_unused(const sim::DriveSpec& drive, const std::string& name) {
  using enum sim::DriveSignal;
  const bool read = among(name, {"signal", "amplitude", "start"}) ||
                    (name == "rate" && drive.signal == ramp) ||
                    (name == "frequency" && drive.signal == sine);
  return read
             ? ""
             : "drive.signal = " + std::string(util::enum_name(drive.signal)) + " does not read it";
}

std::string observer_key_unused(const Scenario& s, const std::string& name) {
  if (name == "enabled") return "";
  if (!s.observer_enabled) return "observer.enabled = false";
  const bool adaptive = s.observer_type == ObserverType::adaptive;
  if (name == "fixed_error")
    return adaptive ? "observer.type = adaptive (fixed_error is for observer.type = fixed)" : "";
  if (!among(name, {"function", "k", "mu", "n", "initial_estimate", "velocity_deadband"}))
    return "";
  if (!adaptive) return "observer.type = fixed uses the rig's own law, not g(v)";
  if (!among(name, {"k", "mu", "n"})) return "";
  const auto* function = control::find_observer_function(s.observer_function);
  const bool used =
      std::find(function->uses.begin(), function->uses.end(), name) != function->uses.end();
  return used ? ""
              : "observer.function = " + s.observer_function + " (" + function->formula +
                    ") has no " + name;
}

std::string friction_key_unused(const Scenario& s, const FrictionSection& section,
                                const std::string& name) {
  const friction::ModelInfo& model = *friction::find_model(s.*section.model);
  const std::string named = section.name + ".model = " + s.*section.model;
  if (name == "model") return "";
  if (name == "zero_speed") {
    if (model.parameters.empty()) return named + " has no friction force";
    return model.static_law ? "" : named + " is dynamic: it has no zero-speed mode";
  }
  if (name == "given_as") {
    // one key for both bodies: used while either model has parameters
    const bool load =
        s.two_mass_rig() && !friction::find_model(s.load_friction_model)->parameters.empty();
    return model.parameters.empty() && !load ? named + " has no parameters" : "";
  }
  const bool parameter =
      std::any_of(model.parameters.begin(), model.parameters.end(),
                  [&](const friction::ParameterSpec& p) { return p.key == name; });
  return parameter ? "" : named + " has no parameter " + name;
}

// the spring and its anchor, the load body and its friction
std::string compliance_key_unused(const Scenario& s, const std::string& section,
                                  const std::string& name) {
  if (section == "spring" || section == "anchor") {
    if (!s.spring.active()) return "spring.stiffness and spring.damping are 0: there is no spring";
    return section == "anchor" ? signal_field_unused(s.anchor, section, name) : "";
  }
  if (section == "load" && name == "mass") return "";
  if (!s.two_mass_rig()) return "load.mass = 0: there is no load body";
  if (section == "load_friction")
    return friction_key_unused(s, *friction_section_of(section + "." + name), name);
  return "";
}

std::string loop_key_unused(const Scenario& s, LoopRole role, const std::string& name) {
  if (role == LoopRole::position && !s.position_mode())
    return "controller.mode = velocity has no position loop";
  const bool baseline = among(name, {"P", "I", "mass_normalised"});
  const std::string type = "controller.type = " + std::string(util::enum_name(s.controller_type));
  if (s.controller_type == ControllerType::smith)
    return baseline ? type + " (" + name + " is a p-p / pi-pi gain)" : "";
  if (!baseline) return type + " (" + name + " is a Smith design key)";
  if (name == "I" && s.controller_type == ControllerType::p_p)
    return type + " has no integral term";
  return "";
}

// the servo's keys that only another key of theirs makes read
std::string servo_key_unused(const Scenario& s, const std::string& key) {
  if (key == "actuator.anti_windup" && !s.u_max && !s.slew_rate)
    return "no actuator.u_max or actuator.slew_rate: nothing is limited";
  if (key == "sensor.seed" && !(s.sensor.noise > 0)) return "sensor.noise = 0";
  if (key == "sensor.velocity_cutoff" && s.sensor.velocity != sim::VelocitySource::filtered)
    return "sensor.velocity = " + std::string(util::enum_name(s.sensor.velocity)) +
           " (the cut-off is for filtered)";
  return "";
}

// why the run of s leaves key unread, or ""
std::string why_unused(const Scenario& s, const std::string& key) {
  const std::string section = section_of(key);
  const std::string name = name_of(key);
  const bool open_loop = s.controller_type == ControllerType::open_loop;
  const char* const open = "controller.type = open_loop follows no reference and has no loops";
  if (section == "drive")
    return open_loop ? drive_field_unused(s.drive, name)
                     : "only controller.type = open_loop reads the drive";
  if (section == "velocity_loop" || section == "position_loop" || section == "position_reference" ||
      section == "velocity_reference") {
    if (open_loop) return open;
    if (section == "velocity_loop") return loop_key_unused(s, LoopRole::velocity, name);
    if (section == "position_loop") return loop_key_unused(s, LoopRole::position, name);
    if (section == "position_reference" && !s.position_mode())
      return "controller.mode = velocity tracks velocity_reference only";
    const bool position = section == "position_reference";
    return signal_field_unused(position ? s.position_reference : s.velocity_reference, section,
                               name);
  }
  if (section == "disturbance") return signal_field_unused(s.disturbance, section, name);
  if (section == "observer") return observer_key_unused(s, name);
  if (section == "friction") return friction_key_unused(s, friction_sections().front(), name);
  if (section == "actuator" || section == "sensor") return servo_key_unused(s, key);
  if (key == "benchmark.slip_speed" && s.benchmark.kind != sim::BenchmarkKind::stick_slip &&
      s.benchmark.kind != sim::BenchmarkKind::breakaway)
    return "benchmark.kind = " + std::string(util::enum_name(s.benchmark.kind)) + " finds no slips";
  if (among(section, {"spring", "anchor", "load", "load_friction"}))
    return compliance_key_unused(s, section, name);
  if (key == "controller.model_delay" && open_loop) return open;
  if (key == "plant.gravity" && s.friction_given_as == FrictionGivenAs::force)
    return "friction.given_as = force (gravity sets the normal load of coefficients)";
  return "";
}

}  // namespace

std::vector<UnusedKey> unused_keys(const Scenario& s) {
  std::vector<UnusedKey> unused;
  for (const auto& [key, source] : s.given) {
    const std::string why = why_unused(s, key);
    if (!why.empty()) unused.push_back({key, source, why});
  }
  return unused;
}

std::string warning_line(const UnusedKey& u) {
  return u.source + ": " + u.key + ": warning: not used: " + u.why;
}

std::vector<UnusedKey> unused_in_all(const std::vector<const Scenario*>& scenarios) {
  if (scenarios.empty()) return {};
  std::vector<UnusedKey> unused = unused_keys(*scenarios.front());
  for (const Scenario* s : scenarios) {
    std::erase_if(unused, [&](const UnusedKey& u) {
      // a key this scenario was not given (a case dropped it) or reads counts as used
      return !s->given.count(u.key) || why_unused(*s, u.key).empty();
    });
  }
  return unused;
}

}  // namespace sliderlab::scenario
