// g(v) = k log cosh v, g'(v) = k tanh v (thesis section 4.6).
#include <cmath>

#include "control/observer_function.h"

namespace sliderlab::control {
namespace {

class LogCosh final : public ObserverFunction {
 public:
  explicit LogCosh(double k) : k_(k) {}
  // log cosh v = |v| + log1p(e^{-2|v|}) - log 2, without overflow at large |v|
  double g(double v) const override {
    const double a = std::abs(v);
    return k_ * (a + std::log1p(std::exp(-2.0 * a)) - std::log(2.0));
  }
  double dg(double v) const override { return k_ * std::tanh(v); }

 private:
  double k_;
};

}  // namespace

ObserverFunctionInfo logcosh_observer_function() {
  return {"logcosh", "k log(cosh v)", {"k"}, [](const ObserverFunctionParameters& p) {
            return std::make_unique<LogCosh>(p.k);
          }};
}

}  // namespace sliderlab::control
