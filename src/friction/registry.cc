#include "friction/registry.h"

namespace sliderlab::friction {

// One line per model: its file defines <name>_model_info().
#define SLIDERLAB_FRICTION_MODELS(X) \
  X(none)                            \
  X(coulomb)                         \
  X(thesis)

#define SLIDERLAB_DECLARE(name) ModelInfo name##_model_info();
SLIDERLAB_FRICTION_MODELS(SLIDERLAB_DECLARE)
#undef SLIDERLAB_DECLARE

const std::vector<ModelInfo>& all_models() {
#define SLIDERLAB_ENTRY(name) name##_model_info(),
  static const std::vector<ModelInfo> models = {SLIDERLAB_FRICTION_MODELS(SLIDERLAB_ENTRY)};
#undef SLIDERLAB_ENTRY
  return models;
}

const ModelInfo* find_model(const std::string& name) {
  for (const ModelInfo& info : all_models())
    if (info.name == name) return &info;
  return nullptr;
}

std::string model_names() {
  std::string names;
  for (const ModelInfo& info : all_models()) names += (names.empty() ? "" : " | ") + info.name;
  return names;
}

std::unique_ptr<FrictionModel> make_model(const ModelInfo& info, ParameterValues values,
                                          ZeroSpeedMode mode) {
  for (const ParameterSpec& spec : info.parameters)
    if (!values.has(spec.key)) values.set(spec.key, Coefficient(spec.default_value));
  return info.make(values, mode);
}

}  // namespace sliderlab::friction
