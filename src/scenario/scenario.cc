#include "scenario/scenario.h"

#include <algorithm>
#include <boost/program_options.hpp>
#include <charconv>
#include <cmath>
#include <fstream>
#include <functional>
#include <set>
#include <sstream>

#include "control/design.h"
#include "control/feedback_loop.h"
#include "control/fixed_compensation.h"
#include "control/friction_observer.h"
#include "control/observer_function.h"
#include "control/smith_position.h"
#include "control/smith_velocity.h"
#include "scenario/loop_models.h"
#include "util/decimal.h"

namespace sliderlab::scenario {
namespace po = boost::program_options;

namespace {

// where each key's value came from, for error messages
class Sources {
 public:
  // sources are noted in precedence order, highest first
  void note(const std::string& key, const std::string& source) {
    if (std::find(order_.begin(), order_.end(), source) == order_.end()) order_.push_back(source);
    sources_.emplace(key, source);
  }
  // 0 for the highest-precedence source; defaults rank last
  size_t rank(const std::string& key) const {
    const auto it = std::find(order_.begin(), order_.end(), of(key));
    return static_cast<size_t>(it - order_.begin());
  }
  std::string of(const std::string& key) const {
    const auto it = sources_.find(key);
    return it == sources_.end() ? "default" : it->second;
  }
  bool given(const std::string& key) const { return sources_.count(key) > 0; }

 private:
  std::map<std::string, std::string> sources_;
  std::vector<std::string> order_;
};

[[noreturn]] void fail(const Sources& sources, const std::string& key, const std::string& what) {
  throw ScenarioError(sources.of(key) + ": " + key + ": " + what);
}

double parse_number(const std::string& text, const std::string& key, const Sources& sources) {
  double value = 0;
  const char* begin = text.data();
  const char* end = begin + text.size();
  if (!text.empty() && *begin == '+') ++begin;
  const auto result = std::from_chars(begin, end, value);
  if (text.empty() || result.ec != std::errc() || result.ptr != end)
    fail(sources, key, "'" + text + "' is not a number");
  if (!std::isfinite(value)) fail(sources, key, "'" + text + "' is not a finite number");
  return value;
}

bool parse_flag(const std::string& text, const std::string& key, const Sources& sources) {
  if (text == "true" || text == "on" || text == "yes" || text == "1") return true;
  if (text == "false" || text == "off" || text == "no" || text == "0") return false;
  fail(sources, key, "'" + text + "' is not true or false");
}

enum class Kind { number, optional_number, text, flag };

// One key bound to a Scenario field; defaults come from the field's initialiser.
struct Binding {
  std::string key;
  Kind kind;
  std::string unit;
  std::string meaning;
  std::function<void(Scenario&, const std::string&, const Sources&)> assign;
  std::function<std::string(const Scenario&)> show;
};

// How a value of each type is read from text and shown again.
template <typename T>
struct Codec;
template <>
struct Codec<double> {
  static constexpr Kind kind = Kind::number;
  static double parse(const std::string& t, const std::string& k, const Sources& s) {
    return parse_number(t, k, s);
  }
  static std::string show(double x) { return util::shortest_decimal(x); }
};
template <>
struct Codec<std::optional<double>> {
  static constexpr Kind kind = Kind::optional_number;
  static double parse(const std::string& t, const std::string& k, const Sources& s) {
    return parse_number(t, k, s);
  }
  static std::string show(const std::optional<double>& x) {
    return x ? util::shortest_decimal(*x) : std::string();
  }
};
template <>
struct Codec<std::string> {
  static constexpr Kind kind = Kind::text;
  static std::string parse(const std::string& t, const std::string&, const Sources&) { return t; }
  static std::string show(const std::string& x) { return x; }
};
template <>
struct Codec<bool> {
  static constexpr Kind kind = Kind::flag;
  static bool parse(const std::string& t, const std::string& k, const Sources& s) {
    return parse_flag(t, k, s);
  }
  static std::string show(bool x) { return x ? "true" : "false"; }
};

// A key bound to the field that `access` reaches in a scenario.
template <typename T, typename Access>
Binding bind(std::string key, Access access, std::string unit, std::string meaning) {
  auto k = key;
  return {std::move(key), Codec<T>::kind, std::move(unit), std::move(meaning),
          [access, k](Scenario& s, const std::string& text, const Sources& src) {
            access(s) = Codec<T>::parse(text, k, src);
          },
          // reading only: the accessor is shared with assign
          [access](const Scenario& s) { return Codec<T>::show(access(const_cast<Scenario&>(s))); }};
}

template <typename T>
Binding field(std::string key, T Scenario::*member, std::string unit, std::string meaning) {
  return bind<T>(
      std::move(key), [member](Scenario& s) -> T& { return s.*member; }, std::move(unit),
      std::move(meaning));
}

template <typename Part, typename T>
Binding field(std::string key, Part Scenario::*part, T Part::*member, std::string unit,
              std::string meaning) {
  return bind<T>(
      std::move(key), [part, member](Scenario& s) -> T& { return s.*part.*member; },
      std::move(unit), std::move(meaning));
}

void add_signal(std::vector<Binding>& b, const std::string& section,
                sim::SignalSpec Scenario::*signal, const std::string& unit,
                const std::string& what) {
  using S = sim::SignalSpec;
  b.push_back(
      field(section + ".shape", signal, &S::shape, "", what + ": " + sim::Signal::shapes()));
  b.push_back(field(section + ".amplitude", signal, &S::amplitude, unit, "amplitude"));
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
                    "double closed-loop pole at s = -K (pole placement)"));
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

const std::vector<Binding>& bindings() {
  static const std::vector<Binding> all = [] {
    std::vector<Binding> b;
    b.push_back(field("scenario.name", &Scenario::name, "", "short name, used for output folders"));
    b.push_back(
        field("scenario.description", &Scenario::description, "", "one line on the experiment"));
    b.push_back({"scenario.rig", Kind::text, "path",
                 "rig file ([plant], [friction]), relative to the scenario file", nullptr,
                 [](const Scenario& s) { return s.rig_file.string(); }});
    b.push_back(field("scenario.duration", &Scenario::duration, "s", "simulated time"));
    b.push_back(field("scenario.dt", &Scenario::dt, "s", "tick of physics and controllers"));
    b.push_back(field("plant.mass", &Scenario::mass, "kg", "mass M of the slider"));
    b.push_back(field("plant.delay", &Scenario::delay, "s",
                      "actuator transport delay Td (a whole number of ticks)"));
    b.push_back(field("plant.gravity", &Scenario::gravity, "m/s^2",
                      "gravity, for the normal load M g of friction.given_as = coefficient"));
    b.push_back(field("friction.model", &Scenario::friction_model, "",
                      "friction model: " + friction::model_names()));
    b.push_back(field("friction.zero_speed", &Scenario::zero_speed, "",
                      "static models at v = 0: naive (sgn(0) = 0, as the thesis) | stick"));
    b.push_back(field("friction.given_as", &Scenario::friction_given_as, "",
                      "force (parameters in N) | coefficient (force-like parameters per newton "
                      "of normal load M g: F = mu N)"));
    b.push_back(field("controller.type", &Scenario::controller_type, "",
                      "smith (Smith-predictor cascade) | p-p | pi-pi (classical baselines) | "
                      "open_loop (the [drive] force)"));
    b.push_back(field("controller.mode", &Scenario::control_mode, "",
                      "position (both loops) | velocity (velocity loop only)"));
    b.push_back(field("controller.model_mass", &Scenario::model_mass, "kg",
                      "the controller's model of M (default: plant.mass)"));
    b.push_back(field("controller.model_delay", &Scenario::model_delay, "s",
                      "the controller's model of Td (default: plant.delay)"));
    add_loop(b, "velocity_loop", &Scenario::velocity_loop, "velocity loop", false);
    add_loop(b, "position_loop", &Scenario::position_loop, "position loop", true);
    b.push_back(field("observer.enabled", &Scenario::observer_enabled, "",
                      "estimate friction and cancel it"));
    b.push_back(field("observer.type", &Scenario::observer_type, "",
                      "adaptive (the observer) | fixed (identified law, section 4.10)"));
    b.push_back(field("observer.fixed_error", &Scenario::fixed_error, "",
                      "fixed compensation's relative identification error (0.2 = +20 %)"));
    b.push_back(field("observer.function", &Scenario::observer_function, "",
                      "g(v): " + control::observer_function_names()));
    b.push_back(field("observer.k", &Scenario::observer_k, "N s/m (power: N s^mu/m^mu)",
                      "observer gain k"));
    b.push_back(field("observer.mu", &Scenario::observer_mu, "", "exponent mu of k |v|^mu"));
    b.push_back(field("observer.n", &Scenario::observer_n, "", "half exponent n of k v^(2n)"));
    b.push_back(field("observer.input", &Scenario::observer_input, "",
                      "force the observer integrates: delayed (u(t-Td), modified) | undelayed"));
    b.push_back(field("observer.compensation", &Scenario::compensation, "",
                      "where F_hat acts: command (with u, through the delay) | actuator"));
    b.push_back(field("observer.initial_estimate", &Scenario::observer_initial_estimate, "N",
                      "a_hat at t = 0"));
    add_signal(b, "position_reference", &Scenario::position_reference, "m", "position demand r_p");
    add_signal(b, "velocity_reference", &Scenario::velocity_reference, "m/s",
               "velocity demand r_v");
    add_signal(b, "disturbance", &Scenario::disturbance, "N", "disturbance force d");
    using D = sim::DriveSpec;
    b.push_back(field("drive.signal", &Scenario::drive, &D::signal, "",
                      "open-loop force: " + sim::OpenLoopDrive::signals()));
    b.push_back(field("drive.amplitude", &Scenario::drive, &D::amplitude, "N",
                      "constant level, ramp start level, sine amplitude"));
    b.push_back(field("drive.rate", &Scenario::drive, &D::rate, "N/s", "ramp rate"));
    b.push_back(
        field("drive.frequency", &Scenario::drive, &D::frequency, "rad/s", "sine frequency"));
    b.push_back(field("drive.start", &Scenario::drive, &D::start, "s",
                      "the drive is zero before this time"));
    b.push_back(field("initial.position", &Scenario::initial_position, "m", "p at t = 0"));
    b.push_back(field("initial.velocity", &Scenario::initial_velocity, "m/s", "v at t = 0"));
    b.push_back(field("limits.max_position", &Scenario::max_position, "m",
                      "|p| beyond this stops the run as diverged"));
    b.push_back(field("limits.max_velocity", &Scenario::max_velocity, "m/s",
                      "|v| beyond this stops the run as diverged"));
    return b;
  }();
  return all;
}

// friction keys: the union over models; a key means the same in every model using it
std::map<std::string, friction::ParameterSpec> friction_keys() {
  std::map<std::string, friction::ParameterSpec> keys;
  for (const auto& model : friction::all_models())
    for (const auto& spec : model.parameters) keys.emplace("friction." + spec.key, spec);
  return keys;
}

// one instance for the program: parsed options keep a pointer to it
const po::options_description& description() {
  static const po::options_description d = [] {
    po::options_description all;
    for (const Binding& b : bindings()) all.add_options()(b.key.c_str(), po::value<std::string>());
    for (const auto& [key, spec] : friction_keys())
      all.add_options()(key.c_str(), po::value<std::string>());
    return all;
  }();
  return d;
}

size_t edit_distance(const std::string& a, const std::string& b) {
  std::vector<size_t> row(b.size() + 1);
  for (size_t j = 0; j <= b.size(); ++j) row[j] = j;
  for (size_t i = 1; i <= a.size(); ++i) {
    size_t diagonal = row[0];
    row[0] = i;
    for (size_t j = 1; j <= b.size(); ++j) {
      const size_t up = row[j];
      row[j] = std::min({row[j] + 1, row[j - 1] + 1, diagonal + (a[i - 1] != b[j - 1])});
      diagonal = up;
    }
  }
  return row[b.size()];
}

std::string unknown_key_message(std::string key) {
  while (!key.empty() && key.front() == '-') key.erase(key.begin());
  key = key.substr(0, key.find('='));
  std::string best;
  size_t best_distance = 4;
  for (const auto& info : all_keys()) {
    const size_t distance = edit_distance(key, info.key);
    if (distance < best_distance) best_distance = distance, best = info.key;
  }
  return "unknown key '" + key + "'" + (best.empty() ? "" : " (did you mean '" + best + "'?)");
}

// an error quoting a binary file stays one readable line
std::string printable(std::string text) {
  for (char& c : text)
    if (static_cast<unsigned char>(c) < 0x20 || static_cast<unsigned char>(c) == 0x7f) c = '?';
  return text;
}

// parses one source, remembering which keys it gave
po::parsed_options parse_source(const std::string& source, std::istream* file,
                                const std::vector<std::string>* args, Sources& sources) {
  const po::options_description& d = description();
  try {
    po::parsed_options parsed = file ? po::parse_config_file(*file, d, false)
                                     : po::command_line_parser(*args)
                                           .options(d)
                                           .style(po::command_line_style::default_style &
                                                  ~po::command_line_style::allow_guessing)
                                           .run();
    std::set<std::string> seen;
    for (const auto& option : parsed.options) {
      if (!option.position_key && option.string_key.empty()) continue;
      if (option.position_key >= 0)
        throw ScenarioError(source + ": unexpected argument '" +
                            (option.value.empty() ? "" : option.value.front()) + "'");
      if (!seen.insert(option.string_key).second)
        throw ScenarioError(source + ": " + option.string_key + ": given more than once");
      sources.note(option.string_key, source);
    }
    return parsed;
  } catch (const po::unknown_option& e) {
    throw ScenarioError(source + ": " + unknown_key_message(e.get_option_name()));
  } catch (const po::error& e) {
    throw ScenarioError(source + ": " + printable(e.what()));
  }
}

// opens a file to parse; a folder opens as an empty stream, so it is refused by name
std::ifstream open_file(const std::filesystem::path& path, const std::string& what) {
  std::error_code error;
  if (std::filesystem::is_directory(path, error))
    throw ScenarioError(path.string() + ": is a folder, not a " + what + " file");
  std::ifstream in(path);
  if (!in) throw ScenarioError(path.string() + ": cannot open " + what + " file");
  return in;
}

po::parsed_options parse_file(const std::filesystem::path& path, const std::string& what,
                              Sources& sources) {
  std::ifstream in = open_file(path, what);
  return parse_source(path.string(), &in, nullptr, sources);
}

std::vector<std::string> overrides_as_args(const LoadOptions& options) {
  std::vector<std::string> args;
  for (const auto& [key, value] : options.overrides) args.push_back("--" + key + "=" + value);
  return args;
}

void require(bool ok, const Sources& sources, const std::string& key, const std::string& what) {
  if (!ok) fail(sources, key, what);
}

int whole_ticks(double seconds, double dt, const Sources& sources, const std::string& key) {
  const double ticks = seconds / dt;
  const double rounded = std::round(ticks);
  if (std::abs(ticks - rounded) > 1e-9 * std::max(1.0, ticks))
    fail(sources, key,
         util::shortest_decimal(seconds) +
             " s is not a whole number of ticks of dt = " + util::shortest_decimal(dt) + " s");
  return static_cast<int>(rounded);
}

void validate_signal(const sim::SignalSpec& spec, const std::string& section,
                     const Sources& sources) {
  try {
    sim::Signal signal(spec);
  } catch (const std::invalid_argument& e) {
    const std::string what = e.what();
    const std::string key = what.rfind("period", 0) == 0 ? section + ".period" : section + ".shape";
    fail(sources, key, what.substr(what.find(':') + 2));
  }
}

control::LoopDesignSpec loop_spec(const LoopSpec& loop, double delay) {
  control::LoopDesignSpec spec;
  spec.K = loop.K;
  spec.delay = delay;
  spec.objective = control::DesignObjective::parse(loop.objective, loop.wd);
  if (loop.alpha4) spec.q_denominator.push_back(*loop.alpha4);
  if (loop.alpha5) spec.q_denominator.push_back(*loop.alpha5);
  return spec;
}

std::vector<DesignedLoop> design_loops(const Scenario& s, const Sources& sources) {
  const double delay = s.model_delay.value_or(s.delay);
  std::vector<DesignedLoop> loops;
  const auto add = [&](const std::string& loop, const LoopSpec& spec) {
    try {
      DesignedLoop designed{loop, loop_spec(spec, delay), {}};
      designed.design =
          loop == "position" && spec.plant == "velocity_loop"
              ? control::design_position_loop_true_plant(designed.spec, loops.front().design.T0)
              : control::design_loop(designed.spec);
      loops.push_back(std::move(designed));
    } catch (const std::invalid_argument& e) {
      fail(sources, loop + "_loop.objective", e.what());
    }
  };
  add("velocity", s.velocity_loop);
  if (s.control_mode == "position") add("position", s.position_loop);
  return loops;
}

void validate(Scenario& s, const Sources& src) {
  require(s.duration > 0, src, "scenario.duration", "must be > 0");
  require(s.dt > 0, src, "scenario.dt", "must be > 0");
  require(s.dt <= s.duration, src, "scenario.dt", "must not exceed scenario.duration");
  // the trace holds every tick in memory (about 100 bytes each)
  require(s.duration / s.dt <= 1e7, src, "scenario.duration",
          "more than 1e7 ticks of dt; shorten the run or raise dt");
  require(s.mass > 0, src, "plant.mass",
          "must be > 0 (got " + util::shortest_decimal(s.mass) + ")");
  require(s.delay >= 0, src, "plant.delay",
          "must be >= 0 (got " + util::shortest_decimal(s.delay) + ")");
  whole_ticks(s.delay, s.dt, src, "plant.delay");
  if (s.model_mass) require(*s.model_mass > 0, src, "controller.model_mass", "must be > 0");
  if (s.model_delay) {
    require(*s.model_delay >= 0, src, "controller.model_delay", "must be >= 0");
    whole_ticks(*s.model_delay, s.dt, src, "controller.model_delay");
  }

  const friction::ModelInfo* model = friction::find_model(s.friction_model);
  require(model != nullptr, src, "friction.model",
          "unknown model '" + s.friction_model + "' (" + friction::model_names() + ")");
  try {
    friction::parse_zero_speed_mode(s.zero_speed);
  } catch (const std::invalid_argument& e) {
    fail(src, "friction.zero_speed", e.what());
  }
  for (auto it = s.friction_parameters.begin(); it != s.friction_parameters.end();) {
    const auto& [key, value] = *it;
    const auto spec = std::find_if(model->parameters.begin(), model->parameters.end(),
                                   [&](const auto& p) { return p.key == key; });
    if (spec == model->parameters.end()) {
      // a rig's parameters for its own model stay unused when a stronger source
      // switches the model; given alongside the switch, or above it, they are a mistake
      require(src.rank("friction." + key) > src.rank("friction.model"), src, "friction." + key,
              "not a parameter of model '" + model->name + "'");
      it = s.friction_parameters.erase(it);
      continue;
    }
    ++it;
    friction::Coefficient c;
    try {
      c = friction::Coefficient::parse(value);
    } catch (const std::invalid_argument& e) {
      fail(src, "friction." + key, e.what());
    }
    try {
      // an expression is checked at every tick time of the run
      friction::check_parameter(*spec, c, s.duration, s.dt);
    } catch (const std::invalid_argument& e) {
      throw ScenarioError(src.of("friction." + key) + ": " + e.what());
    }
  }
  require(s.friction_given_as == "force" || s.friction_given_as == "coefficient", src,
          "friction.given_as", "'" + s.friction_given_as + "' is not force or coefficient");
  require(s.gravity > 0, src, "plant.gravity", "must be > 0");

  require(s.controller_type == "smith" || s.controller_type == "p-p" ||
              s.controller_type == "pi-pi" || s.controller_type == "open_loop",
          src, "controller.type",
          "unknown controller '" + s.controller_type + "' (smith | p-p | pi-pi | open_loop)");
  try {
    sim::OpenLoopDrive drive(s.drive);
  } catch (const std::invalid_argument& e) {
    fail(src, "drive.signal", e.what());
  }
  require(s.observer_type == "adaptive" || s.observer_type == "fixed", src, "observer.type",
          "'" + s.observer_type + "' is not adaptive or fixed");
  require(s.fixed_error > -1, src, "observer.fixed_error", "must be > -1");
  if (s.observer_enabled && s.observer_type == "fixed")
    require(model->static_law, src, "observer.type",
            "fixed compensation needs a static friction model, not '" + model->name + "'");
  require(s.control_mode == "position" || s.control_mode == "velocity", src, "controller.mode",
          "'" + s.control_mode + "' is not position or velocity");
  require(s.velocity_loop.K > 0, src, "velocity_loop.K", "must be > 0");
  require(s.position_loop.K > 0, src, "position_loop.K", "must be > 0");
  require(s.position_loop.plant == "integrator" || s.position_loop.plant == "velocity_loop", src,
          "position_loop.plant",
          "'" + s.position_loop.plant + "' is not integrator or velocity_loop");
  if (s.controller_type == "smith") design_loops(s, src);

  const auto* function = control::find_observer_function(s.observer_function);
  require(function != nullptr, src, "observer.function",
          "unknown function '" + s.observer_function + "' (" + control::observer_function_names() +
              ")");
  require(s.observer_k > 0, src, "observer.k", "must be > 0");
  require(s.observer_mu > 0, src, "observer.mu", "must be > 0");
  require(s.observer_n > 0, src, "observer.n", "must be > 0");
  require(s.observer_input == "delayed" || s.observer_input == "undelayed", src, "observer.input",
          "'" + s.observer_input + "' is not delayed or undelayed");
  require(s.compensation == "command" || s.compensation == "actuator", src, "observer.compensation",
          "'" + s.compensation + "' is not command or actuator");

  validate_signal(s.position_reference, "position_reference", src);
  validate_signal(s.velocity_reference, "velocity_reference", src);
  validate_signal(s.disturbance, "disturbance", src);
  require(s.max_position > 0, src, "limits.max_position", "must be > 0");
  require(s.max_velocity > 0, src, "limits.max_velocity", "must be > 0");
}

std::string resolved_ini(const Scenario& s) {
  std::ostringstream out;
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
    if (b.key == "friction.given_as") {
      const auto* model = friction::find_model(s.friction_model);
      for (const auto& spec : model->parameters) {
        const auto it = s.friction_parameters.find(spec.key);
        emit("friction." + spec.key, it != s.friction_parameters.end()
                                         ? it->second
                                         : util::shortest_decimal(spec.default_value));
      }
    }
  }
  return out.str();
}

Scenario load_sources(std::istream* scenario_stream, const std::string& scenario_source,
                      const std::filesystem::path& scenario_path, const LoadOptions& options) {
  Sources sources;
  po::variables_map vm;
  const auto overrides = overrides_as_args(options);
  po::store(parse_source(options.overrides_source, nullptr, &overrides, sources), vm);
  po::store(parse_source("command line", nullptr, &options.command_line, sources), vm);
  if (scenario_stream)
    po::store(parse_source(scenario_source, scenario_stream, nullptr, sources), vm);

  Scenario s;
  s.file = scenario_path;
  if (vm.count("scenario.rig")) {
    const std::string rig = vm["scenario.rig"].as<std::string>();
    const bool from_file = sources.of("scenario.rig") == scenario_source;
    const std::filesystem::path base = from_file ? scenario_path.parent_path() : "";
    s.rig_file = base / rig;
    Sources rig_sources;
    const auto parsed = parse_file(s.rig_file, "rig", rig_sources);
    for (const auto& option : parsed.options) {
      const std::string& key = option.string_key;
      if (key.rfind("plant.", 0) != 0 && key.rfind("friction.", 0) != 0)
        throw ScenarioError(s.rig_file.string() + ": " + key +
                            ": a rig file sets only [plant] and [friction] keys");
      sources.note(key, s.rig_file.string());
    }
    po::store(parsed, vm);
  }

  const auto friction = friction_keys();
  for (const auto& [key, value] : vm) {
    const std::string& text_value = value.as<std::string>();
    if (friction.count(key)) {
      s.friction_parameters[key.substr(std::string("friction.").size())] = text_value;
      continue;
    }
    for (const Binding& b : bindings())
      if (b.key == key && b.assign) b.assign(s, text_value, sources);
  }
  validate(s, sources);
  s.resolved_ini = resolved_ini(s);
  return s;
}

}  // namespace

std::vector<KeyInfo> all_keys() {
  std::vector<KeyInfo> keys;
  const Scenario defaults;
  for (const Binding& b : bindings()) {
    keys.push_back({b.key, b.show(defaults), b.unit, b.meaning});
    if (b.key == "friction.given_as") {
      for (const auto& [key, spec] : friction_keys()) {
        std::string used_by;
        for (const auto& model : friction::all_models())
          for (const auto& p : model.parameters)
            if ("friction." + p.key == key) used_by += (used_by.empty() ? "" : ", ") + model.name;
        keys.push_back({key, util::shortest_decimal(spec.default_value), spec.unit,
                        spec.meaning + " (" + used_by + "); a number or an expression in t"});
      }
    }
  }
  return keys;
}

Scenario load(const std::filesystem::path& file, const LoadOptions& options) {
  std::ifstream in = open_file(file, "scenario");
  return load_sources(&in, file.string(), file, options);
}

Scenario load_text(const std::string& ini, const std::string& source_name,
                   const LoadOptions& options) {
  std::istringstream in(ini);
  return load_sources(&in, source_name, std::filesystem::path(source_name), options);
}

std::vector<DesignedLoop> design_loops(const Scenario& scenario) {
  return design_loops(scenario, Sources());
}

std::unique_ptr<friction::FrictionModel> make_friction_model(const Scenario& s,
                                                             friction::ZeroSpeedMode mode) {
  const friction::ModelInfo& model = *friction::find_model(s.friction_model);
  // coefficient form: force-like parameters are per newton of normal load N = M g
  const double normal_load = s.friction_given_as == "coefficient" ? s.mass * s.gravity : 1.0;
  friction::ParameterValues values;
  for (const friction::ParameterSpec& spec : model.parameters) {
    const auto given = s.friction_parameters.find(spec.key);
    const std::string text = given != s.friction_parameters.end()
                                 ? given->second
                                 : util::shortest_decimal(spec.default_value);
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

sim::SimulationSetup build_simulation(const Scenario& s) {
  Sources none;
  sim::SimulationSetup setup;
  setup.rig.mass = s.mass;
  setup.rig.dt = s.dt;
  setup.rig.initial_position = s.initial_position;
  setup.rig.initial_velocity = s.initial_velocity;
  setup.delay_ticks = static_cast<int>(std::lround(s.delay / s.dt));
  setup.duration = s.duration;

  setup.friction = make_friction_model(s, friction::parse_zero_speed_mode(s.zero_speed));

  const double model_mass = s.model_mass.value_or(s.mass);
  const double model_delay = s.model_delay.value_or(s.delay);
  const int model_ticks = static_cast<int>(std::lround(model_delay / s.dt));
  const bool position_mode = s.control_mode == "position";
  std::unique_ptr<control::LoopController> position_controller, velocity_controller;
  if (s.controller_type == "open_loop") {
    setup.controller = std::make_unique<sim::OpenLoopDrive>(s.drive);
  } else if (s.controller_type == "smith") {
    const std::vector<DesignedLoop> loops = design_loops(s, none);
    const control::LoopDesign& velocity = loops.front().design;
    velocity_controller = std::make_unique<control::SmithVelocityController>(
        velocity.C0, model_mass, model_ticks, s.dt);
    if (position_mode)
      position_controller = std::make_unique<control::SmithPositionController>(
          loops.back().design.C0, velocity.T0, model_ticks, s.dt);
  } else {
    velocity_controller = std::make_unique<control::FeedbackLoop>(
        baseline_controller(s, s.velocity_loop), baseline_force_scale(s), s.dt);
    if (position_mode)
      position_controller = std::make_unique<control::FeedbackLoop>(
          baseline_controller(s, s.position_loop), 1.0, s.dt);
  }
  if (!setup.controller)
    setup.controller = std::make_unique<control::Cascade>(std::move(position_controller),
                                                          std::move(velocity_controller));

  if (s.observer_enabled && s.observer_type == "adaptive") {
    control::ObserverFunctionParameters parameters{s.observer_k, s.observer_mu, s.observer_n};
    setup.observer = std::make_unique<control::FrictionObserver>(
        control::find_observer_function(s.observer_function)->make(parameters), model_mass, s.dt,
        s.observer_initial_estimate);
  } else if (s.observer_enabled) {
    // the identified law is the rig's own, built a second time (it holds no state)
    std::shared_ptr<friction::FrictionModel> identified =
        make_friction_model(s, friction::ZeroSpeedMode::naive);
    const auto* law = dynamic_cast<const friction::StaticFriction*>(identified.get());
    setup.observer = std::make_unique<control::FixedCompensation>(
        [identified, law](double v, double t) { return law->law().kinetic(v, t); }, s.fixed_error,
        s.dt);
  }
  setup.compensate = s.observer_enabled;
  setup.placement = s.compensation == "command" ? sim::CompensationPlacement::command
                                                : sim::CompensationPlacement::actuator;
  setup.observer_input =
      s.observer_input == "delayed" ? sim::ObserverInput::delayed : sim::ObserverInput::undelayed;
  // an open-loop drive follows no reference: its metrics measure the displacement
  const bool tracks_position = s.control_mode == "position" && s.controller_type != "open_loop";
  setup.position_reference =
      sim::Signal(tracks_position ? s.position_reference : sim::SignalSpec{});
  setup.velocity_reference = sim::Signal(s.velocity_reference);
  setup.disturbance = sim::Signal(s.disturbance);
  setup.max_position = s.max_position;
  setup.max_velocity = s.max_velocity;
  return setup;
}

}  // namespace sliderlab::scenario
