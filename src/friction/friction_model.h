// Friction force laws behind one interface, applied by the rig's friction hook.
//
//   (v, F_applied, t, dt) -> [friction model] -> F     body: M v' = F_applied - F
//
// F opposes motion: F > 0 decelerates a body moving in +x. The hook calls force() once
// per tick; dynamic models advance their own state there.
#pragma once

#include <array>
#include <memory>
#include <string>

#include "util/enum_codec.h"

namespace sliderlab::friction {

// One tick of the body, as the hook sees it before the tick. The body then integrates
// semi-implicitly: v' = v + dt (applied_force - F)/mass, x' = x + dt v'.
//
// The stick rule and the dynamic models' implicit tick (implicit_tick.h) compute the force
// the body will actually receive, so applied_force must be exactly the rest of this tick's
// net force. mass = +infinity prescribes the motion: the body keeps v over the tick whatever the
// force (a kinematic drive, used by the friction-curve sweeps).
struct FrictionInput {
  double t = 0;              // s
  double v = 0;              // body velocity at the start of the tick, m/s
  double applied_force = 0;  // every other force on the body over this tick, N
  double mass = 1;           // kg
  double dt = 1e-3;          // tick, s
};

class FrictionModel {
 public:
  virtual ~FrictionModel() = default;
  // friction force over this tick, N; called exactly once per tick
  virtual double force(const FrictionInput& input) = 0;
  // back to the state at t = 0 (parameters unchanged)
  virtual void reset() {}
  // the last force() held the body at rest: it returned exactly the force that stops it,
  // so the rig ends the tick with v = 0 exactly and the position unchanged (rounding in
  // the integrator would otherwise leave |v| ~ 1e-19, which sgn(v) reads as motion)
  virtual bool holds_at_rest() const { return false; }
  // displacement over which a dynamic model's force builds up from rest at time t (s), m;
  // 0 for models without a pre-sliding regime
  virtual double presliding_length(double t) const {
    (void)t;
    return 0.0;
  }
  // the largest force the model holds a body at rest with at time t (s), N: a static
  // law's break-away, a dynamic model's steady-state level at v -> 0+; 0 without friction
  virtual double breakaway(double t) const {
    (void)t;
    return 0.0;
  }
};

// A static law F(v, t) for v != 0 together with its break-away force F(0+, t).
class StaticFrictionLaw {
 public:
  virtual ~StaticFrictionLaw() = default;
  // kinetic friction at v != 0, sign included (odd in v for symmetric laws), N
  virtual double kinetic(double v, double t) const = 0;
  // the largest force friction holds a body at rest with, N (>= 0)
  virtual double breakaway(double t) const = 0;
  // the law's value at v = 0 as a naive sgn(0) = 0 simulation evaluates it, N
  virtual double at_zero(double t) const {
    (void)t;
    return 0.0;
  }
};

// How a static law behaves at zero speed.
enum class ZeroSpeedMode {
  naive,  // F = law(v) with sgn(0) = 0, as the thesis' MATLAB runs: chatters around v = 0
  stick,  // at rest friction balances the applied force up to break-away: no creep
};

constexpr std::array<util::EnumName<ZeroSpeedMode>, 2> enum_names(ZeroSpeedMode) {
  return {{{ZeroSpeedMode::naive, "naive"}, {ZeroSpeedMode::stick, "stick"}}};
}

// Wraps a static law with a zero-speed mode. In stick mode a tick counts as rest when
// |v| < rest_band or the kinetic law would carry v through zero within the tick; then the
// force that stops the body exactly, F_stick = M v/dt + F_applied, is applied if
// |F_stick| <= break-away, else the kinetic law at 0+ in the direction of F_stick (so at
// the break-away tick the kinetic level acts, not F_s: an O(dt) difference from (2.3)).
// Under a kinematic drive (mass = infinity) the kinetic law applies at v != 0 and at v = 0
// friction holds the applied force up to break-away.
class StaticFriction final : public FrictionModel {
 public:
  static constexpr double kDefaultRestBand = 1e-5;  // m/s

  StaticFriction(std::unique_ptr<StaticFrictionLaw> law, ZeroSpeedMode mode,
                 double rest_band = kDefaultRestBand);
  double force(const FrictionInput& input) override;
  bool holds_at_rest() const override { return holding_; }
  double breakaway(double t) const override { return law_->breakaway(t); }
  const StaticFrictionLaw& law() const { return *law_; }
  ZeroSpeedMode mode() const { return mode_; }

 private:
  std::unique_ptr<StaticFrictionLaw> law_;
  ZeroSpeedMode mode_;
  bool holding_ = false;
  double rest_band_;
};

}  // namespace sliderlab::friction
