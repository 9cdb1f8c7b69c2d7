#include "friction/registry.h"

#include <algorithm>
#include <cmath>
#include <stdexcept>

namespace sliderlab::friction {

// One registration line per model: its file defines ModelInfo <name>_model_info().
#define SLIDERLAB_FRICTION_MODELS(X) \
  X(none_model_info)                 \
  X(coulomb_model_info)              \
  X(coulomb_viscous_model_info)      \
  X(stiction_model_info)             \
  X(stribeck_model_info)             \
  X(thesis_model_info)               \
  X(dahl_model_info)                 \
  X(dahl_general_model_info)         \
  X(lugre_model_info)

SLIDERLAB_NAMED_REGISTRY(ModelInfo, SLIDERLAB_FRICTION_MODELS, models)

ParameterSpec shared_parameter(const std::string& key) {
  // defaults follow the thesis rig (4.1): b1 = 5, b1 + b2 = 6, b3 = 1, lambda = 1
  static const std::map<std::string, ParameterSpec> specs = {
      {"a_c", {"a_c", 5.0, "N", "Coulomb (kinetic) friction level", 0.0, {"F_c"}}},
      {"F_s", {"F_s", 6.0, "N", "static friction level, the break-away force at rest", 0.0}},
      // sigma2 in LuGre (Canudas de Wit et al. 1995): F = sigma0 z + sigma1 dz/dt + sigma2 v
      {"F_v", {"F_v", 1.0, "N s/m", "viscous friction coefficient", 0.0, {"sigma2"}}},
      {"v_s", {"v_s", 1.0, "m/s", "Stribeck velocity", 0.0}},
      {"delta", {"delta", 1.0, "1", "Stribeck shape exponent, exp(-|v/v_s|^delta)", 0.0}},
      {"sigma0", {"sigma0", 1e5, "N/m", "contact stiffness at rest (pre-sliding dF/dx)", 0.0}},
      // about 0.7 of critical damping for a 5 kg body on sigma0 = 1e5 N/m
      {"sigma1", {"sigma1", 1e3, "N s/m", "bristle damping", 0.0}},
      {"i", {"i", 1.0, "1", "Dahl exponent of (2.6); 1 gives (2.7)", 0.0, {"alpha"}}},
  };
  return specs.at(key);
}

void check_parameter(const ParameterSpec& spec, const Coefficient& value, double t_end, double dt) {
  const auto fail = [&](const std::string& why) {
    throw std::invalid_argument("friction." + spec.key + " = '" + value.text() + "': " + why);
  };
  const auto check = [&](double x, double t) {
    // the time is formatted only for the message: a passing sample costs no string
    const auto at = [&] {
      return value.is_constant() ? std::string() : " at t = " + std::to_string(t) + " s";
    };
    if (!std::isfinite(x)) fail("not finite" + at());
    if (x < spec.minimum)
      fail(std::to_string(x) + " " + spec.unit + at() + " is below the minimum " +
           std::to_string(spec.minimum) + " " + spec.unit);
  };
  if (value.is_constant()) return check(value(0.0), 0.0);
  if (!(dt > 0) || !(t_end >= 0)) throw std::invalid_argument("check_parameter: bad dt or t_end");
  constexpr double kMaxSamples = 1e7;
  const double ticks = std::max(1.0, std::ceil(t_end / dt));
  const double step = ticks > kMaxSamples ? t_end / kMaxSamples : dt;
  const auto samples = static_cast<long>(std::min(ticks, kMaxSamples));
  for (long k = 0; k < samples; ++k)
    check(value(static_cast<double>(k) * step), static_cast<double>(k) * step);
}

const std::vector<ModelInfo>& all_models() {
  return models().entries();
}
const ModelInfo* find_model(const std::string& name) {
  return models().find(name);
}
std::string model_names() {
  return models().names();
}

std::unique_ptr<FrictionModel> make_model(const ModelInfo& info, ParameterValues values,
                                          ZeroSpeedMode mode) {
  for (const ParameterSpec& spec : info.parameters)
    if (!values.has(spec.key)) values.set(spec.key, Coefficient(spec.default_value));
  return info.make(values, mode);
}

}  // namespace sliderlab::friction
