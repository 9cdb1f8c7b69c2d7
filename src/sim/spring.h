// A spring-damper from the slider to an anchor whose position is a signal of time.
//
//   (x, v, t, dt) -> [spring] -> F_s = k (x_a(t) + L - x) + c ((x_a(t + dt) - x_a(t))/dt - v)
//
// The rig adds F_s to the applied force before the friction hook sees it, so the stick
// rule and the dynamic models' implicit tick balance it like any other force. It is taken
// from the state at the start of the tick (explicit): with Bullet's semi-implicit Euler
// the undamped spring is symplectic (amplitude kept, frequency too high by about
// w^2 dt^2/24) and stable for k dt^2/M < 4. The anchor's velocity is its mean over the
// tick, so a step of the anchor gives the damper's impulse c * step in one tick.
// Off (no force at all) unless stiffness or damping is non-zero.
#pragma once

#include "sim/signal.h"

namespace sliderlab::sim {

struct SpringSpec {
  double stiffness = 0.0;    // k, N/m, >= 0
  double damping = 0.0;      // c, N s/m, >= 0
  double rest_length = 0.0;  // x - x_a at which the spring is relaxed, m
  SignalSpec anchor = {};    // x_a(t), m
  bool active() const { return stiffness != 0.0 || damping != 0.0; }
};

class Spring {
 public:
  Spring() = default;
  // Throws util::FieldError("stiffness" | "damping") for a negative or non-finite value,
  // or the anchor signal's field.
  explicit Spring(const SpringSpec& spec);
  bool active() const { return spec_.active(); }
  double anchor(double t) const { return anchor_(t); }  // m
  // force on the slider over the tick [t, t + dt) from its state at t, N
  double force(double x, double v, double t, double dt) const;
  const SpringSpec& spec() const { return spec_; }

 private:
  SpringSpec spec_;
  Signal anchor_;
};

}  // namespace sliderlab::sim
