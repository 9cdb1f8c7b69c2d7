// Coulomb + stiction (2.3, corrected): at rest friction holds |F_a| < F_s, breaks away at
// F_s sgn(F_a); sliding, F = a_c sgn(v). The rest branch is the stick mode's rule, so in
// naive mode this is plain Coulomb with sgn(0) = 0.
#include <cmath>

#include "friction/registry.h"

namespace sliderlab::friction {
namespace {

class StictionLaw final : public StaticFrictionLaw {
 public:
  StictionLaw(Coefficient a_c, Coefficient f_s) : a_c_(std::move(a_c)), f_s_(std::move(f_s)) {}
  double kinetic(double v, double t) const override { return std::copysign(a_c_(t), v); }
  double breakaway(double t) const override { return f_s_(t); }

 private:
  Coefficient a_c_, f_s_;
};

}  // namespace

ModelInfo stiction_model_info() {
  return {"stiction",
          "Coulomb + stiction (2.3): F = F_a at rest up to F_s, else a_c sgn(v)",
          {shared_parameter("a_c"), shared_parameter("F_s")},
          true,
          [](const ParameterValues& p, ZeroSpeedMode mode) -> std::unique_ptr<FrictionModel> {
            return std::make_unique<StaticFriction>(
                std::make_unique<StictionLaw>(p.at("a_c"), p.at("F_s")), mode);
          }};
}

}  // namespace sliderlab::friction
