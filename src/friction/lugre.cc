// LuGre (2.8)-(2.9), in the form consistent with its steady state (2.10):
//   dz/dt = v - sigma0 |v| z / g(v),   g(v) = a_c + (F_s - a_c) e^{-(v/v_s)^2}
//   F = sigma0 z + sigma1 dz/dt + F_v v
// (the thesis' g carries an extra 1/sigma0 that counts sigma0 twice against (2.10)).
// Steady state: F = g(v) sgn(v) + F_v v.
//
// A tick: for the body's end-of-tick velocity v1, held over the tick, the ODE is linear in
// z with rate a = sigma0 |v1| / g(v1), so z is advanced exactly,
//   z1 = e^{-a dt} z + v1 dt (1 - e^{-a dt})/(a dt),
// stable for any sigma0 dt. The force uses the end-of-tick bristle state and the tick's mean
// bristle rate: F = sigma0 z1 + sigma1 (z1 - z)/dt + F_v v1, with v1 solved implicitly
// (implicit_tick.h). At rest under a constant force below break-away this has the exact
// fixed point v1 = 0, z1 = z, F = F_applied: no creep, no chatter.
#include <algorithm>
#include <cmath>

#include "friction/implicit_tick.h"
#include "friction/registry.h"

namespace sliderlab::friction {
namespace {

// g is floored so a zero friction level keeps the bristle ODE defined, N
constexpr double kMinLevel = 1e-12;

struct LugreParameters {
  double a_c, f_s, v_s, sigma0, sigma1, f_v;
};

class Lugre final : public FrictionModel {
 public:
  Lugre(Coefficient a_c, Coefficient f_s, Coefficient v_s, Coefficient sigma0, Coefficient sigma1,
        Coefficient f_v)
      : a_c_(std::move(a_c)),
        f_s_(std::move(f_s)),
        v_s_(std::move(v_s)),
        sigma0_(std::move(sigma0)),
        sigma1_(std::move(sigma1)),
        f_v_(std::move(f_v)) {}

  double force(const FrictionInput& in) override {
    const LugreParameters p = at(in.t);
    const auto f = [&](double v1) { return tick_force(p, z_, v1, in.dt); };
    const double v1 = implicit_end_velocity(in, f);
    const double z1 = advance(p, z_, v1, in.dt);
    const double force = p.sigma0 * z1 + p.sigma1 * (z1 - z_) / in.dt + p.f_v * v1;
    z_ = z1;
    return force;
  }

  void reset() override { z_ = 0; }

  // steady state at v -> 0+: g(0) = F_s
  double breakaway(double t) const override { return std::max(f_s_(t), 0.0); }

  double presliding_length(double t) const override {
    const LugreParameters p = at(t);
    return p.sigma0 > 0 ? std::max({p.a_c, p.f_s, kMinLevel}) / p.sigma0 : 0.0;
  }

 private:
  LugreParameters at(double t) const {
    return {a_c_(t), f_s_(t), v_s_(t), sigma0_(t), sigma1_(t), f_v_(t)};
  }

  static double g(const LugreParameters& p, double v) {
    const double ratio = v == 0.0 ? 0.0 : v / p.v_s;  // v_s = 0: no Stribeck term
    return std::max(p.a_c + (p.f_s - p.a_c) * std::exp(-ratio * ratio), kMinLevel);
  }

  // exact z after dt at constant v, m
  static double advance(const LugreParameters& p, double z, double v, double dt) {
    const double y = p.sigma0 * std::abs(v) * dt / g(p, v);
    // (1 - e^{-y})/y without cancellation near y = 0
    const double phi = y < 1e-8 ? 1.0 - 0.5 * y : -std::expm1(-y) / y;
    return std::exp(-y) * z + phi * v * dt;
  }

  static double tick_force(const LugreParameters& p, double z, double v1, double dt) {
    const double z1 = advance(p, z, v1, dt);
    return p.sigma0 * z1 + p.sigma1 * (z1 - z) / dt + p.f_v * v1;
  }

  Coefficient a_c_, f_s_, v_s_, sigma0_, sigma1_, f_v_;
  double z_ = 0;  // bristle deflection, m
};

}  // namespace

ModelInfo lugre_model_info() {
  return {"lugre",
          "LuGre (2.8)-(2.10): dz/dt = v - sigma0 |v| z/g(v), F = sigma0 z + sigma1 dz/dt + F_v v",
          {shared_parameter("a_c"), shared_parameter("F_s"), shared_parameter("v_s"),
           shared_parameter("sigma0"), shared_parameter("sigma1"), shared_parameter("F_v")},
          false,
          [](const ParameterValues& p, ZeroSpeedMode) -> std::unique_ptr<FrictionModel> {
            return std::make_unique<Lugre>(p.at("a_c"), p.at("F_s"), p.at("v_s"), p.at("sigma0"),
                                           p.at("sigma1"), p.at("F_v"));
          }};
}

}  // namespace sliderlab::friction
