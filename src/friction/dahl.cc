// Dahl (2.7): dF/dt = sigma0 (1 - F sgn(v)/a_c) v, and its general form (2.6)
//   dF/dx = sigma0 |1 - F sgn(v)/a_c|^i sgn(1 - F sgn(v)/a_c).
// F depends on the path x only (rate independent) and tends to a_c sgn(v) over a few
// a_c/sigma0 of sliding.
//
// A tick: for the body's end-of-tick velocity v1, held over the tick, the flow of (2.6) over
// the displacement |v1| dt is known in closed form (exponential for i = 1, algebraic else),
// so the update is exact and stable for any sigma0 dt, and exactly rate independent.
// The force is the end-of-tick F, with v1 solved implicitly (implicit_tick.h): at rest
// under a constant force below a_c the fixed point is exact, no creep, no chatter.
#include "friction/dahl.h"

#include <algorithm>
#include <cmath>

#include "friction/implicit_tick.h"
#include "friction/registry.h"

namespace sliderlab::friction {

double dahl_relax(double w, double cd, double exponent) {
  if (w == 0.0 || cd == 0.0) return w;
  const double size = std::abs(w);
  const double q = 1.0 - exponent;
  if (q == 0.0) return w * std::exp(-cd);
  // |w|^q moves linearly in x: d|w|^q/dx = -q sigma0/a_c; for i < 1 it reaches 0 in finite
  // distance and stays there
  const double s = q * cd * std::pow(size, -q);
  if (s >= 1.0) return 0.0;
  return std::copysign(size * std::exp(std::log1p(-s) / q), w);
}

namespace {

// a_c is floored so a zero friction level keeps 1 - F/a_c defined, N
constexpr double kMinLevel = 1e-12;

class Dahl final : public FrictionModel {
 public:
  Dahl(Coefficient sigma0, Coefficient a_c, Coefficient exponent)
      : sigma0_(std::move(sigma0)), a_c_(std::move(a_c)), exponent_(std::move(exponent)) {}

  double force(const FrictionInput& in) override {
    const double sigma0 = sigma0_(in.t);
    const double a_c = std::max(a_c_(in.t), kMinLevel);
    const double exponent = exponent_(in.t);
    const auto advance = [&](double v1) {
      if (v1 == 0.0) return f_;
      const double direction = v1 > 0 ? 1.0 : -1.0;
      const double w =
          dahl_relax(1.0 - direction * f_ / a_c, sigma0 * std::abs(v1) * in.dt / a_c, exponent);
      return direction * a_c * (1.0 - w);
    };
    f_ = advance(implicit_end_velocity(in, advance));
    return f_;
  }

  void reset() override { f_ = 0; }

  // steady state at v -> 0+: a_c (the force tends to a_c sgn(v) while sliding)
  double breakaway(double t) const override { return std::max(a_c_(t), 0.0); }

  double presliding_length(double t) const override {
    const double sigma0 = sigma0_(t);
    return sigma0 > 0 ? std::max(a_c_(t), kMinLevel) / sigma0 : 0.0;
  }

 private:
  Coefficient sigma0_, a_c_, exponent_;
  double f_ = 0;  // friction force, the model's state, N
};

}  // namespace

std::unique_ptr<FrictionModel> make_dahl(Coefficient sigma0, Coefficient a_c,
                                         Coefficient exponent) {
  return std::make_unique<Dahl>(std::move(sigma0), std::move(a_c), std::move(exponent));
}

ModelInfo dahl_model_info() {
  return {"dahl",
          "Dahl (2.7): dF/dt = sigma0 (1 - F sgn(v)/a_c) v",
          {shared_parameter("sigma0"), shared_parameter("a_c")},
          false,
          [](const ParameterValues& p, ZeroSpeedMode) {
            return make_dahl(p.at("sigma0"), p.at("a_c"), Coefficient(1.0));
          }};
}

}  // namespace sliderlab::friction
