// Friction curves of a model, as friction is identified on a rig:
//
//   steady-state curve   v held constant -> F once the model's state has settled  (Fig. 2.1)
//   pre-sliding loop     x(t) = A sin(w t), A below the sliding range -> (x, F)
//
// Both drive the model kinematically (FrictionInput::mass = infinity), through force().
// They compute points only; report/curve_csv.h writes them as files.
#pragma once

#include <vector>

#include "friction/friction_model.h"

namespace sliderlab::friction {

struct CurvePoint {
  double v = 0;      // m/s
  double force = 0;  // N
};

struct HysteresisPoint {
  double x = 0;      // m
  double force = 0;  // N
};

// The sweep's speeds: points/2 speeds per sign, log-spaced in |v| from v_min to v_max and
// mirrored, so the grid runs monotonically from -v_max to -v_min and from v_min to v_max
// (v = 0 itself is left out: friction is set-valued there). The log spacing puts as many
// speeds in each decade, so a Stribeck peak of width v_s << v_max is resolved: with
// v_min = v_s/1000 the curve's largest |F| is within 0.1 % (delta = 1) of F(0+) = F_s.
struct CurveOptions {
  double v_max = 2.0;         // largest |v|, m/s
  int points = 401;           // speeds in all, points/2 of each sign (at least 2 points)
  double time = 0;            // coefficients are taken at this time, s
  double v_min = 0;           // smallest |v|, m/s; 0: derived as below
  double velocity_scale = 0;  // the model's Stribeck velocity v_s, m/s; 0: none known
};

constexpr double kDefaultCurveVMin = 1e-5;           // m/s, v_min without a velocity scale
constexpr double kCurveVMinPerVelocityScale = 1e-3;  // v_min = this x v_s

// The smallest |v| of the sweep: options.v_min if given, else 1e-3 v_s with a velocity
// scale, else 1e-5 m/s; never above v_max/10 (so the grid spans at least a decade).
double curve_v_min(const CurveOptions& options);
// The sweep's speeds, ascending (see CurveOptions). Throws std::invalid_argument unless
// 0 < v_max < inf, points >= 2 and 0 <= v_min.
std::vector<double> curve_speeds(const CurveOptions& options);

// Steady-state friction F(v) at a constant velocity v (m/s) and coefficient time t (s).
// Static laws (StaticFriction): the kinetic law. Other models: reset(), then v held over
// ticks of doubling length (from 1 ms) until F changes by less than 1e-14 relative over
// three ticks. The long ticks are valid because the dynamic models' updates are exact for a
// constant v, whatever the tick. Throws std::runtime_error if F does not settle.
double steady_state_force(FrictionModel& model, double v, double t = 0);

// steady_state_force at each speed of curve_speeds(options)
std::vector<CurvePoint> steady_state_curve(FrictionModel& model, const CurveOptions& options = {});

struct HysteresisOptions {
  double amplitude = 0;                  // A, m; 0: half the model's presliding_length()
  double frequency = 6.283185307179586;  // w, rad/s
  int cycles = 2;                        // the first quarter cycle is the virgin curve from rest
  double dt = 1e-3;                      // tick, s
  double time = 0;                       // time of the first tick, s
};

// The pre-sliding loop: from reset(), x(t) = A sin(w t) imposed tick by tick (each tick
// moves the body by exactly x(t_k+1) - x(t_k)); one point (x(t_k+1), F_k) per tick.
// Throws std::invalid_argument when the amplitude is 0 and the model has no pre-sliding
// regime, or options are out of range.
std::vector<HysteresisPoint> presliding_hysteresis(FrictionModel& model,
                                                   const HysteresisOptions& options = {});

}  // namespace sliderlab::friction
