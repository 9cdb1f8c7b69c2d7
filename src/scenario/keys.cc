#include "scenario/keys.h"

#include <charconv>
#include <cmath>
#include <sstream>
#include <type_traits>

#include "control/observer_function.h"
#include "util/decimal.h"

namespace sliderlab::scenario {

namespace {

double parse_number(const std::string& text, const std::string& key, const Sources& sources) {
  double value = 0;
  const char* begin = text.data();
  const char* end = begin + text.size();
  if (!text.empty() && *begin == '+') ++begin;
  const auto result = std::from_chars(begin, end, value);
  if (text.empty() || result.ec != std::errc() || result.ptr != end)
    sources.fail(key, "'" + text + "' is not a number");
  if (!std::isfinite(value)) sources.fail(key, "'" + text + "' is not a finite number");
  return value;
}

// How a value of each type is read from text and shown again.
template <typename T>
struct Codec;
template <>
struct Codec<double> {
  static constexpr KeyKind kind = KeyKind::number;
  static double parse(const std::string& t, const std::string& k, const Sources& s) {
    return parse_number(t, k, s);
  }
  static std::string show(double x) { return util::shortest_decimal(x); }
};
template <>
struct Codec<std::optional<double>> {
  static constexpr KeyKind kind = KeyKind::optional_number;
  static double parse(const std::string& t, const std::string& k, const Sources& s) {
    return parse_number(t, k, s);
  }
  static std::string show(const std::optional<double>& x) {
    return x ? util::shortest_decimal(*x) : std::string();
  }
};
template <>
struct Codec<std::string> {
  static constexpr KeyKind kind = KeyKind::text;
  static std::string parse(const std::string& t, const std::string&, const Sources&) { return t; }
  static std::string show(const std::string& x) { return x; }
};
template <>
struct Codec<bool> {
  static constexpr KeyKind kind = KeyKind::flag;
  static bool parse(const std::string& t, const std::string& k, const Sources& s) {
    if (t == "true" || t == "on" || t == "yes" || t == "1") return true;
    if (t == "false" || t == "off" || t == "no" || t == "0") return false;
    s.fail(k, "'" + t + "' is not true or false");
  }
  static std::string show(bool x) { return x ? "true" : "false"; }
};
// a choice: the enum's own name table (util/enum_codec.h) is its whole language
template <typename E>
requires std::is_enum_v<E>
struct Codec<E> {
  static constexpr KeyKind kind = KeyKind::choice;
  static E parse(const std::string& t, const std::string& k, const Sources& s) {
    if (const auto value = util::parse_enum<E>(t)) return *value;
    s.fail(k, "'" + t + "' is not one of " + util::enum_choices<E>());
  }
  static std::string show(E x) { return std::string(util::enum_name(x)); }
};

// A key bound to the field that `access` reaches in a scenario.
template <typename T, typename Access>
Binding bind(std::string key, Access access, std::string unit, std::string meaning) {
  auto k = key;
  return {std::move(key), Codec<T>::kind, std::move(unit), std::move(meaning),
          [access, k](Scenario& s, const std::string& text, const Sources& src) {
            access(s) = Codec<T>::parse(text, k, src);
          },
          // the accessor is generic over constness, so reading needs no cast
          [access](const Scenario& s) { return Codec<T>::show(access(s)); }};
}

template <typename T>
Binding field(std::string key, T Scenario::*member, std::string unit, std::string meaning) {
  return bind<T>(
      std::move(key), [member](auto& s) -> auto& { return s.*member; }, std::move(unit),
      std::move(meaning));
}

template <typename Part, typename T>
Binding field(std::string key, Part Scenario::*part, T Part::*member, std::string unit,
              std::string meaning) {
  return bind<T>(
      std::move(key), [ part, member ](auto& s) -> auto& { return s.*part.*member; },
      std::move(unit), std::move(meaning));
}

// a name of a registry (friction models, observer functions): checked as it is read
Binding registry_name(const std::string& key, std::string Scenario::*member,
                      const std::string& meaning,
                      const std::function<bool(const std::string&)>& known,
                      const std::string& names, const std::string& what) {
  Binding b = field(key, member, "", meaning + ": " + names);
  b.kind = KeyKind::choice;
  b.assign = [key, member, known, names, what](Scenario& s, const std::string& text,
                                               const Sources& src) {
    src.require(known(text), key, "unknown " + what + " '" + text + "' (" + names + ")");
    s.*member = text;
  };
  return b;
}

void add_signal(std::vector<Binding>& b, const std::string& section,
                sim::SignalSpec Scenario::*signal, const std::string& unit,
                const std::string& what) {
  using S = sim::SignalSpec;
  b.push_back(field(section + ".shape", signal, &S::shape, "",
                    what + ": " + util::enum_choices<sim::SignalShape>()));
  b.push_back(field(section + ".amplitude", signal, &S::amplitude, unit,
                    "step height; amplitude of triangle, sine and square (ramp ignores it)"));
  b.push_back(
      field(section + ".offset", signal, &S::offset, unit, "value before start, added after"));
  b.push_back(field(section + ".start", signal, &S::start, "s", "start time"));
  b.push_back(field(section + ".slope", signal, &S::slope, unit + "/s", "ramp rate"));
  b.push_back(field(section + ".period", signal, &S::period, "s", "triangle and square period"));
  b.push_back(field(section + ".frequency", signal, &S::frequency, "rad/s", "sine frequency"));
  b.push_back(field(section + ".phase", signal, &S::phase, "rad", "sine phase"));
}

void add_loop(std::vector<Binding>& b, const std::string& section, LoopSpec Scenario::*loop,
              const std::string& what, bool outer) {
  b.push_back(field(section + ".objective", loop, &LoopSpec::objective, "",
                    what + " design objective: step | ramp | constant_disturbance | "
                           "ramp_disturbance | sine_disturbance, joined by '+'"));
  b.push_back(field(section + ".K", loop, &LoopSpec::K, "1/s",
                    "pole placement: the closed loop's poles at s = -K (a single pole for step, "
                    "a double one for the other objectives)"));
  b.push_back(field(section + ".alpha4", loop, &LoopSpec::alpha4, "1/s",
                    "free pole parameter of Q (alpha4)"));
  b.push_back(field(section + ".alpha5", loop, &LoopSpec::alpha5, "1/s^2",
                    "free pole parameter of Q (alpha5)"));
  b.push_back(field(section + ".wd", loop, &LoopSpec::wd, "rad/s",
                    "frequency of the sinusoidal disturbance to reject"));
  if (outer)
    b.push_back(field(section + ".plant", loop, &LoopSpec::plant, "",
                      "plant the design assumes: integrator (the thesis) | velocity_loop "
                      "(the true T0v e^{-Td s}/s)"));
  b.push_back(field(section + ".P", loop, &LoopSpec::P, outer ? "1/s" : "1/s or N s/m",
                    "p-p / pi-pi baseline: proportional gain"));
  b.push_back(field(section + ".I", loop, &LoopSpec::I, outer ? "1/s^2" : "1/s^2 or N/m",
                    "pi-pi baseline: integral gain"));
  if (!outer)
    b.push_back(
        field(section + ".mass_normalised", loop, &LoopSpec::mass_normalised, "",
              "baseline force = M C(e) (gains on 1/s) rather than C(e) (gains on 1/(M s))"));
}

// the actuator's limits and the sensor (sim/actuator_limits.h, sim/sensor.h)
void add_servo_keys(std::vector<Binding>& b) {
  b.push_back(field("actuator.u_max", &Scenario::u_max, "N",
                    "force limit: u + F_hat is clamped to +-u_max (default: none)"));
  b.push_back(field("actuator.slew_rate", &Scenario::slew_rate, "N/s",
                    "slew-rate limit of the force (default: none)"));
  b.push_back(field("actuator.anti_windup", &Scenario::anti_windup, "",
                    "the loops' models and integrators see the limited command"));
  using S = sim::SensorSpec;
  b.push_back(field("sensor.resolution", &Scenario::sensor, &S::resolution, "m",
                    "encoder step: p is read on the grid n * resolution (0: exact)"));
  b.push_back(field("sensor.noise", &Scenario::sensor, &S::noise, "m",
                    "standard deviation of Gaussian noise on p (0: none)"));
  b.push_back(field("sensor.seed", &Scenario::sensor_seed, "", "the noise's seed"));
  b.push_back(field("sensor.delay", &Scenario::sensor, &S::delay, "s",
                    "measurement delay (a whole number of ticks)"));
  b.push_back(field("sensor.velocity", &Scenario::sensor, &S::velocity, "",
                    "velocity the loop uses: true | difference (of p over the sample) | "
                    "filtered (the difference through a first-order low-pass)"));
  b.push_back(field("sensor.velocity_cutoff", &Scenario::sensor, &S::velocity_cutoff, "Hz",
                    "cut-off of the filtered difference"));
}

// the spring to an anchor and the two-mass rig (sim/spring.h, sim/two_mass_rig.h)
void add_compliance(std::vector<Binding>& b) {
  using P = sim::SpringSpec;
  b.push_back(field("spring.stiffness", &Scenario::spring, &P::stiffness, "N/m",
                    "spring from the slider (a two-mass rig's load) to the anchor; 0: none"));
  b.push_back(field("spring.damping", &Scenario::spring, &P::damping, "N s/m",
                    "damper beside the spring, on the speed relative to the anchor's"));
  b.push_back(field("spring.rest_length", &Scenario::spring, &P::rest_length, "m",
                    "position minus anchor position at which the spring is relaxed"));
  add_signal(b, "anchor", &Scenario::anchor, "m", "anchor position x_a of the spring");
  using T = sim::TwoMassSpec;
  b.push_back(field("load.mass", &Scenario::two_mass, &T::load_mass, "kg",
                    "load body coupled to the slider, which becomes the motor; 0: none"));
  b.push_back(field("load.stiffness", &Scenario::two_mass, &T::stiffness, "N/m",
                    "stiffness k of the motor-load coupling"));
  b.push_back(field("load.damping", &Scenario::two_mass, &T::damping, "N s/m",
                    "damping c of the motor-load coupling"));
  b.push_back(field("load.encoder", &Scenario::two_mass, &T::encoder, "",
                    "body the encoder (p, v, the controller's input) is on: motor | load"));
  b.push_back(registry_name(
      "load_friction.model", &Scenario::load_friction_model, "friction model of the load",
      [](const std::string& name) { return friction::find_model(name) != nullptr; },
      friction::model_names(), "model"));
  b.push_back(field("load_friction.zero_speed", &Scenario::load_zero_speed, "",
                    "the load's static model at v = 0: naive | stick"));
}

std::vector<Binding> make_bindings() {
  std::vector<Binding> b;
  b.push_back(field("scenario.name", &Scenario::name, "", "short name, used for output folders"));
  b.push_back(
      field("scenario.description", &Scenario::description, "", "one line on the experiment"));
  b.push_back({"scenario.rig", KeyKind::text, "path",
               "rig file ([plant], [friction]), relative to the scenario file (on the command "
               "line: to the current folder)",
               nullptr,
               // the record holds the rig's keys inline, so it names no rig to find again
               [](const Scenario&) { return std::string(); }});
  b.push_back(field("scenario.duration", &Scenario::duration, "s", "simulated time"));
  b.push_back(field("scenario.dt", &Scenario::dt, "s", "tick of physics and controllers"));
  b.push_back(field("plant.mass", &Scenario::mass, "kg", "mass M of the slider"));
  b.push_back(field("plant.delay", &Scenario::delay, "s",
                    "actuator transport delay Td (a whole number of ticks)"));
  b.push_back(field("plant.gravity", &Scenario::gravity, "m/s^2",
                    "gravity, for the normal load M g of friction.given_as = coefficient"));
  b.push_back(registry_name(
      "friction.model", &Scenario::friction_model, "friction model",
      [](const std::string& name) { return friction::find_model(name) != nullptr; },
      friction::model_names(), "model"));
  b.push_back(field("friction.zero_speed", &Scenario::zero_speed, "",
                    "static models at v = 0: naive (sgn(0) = 0, as the thesis) | stick (dynamic "
                    "models have their own pre-sliding regime and ignore it)"));
  b.push_back(field("friction.given_as", &Scenario::friction_given_as, "",
                    "force (parameters in N) | coefficient (force-like parameters per newton "
                    "of normal load M g: F = mu N)"));
  b.push_back(field("controller.type", &Scenario::controller_type, "",
                    "smith (Smith-predictor cascade) | p-p | pi-pi (classical baselines) | "
                    "open_loop (the [drive] force)"));
  b.push_back(field("controller.mode", &Scenario::control_mode, "",
                    "position (both loops) | velocity (velocity loop only)"));
  b.push_back(
      field("controller.model_mass", &Scenario::model_mass, "kg",
            "the controllers' and the observer's model of M (default: plant.mass, + load.mass on "
            "a two-mass rig)"));
  b.push_back(field("controller.model_delay", &Scenario::model_delay, "s",
                    "the controller's model of Td (default: plant.delay)"));
  b.push_back(field("controller.sample_time", &Scenario::sample_time, "s",
                    "controller and observer sample, outputs held between samples: a whole "
                    "number of scenario.dt (default: scenario.dt)"));
  add_loop(b, "velocity_loop", &Scenario::velocity_loop, "velocity loop", false);
  add_loop(b, "position_loop", &Scenario::position_loop, "position loop", true);
  b.push_back(field("observer.enabled", &Scenario::observer_enabled, "",
                    "estimate friction and cancel it"));
  b.push_back(field("observer.type", &Scenario::observer_type, "",
                    "adaptive (the observer) | fixed (identified law, section 4.10)"));
  b.push_back(field("observer.fixed_error", &Scenario::fixed_error, "",
                    "fixed compensation's relative identification error (0.2 = +20 %)"));
  b.push_back(registry_name(
      "observer.function", &Scenario::observer_function, "g(v)",
      [](const std::string& name) { return control::find_observer_function(name) != nullptr; },
      control::observer_function_names(), "function"));
  b.push_back(
      field("observer.k", &Scenario::observer_k, "N s/m (power: N s^mu/m^mu)", "observer gain k"));
  b.push_back(field("observer.mu", &Scenario::observer_mu, "", "exponent mu of k |v|^mu"));
  b.push_back(field("observer.n", &Scenario::observer_n, "", "half exponent n of k v^(2n)"));
  b.push_back(field("observer.input", &Scenario::observer_input, "",
                    "force the observer integrates: delayed (u(t-Td), modified) | undelayed"));
  b.push_back(field("observer.compensation", &Scenario::compensation, "",
                    "where F_hat acts: command (with u, through the delay) | actuator"));
  b.push_back(field("observer.initial_estimate", &Scenario::observer_initial_estimate, "N",
                    "a_hat at t = 0"));
  b.push_back(field("observer.velocity_deadband", &Scenario::observer_velocity_deadband, "m/s",
                    "F_hat = 0 while |v| is below this (0: the thesis' sgn(v))"));
  add_servo_keys(b);
  add_signal(b, "position_reference", &Scenario::position_reference, "m", "position demand r_p");
  add_signal(b, "velocity_reference", &Scenario::velocity_reference, "m/s",
             "velocity demand r_v (in position control added to the position loop's output)");
  add_signal(b, "disturbance", &Scenario::disturbance, "N", "disturbance force d");
  using D = sim::DriveSpec;
  b.push_back(field("drive.signal", &Scenario::drive, &D::signal, "",
                    "open-loop force: " + util::enum_choices<sim::DriveSignal>()));
  b.push_back(field("drive.amplitude", &Scenario::drive, &D::amplitude, "N",
                    "constant level, ramp start level, sine amplitude"));
  b.push_back(field("drive.rate", &Scenario::drive, &D::rate, "N/s", "ramp rate"));
  b.push_back(field("drive.frequency", &Scenario::drive, &D::frequency, "rad/s", "sine frequency"));
  b.push_back(
      field("drive.start", &Scenario::drive, &D::start, "s", "the drive is zero before this time"));
  b.push_back(field("initial.position", &Scenario::initial_position, "m", "p at t = 0"));
  b.push_back(field("initial.velocity", &Scenario::initial_velocity, "m/s", "v at t = 0"));
  b.push_back(field("limits.max_position", &Scenario::max_position, "m",
                    "|p| beyond this stops the run as diverged"));
  b.push_back(field("limits.max_velocity", &Scenario::max_velocity, "m/s",
                    "|v| beyond this stops the run as diverged"));
  add_compliance(b);
  using B = sim::BenchmarkSpec;
  b.push_back(
      field("benchmark.kind", &Scenario::benchmark, &B::kind, "",
            "quantities `run` measures and prints: " + util::enum_choices<sim::BenchmarkKind>()));
  b.push_back(field("benchmark.slip_speed", &Scenario::benchmark, &B::slip_speed, "m/s",
                    "speed above which the body counts as slipping"));
  return b;
}

// the models using a friction key, for its meaning
std::string models_using(const std::string& key) {
  std::string used_by;
  const std::string name = key.substr(key.find('.') + 1);
  for (const auto& model : friction::all_models())
    for (const auto& p : model.parameters)
      if (p.key == name) used_by += (used_by.empty() ? "" : ", ") + model.name;
  return used_by;
}

// the key after which a section's parameters are listed and recorded
std::string parameters_follow(const FrictionSection& section) {
  return section.name == "friction" ? "friction.given_as" : section.name + ".zero_speed";
}

}  // namespace

const std::vector<Binding>& bindings() {
  static const std::vector<Binding> all = make_bindings();
  return all;
}

double FrictionSection::mass(const Scenario& s) const {
  return name == "friction" ? s.mass : s.two_mass.load_mass;
}

const std::vector<FrictionSection>& friction_sections() {
  static const std::vector<FrictionSection> sections = {
      {"friction", &Scenario::friction_model, &Scenario::friction_parameters,
       &Scenario::zero_speed},
      {"load_friction", &Scenario::load_friction_model, &Scenario::load_friction_parameters,
       &Scenario::load_zero_speed}};
  return sections;
}

const FrictionSection* friction_section_of(const std::string& key) {
  const std::string head = key.substr(0, key.find('.'));
  for (const FrictionSection& section : friction_sections())
    if (section.name == head) return &section;
  return nullptr;
}

const std::map<std::string, friction::ParameterSpec>& friction_keys() {
  static const std::map<std::string, friction::ParameterSpec> keys = [] {
    std::map<std::string, friction::ParameterSpec> k;
    for (const FrictionSection& section : friction_sections())
      for (const auto& model : friction::all_models())
        for (const auto& spec : model.parameters) k.emplace(section.name + "." + spec.key, spec);
    return k;
  }();
  return keys;
}

const std::map<std::string, std::string>& friction_aliases() {
  static const std::map<std::string, std::string> aliases = [] {
    std::map<std::string, std::string> a;
    for (const auto& [key, spec] : friction_keys())
      for (const std::string& alias : spec.aliases)
        a.emplace(key.substr(0, key.find('.') + 1) + alias, key);
    return a;
  }();
  return aliases;
}

// ", also friction.sigma2" for a key the literature names otherwise
std::string also_named(const std::string& key, const friction::ParameterSpec& spec) {
  std::string names;
  for (const std::string& alias : spec.aliases)
    names += ", also " + key.substr(0, key.find('.') + 1) + alias;
  return names;
}

std::vector<KeyInfo> all_keys() {
  std::vector<KeyInfo> keys;
  const Scenario defaults;
  for (const Binding& b : bindings()) {
    keys.push_back({b.key, b.show(defaults), b.unit, b.meaning});
    for (const FrictionSection& section : friction_sections()) {
      if (b.key != parameters_follow(section)) continue;
      for (const auto& [key, spec] : friction_keys())
        if (friction_section_of(key) == &section)
          keys.push_back({key, util::shortest_decimal(spec.default_value), spec.unit,
                          spec.meaning + " (" + models_using(key) + also_named(key, spec) +
                              "); a number or an expression in t"});
    }
  }
  return keys;
}

std::string resolved_ini(const Scenario& s) {
  std::ostringstream out;
  if (!s.rig_file.empty())
    out << "# rig " << s.rig_file.lexically_normal().string() << ": its keys are inline\n";
  std::string section;
  const auto emit = [&](const std::string& key, const std::string& value) {
    const std::string head = key.substr(0, key.find('.'));
    if (head != section) {
      out << (section.empty() ? "" : "\n") << "[" << head << "]\n";
      section = head;
    }
    if (!value.empty()) out << key.substr(key.find('.') + 1) << " = " << value << "\n";
  };
  for (const Binding& b : bindings()) {
    emit(b.key, b.show(s));
    for (const FrictionSection& part : friction_sections()) {
      if (b.key != parameters_follow(part)) continue;
      const auto& given = s.*part.parameters;
      for (const auto& spec : friction::find_model(s.*part.model)->parameters) {
        const auto it = given.find(spec.key);
        emit(part.name + "." + spec.key,
             it != given.end() ? it->second : util::shortest_decimal(spec.default_value));
      }
    }
  }
  return out.str();
}

}  // namespace sliderlab::scenario
