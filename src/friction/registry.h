// Friction models by name, each with its parameters (key, default, unit, meaning).
//
// A model is one file defining `ModelInfo <name>_model_info()` plus one line naming it in
// the SLIDERLAB_FRICTION_MODELS list of registry.cc.
#pragma once

#include <functional>
#include <limits>
#include <map>
#include <memory>
#include <string>
#include <vector>

#include "friction/coefficient.h"
#include "friction/friction_model.h"
#include "util/named_registry.h"

namespace sliderlab::friction {

struct ParameterSpec {
  std::string key;  // under [friction], e.g. "a_c"
  double default_value = 0;
  std::string unit;
  std::string meaning;
  double minimum = -std::numeric_limits<double>::infinity();  // allowed range of a constant
  // the literature's other names for it (friction.sigma2 is LuGre's sigma_2, i.e. F_v)
  std::vector<std::string> aliases = {};
};

// Parameter values of one model; missing keys take the spec's default.
class ParameterValues {
 public:
  void set(const std::string& key, Coefficient value) { values_[key] = std::move(value); }
  bool has(const std::string& key) const { return values_.count(key) > 0; }
  const Coefficient& at(const std::string& key) const { return values_.at(key); }

 private:
  std::map<std::string, Coefficient> values_;
};

struct ModelInfo {
  std::string name;
  std::string summary;  // one line, with the thesis equation
  std::vector<ParameterSpec> parameters;
  bool static_law = true;  // false for models with their own state (no zero-speed mode)
  std::function<std::unique_ptr<FrictionModel>(const ParameterValues&, ZeroSpeedMode)> make;
};

// The spec of a key several models share, defined once so it means the same (and has the
// same unit and default) in every model: a_c, F_s, F_v, v_s, delta, sigma0, sigma1, i.
// Each carries the names the literature gives it (LuGre's F_c, sigma2; Dahl's alpha).
// Throws std::out_of_range for any other key.
ParameterSpec shared_parameter(const std::string& key);

// Checks a value against its spec; throws std::invalid_argument naming the key. A constant
// must be >= spec.minimum. An expression is evaluated at every tick time a run of tick dt
// (s) up to t_end (s) evaluates it, t = 0, dt, 2 dt, ... < t_end (at most 10^7 samples,
// evenly spread beyond that), and every sample must be finite and >= spec.minimum.
void check_parameter(const ParameterSpec& spec, const Coefficient& value, double t_end, double dt);

// every model in registration order; the three below read it
const util::NamedRegistry<ModelInfo>& models();
const std::vector<ModelInfo>& all_models();
const ModelInfo* find_model(const std::string& name);  // nullptr when unknown
std::string model_names();                             // "none | coulomb | ..."

// Fills defaults for missing keys and builds the model; the caller has validated keys.
std::unique_ptr<FrictionModel> make_model(const ModelInfo& info, ParameterValues values,
                                          ZeroSpeedMode mode);

}  // namespace sliderlab::friction
