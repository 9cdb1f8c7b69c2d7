// The observer's estimation function g(v) and its derivative (thesis section 3.2).
//
// Stable error dynamics need g'(v) sgn(v) >= 0: g' lies in the first and third quadrants.
// A function is one file defining `ObserverFunctionInfo <name>_observer_function()` plus
// one line naming it in the SLIDERLAB_OBSERVER_FUNCTIONS list of observer_function.cc.
#pragma once

#include <functional>
#include <memory>
#include <string>
#include <vector>

#include "util/named_registry.h"

namespace sliderlab::control {

class ObserverFunction {
 public:
  virtual ~ObserverFunction() = default;
  virtual double g(double v) const = 0;
  virtual double dg(double v) const = 0;  // g'(v)
};

struct ObserverFunctionParameters {
  double k = 5.0;   // gain
  double mu = 1.2;  // exponent of the power law |v|^mu
  double n = 1.0;   // half exponent of the even power v^{2n}
};

struct ObserverFunctionInfo {
  std::string name;
  std::string formula;            // "k |v|^mu"
  std::vector<std::string> uses;  // which of k, mu, n it reads
  std::function<std::unique_ptr<ObserverFunction>(const ObserverFunctionParameters&)> make;
};

// every function in registration order; the three below read it
const util::NamedRegistry<ObserverFunctionInfo>& observer_functions();
const std::vector<ObserverFunctionInfo>& all_observer_functions();
const ObserverFunctionInfo* find_observer_function(const std::string& name);
std::string observer_function_names();

}  // namespace sliderlab::control
