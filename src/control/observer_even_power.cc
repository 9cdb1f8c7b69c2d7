// g(v) = k v^{2n}, g'(v) = 2 n k v^{2n-1} (thesis section 3.2), for real n > 0 read
// as |v|^{2n} so that non-integer n stays real.
#include <cmath>

#include "control/observer_function.h"

namespace sliderlab::control {
namespace {

class EvenPower final : public ObserverFunction {
 public:
  EvenPower(double k, double n) : k_(k), n_(n) {}
  double g(double v) const override { return k_ * std::pow(std::abs(v), 2.0 * n_); }
  double dg(double v) const override {
    if (v == 0.0) return 0.0;
    return std::copysign(2.0 * n_ * k_ * std::pow(std::abs(v), 2.0 * n_ - 1.0), v);
  }

 private:
  double k_, n_;
};

}  // namespace

ObserverFunctionInfo even_power_observer_function() {
  return {"even_power", "k v^(2n)", {"k", "n"}, [](const ObserverFunctionParameters& p) {
            return std::make_unique<EvenPower>(p.k, p.n);
          }};
}

}  // namespace sliderlab::control
