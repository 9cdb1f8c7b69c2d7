#include "control/observer_function.h"

namespace sliderlab::control {

// One registration line per function: its file defines
// ObserverFunctionInfo <name>_observer_function().
#define SLIDERLAB_OBSERVER_FUNCTIONS(X) \
  X(power_observer_function)            \
  X(logcosh_observer_function)          \
  X(atan_observer_function)             \
  X(even_power_observer_function)

SLIDERLAB_NAMED_REGISTRY(ObserverFunctionInfo, SLIDERLAB_OBSERVER_FUNCTIONS, observer_functions)

const std::vector<ObserverFunctionInfo>& all_observer_functions() {
  return observer_functions().entries();
}
const ObserverFunctionInfo* find_observer_function(const std::string& name) {
  return observer_functions().find(name);
}
std::string observer_function_names() {
  return observer_functions().names();
}

}  // namespace sliderlab::control
