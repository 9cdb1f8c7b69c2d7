// g(v) = k (v atan v - log(1 + v^2)/2), g'(v) = k atan v (thesis section 3.2).
#include <cmath>

#include "control/observer_function.h"

namespace sliderlab::control {
namespace {

class Atan final : public ObserverFunction {
 public:
  explicit Atan(double k) : k_(k) {}
  double g(double v) const override { return k_ * (v * std::atan(v) - 0.5 * std::log1p(v * v)); }
  double dg(double v) const override { return k_ * std::atan(v); }

 private:
  double k_;
};

}  // namespace

ObserverFunctionInfo atan_observer_function() {
  return {"atan", "k (v atan v - log(1 + v^2)/2)", {"k"}, [](const ObserverFunctionParameters& p) {
            return std::make_unique<Atan>(p.k);
          }};
}

}  // namespace sliderlab::control
