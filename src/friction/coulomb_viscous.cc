// Coulomb + viscous (2.4): F = a_c sgn(v) + F_v v; break-away a_c.
#include <cmath>

#include "friction/registry.h"

namespace sliderlab::friction {
namespace {

class CoulombViscousLaw final : public StaticFrictionLaw {
 public:
  CoulombViscousLaw(Coefficient a_c, Coefficient f_v)
      : a_c_(std::move(a_c)), f_v_(std::move(f_v)) {}
  double kinetic(double v, double t) const override {
    return std::copysign(a_c_(t), v) + f_v_(t) * v;
  }
  double breakaway(double t) const override { return a_c_(t); }

 private:
  Coefficient a_c_, f_v_;
};

}  // namespace

ModelInfo coulomb_viscous_model_info() {
  return {"coulomb_viscous",
          "Coulomb + viscous (2.4): F = a_c sgn(v) + F_v v",
          {shared_parameter("a_c"), shared_parameter("F_v")},
          true,
          [](const ParameterValues& p, ZeroSpeedMode mode) -> std::unique_ptr<FrictionModel> {
            return std::make_unique<StaticFriction>(
                std::make_unique<CoulombViscousLaw>(p.at("a_c"), p.at("F_v")), mode);
          }};
}

}  // namespace sliderlab::friction
