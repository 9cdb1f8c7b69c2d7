#include "control/observer_function.h"

namespace sliderlab::control {

// One line per function: its file defines <name>_observer_function().
#define SLIDERLAB_OBSERVER_FUNCTIONS(X) \
  X(power)                              \
  X(logcosh)                            \
  X(atan)                               \
  X(even_power)

#define SLIDERLAB_DECLARE(name) ObserverFunctionInfo name##_observer_function();
SLIDERLAB_OBSERVER_FUNCTIONS(SLIDERLAB_DECLARE)
#undef SLIDERLAB_DECLARE

const std::vector<ObserverFunctionInfo>& all_observer_functions() {
#define SLIDERLAB_ENTRY(name) name##_observer_function(),
  static const std::vector<ObserverFunctionInfo> functions = {
      SLIDERLAB_OBSERVER_FUNCTIONS(SLIDERLAB_ENTRY)};
#undef SLIDERLAB_ENTRY
  return functions;
}

const ObserverFunctionInfo* find_observer_function(const std::string& name) {
  for (const auto& info : all_observer_functions())
    if (info.name == name) return &info;
  return nullptr;
}

std::string observer_function_names() {
  std::string names;
  for (const auto& info : all_observer_functions())
    names += (names.empty() ? "" : " | ") + info.name;
  return names;
}

}  // namespace sliderlab::control
