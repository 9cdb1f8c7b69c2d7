// Friedland-Park (3.8)-(3.9): g(v) = k |v|^mu, g'(v) = k mu |v|^{mu-1} sgn(v).
#include <cmath>

#include "control/observer_function.h"

namespace sliderlab::control {
namespace {

class Power final : public ObserverFunction {
 public:
  Power(double k, double mu) : k_(k), mu_(mu) {}
  double g(double v) const override { return k_ * std::pow(std::abs(v), mu_); }
  double dg(double v) const override {
    if (v == 0.0) return 0.0;
    return std::copysign(k_ * mu_ * std::pow(std::abs(v), mu_ - 1.0), v);
  }

 private:
  double k_, mu_;
};

}  // namespace

ObserverFunctionInfo power_observer_function() {
  return {
      "power", "k |v|^mu (Friedland-Park)", {"k", "mu"}, [](const ObserverFunctionParameters& p) {
        return std::make_unique<Power>(p.k, p.mu);
      }};
}

}  // namespace sliderlab::control
