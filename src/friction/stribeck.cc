// Stribeck (2.5, corrected): F = (a_c + (F_s - a_c) e^{-|v/v_s|^delta}) sgn(v) + F_v v;
// break-away F(0+) = F_s. delta = 1 is (2.5); delta = 2 is LuGre's steady state (2.10).
#include <cmath>

#include "friction/registry.h"

namespace sliderlab::friction {
namespace {

class StribeckLaw final : public StaticFrictionLaw {
 public:
  StribeckLaw(Coefficient a_c, Coefficient f_s, Coefficient v_s, Coefficient f_v, Coefficient delta)
      : a_c_(std::move(a_c)),
        f_s_(std::move(f_s)),
        v_s_(std::move(v_s)),
        f_v_(std::move(f_v)),
        delta_(std::move(delta)) {}
  double kinetic(double v, double t) const override {
    const double a_c = a_c_(t);
    const double delta = delta_(t);
    // v_s = 0 gives |v/v_s| = inf: no Stribeck term
    const double ratio = std::abs(v / v_s_(t));
    const double shape = delta == 1.0 ? ratio : std::pow(ratio, delta);
    return std::copysign(a_c + (f_s_(t) - a_c) * std::exp(-shape), v) + f_v_(t) * v;
  }
  double breakaway(double t) const override { return f_s_(t); }

 private:
  Coefficient a_c_, f_s_, v_s_, f_v_, delta_;
};

}  // namespace

ModelInfo stribeck_model_info() {
  return {"stribeck",
          "Stribeck (2.5): F = (a_c + (F_s - a_c) exp(-|v/v_s|^delta)) sgn(v) + F_v v",
          {shared_parameter("a_c"), shared_parameter("F_s"), shared_parameter("v_s"),
           shared_parameter("F_v"), shared_parameter("delta")},
          true,
          [](const ParameterValues& p, ZeroSpeedMode mode) -> std::unique_ptr<FrictionModel> {
            return std::make_unique<StaticFriction>(
                std::make_unique<StribeckLaw>(p.at("a_c"), p.at("F_s"), p.at("v_s"), p.at("F_v"),
                                              p.at("delta")),
                mode);
          }};
}

}  // namespace sliderlab::friction
