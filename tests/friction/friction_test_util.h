// Shared by the friction tests: building a model by name, and an independent integration of
// M v' = F_applied - F(v) with the rig's scheme (semi-implicit Euler: v first, then x).
#pragma once

#include <map>
#include <memory>
#include <stdexcept>
#include <string>

#include "friction/registry.h"

namespace sliderlab::friction::testing {

inline std::unique_ptr<FrictionModel> make(const std::string& name,
                                           const std::map<std::string, std::string>& values = {},
                                           ZeroSpeedMode mode = ZeroSpeedMode::stick) {
  const ModelInfo* info = find_model(name);
  if (!info) throw std::invalid_argument("no model " + name);
  ParameterValues parameters;
  for (const auto& [key, text] : values) parameters.set(key, Coefficient::parse(text));
  return make_model(*info, parameters, mode);
}

struct Body {
  double x = 0;  // m
  double v = 0;  // m/s
  double t = 0;  // s
};

// One tick; returns the friction force, N.
inline double tick(FrictionModel& model, Body& body, double applied, double mass, double dt) {
  FrictionInput in;
  in.t = body.t;
  in.v = body.v;
  in.applied_force = applied;
  in.mass = mass;
  in.dt = dt;
  const double f = model.force(in);
  body.v += dt * (applied - f) / mass;
  body.x += dt * body.v;
  body.t += dt;
  return f;
}

// Counts reversals of v between v > eps and v < -eps (eps in m/s), one sample per tick;
// fast() counts those within 3 ticks of the previous one: tick-scale chatter, as opposed
// to the ringing of a contact's stiffness (periods of tens of ticks).
class SignChanges {
 public:
  explicit SignChanges(double eps = 1e-9) : eps_(eps) {}
  void add(double v) {
    ++tick_;
    const int sign = v > eps_ ? 1 : (v < -eps_ ? -1 : 0);
    if (sign != 0 && last_ != 0 && sign != last_) {
      ++count_;
      if (tick_ - last_change_ <= 3) ++fast_;
      last_change_ = tick_;
    }
    if (sign != 0) last_ = sign;
  }
  int count() const { return count_; }
  int fast() const { return fast_; }

 private:
  double eps_;
  int last_ = 0;
  long tick_ = 0;
  long last_change_ = -100;
  int count_ = 0;
  int fast_ = 0;
};

}  // namespace sliderlab::friction::testing
