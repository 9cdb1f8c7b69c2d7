// Coulomb friction (2.2): F = a_c sgn(v); break-away a_c.
#include <cmath>

#include "friction/registry.h"

namespace sliderlab::friction {
namespace {

class CoulombLaw final : public StaticFrictionLaw {
 public:
  explicit CoulombLaw(Coefficient a_c) : a_c_(std::move(a_c)) {}
  double kinetic(double v, double t) const override { return std::copysign(a_c_(t), v); }
  double breakaway(double t) const override { return a_c_(t); }

 private:
  Coefficient a_c_;
};

}  // namespace

ModelInfo coulomb_model_info() {
  return {"coulomb",
          "Coulomb (2.2): F = a_c sgn(v)",
          {shared_parameter("a_c")},
          true,
          [](const ParameterValues& p, ZeroSpeedMode mode) -> std::unique_ptr<FrictionModel> {
            return std::make_unique<StaticFriction>(std::make_unique<CoulombLaw>(p.at("a_c")),
                                                    mode);
          }};
}

}  // namespace sliderlab::friction
