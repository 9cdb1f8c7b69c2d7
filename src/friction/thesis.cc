// The thesis' simulation model (4.1), with sgn(v) on the whole bracket:
//   F = (b1 + b2 e^{-lambda |v|} + b3 |v|) sgn(v);  break-away F(0+) = b1 + b2.
#include <cmath>

#include "friction/registry.h"

namespace sliderlab::friction {
namespace {

class ThesisLaw final : public StaticFrictionLaw {
 public:
  ThesisLaw(Coefficient b1, Coefficient b2, Coefficient b3, Coefficient lambda)
      : b1_(std::move(b1)), b2_(std::move(b2)), b3_(std::move(b3)), lambda_(std::move(lambda)) {}
  double kinetic(double v, double t) const override {
    const double speed = std::abs(v);
    return std::copysign(b1_(t) + b2_(t) * std::exp(-lambda_(t) * speed) + b3_(t) * speed, v);
  }
  double breakaway(double t) const override { return b1_(t) + b2_(t); }

 private:
  Coefficient b1_, b2_, b3_, lambda_;
};

}  // namespace

ModelInfo thesis_model_info() {
  return {"thesis",
          "thesis model (4.1): F = (b1 + b2 exp(-lambda |v|) + b3 |v|) sgn(v)",
          {{"b1", 5.0, "N", "Coulomb level", 0.0},
           {"b2", 1.0, "N", "Stribeck excess at rest", 0.0},
           {"b3", 1.0, "N s/m", "viscous coefficient", 0.0},
           {"lambda", 1.0, "s/m", "Stribeck decay rate", 0.0}},
          true,
          [](const ParameterValues& p, ZeroSpeedMode mode) -> std::unique_ptr<FrictionModel> {
            return std::make_unique<StaticFriction>(
                std::make_unique<ThesisLaw>(p.at("b1"), p.at("b2"), p.at("b3"), p.at("lambda")),
                mode);
          }};
}

}  // namespace sliderlab::friction
