// The implicit tick of a dynamic (state-carrying) friction model:
//
//   v1 = v + dt (F_applied - f(v1)) / M,   F = f(v1)
//
// f(v1) is the model's force when its state is advanced over the tick with the body moving
// at v1, the velocity semi-implicit Euler moves the body with (x' = x + dt v1). Solving for
// v1 makes the returned force the one that results from the body's next velocity, as the
// stick rule does for static laws. Why: an explicit force from a stiff bristle state
// (stiffness sigma0) lags the body by a tick and, with the body integrated by Bullet, is a
// spring-mass scheme that goes unstable once sigma0 dt^2 / M nears 4 (sooner with the lag). With
// v1 solved for, the bristle spring and damper are integrated backward-Euler together with
// the body: stable for every sigma0 dt^2 / M and sigma1 dt / M, and at rest under a constant
// force the fixed point is exact (v1 = 0, state unchanged, F = F_applied).
#pragma once

#include <algorithm>
#include <cmath>
#include <limits>
#include <stdexcept>

#include "friction/friction_model.h"

namespace sliderlab::friction {

// Returns the end-of-tick velocity v1 (m/s) that balances the tick. force: m/s -> N,
// continuous in v1. The residual r(v1) = M (v1 - v) - dt (F_applied - f(v1)) grows with v1
// when M + dt f'(v1) > 0, which holds for every model here in its parameter range; the root
// is bracketed by doubling steps away from the explicit guess and refined by the Illinois
// method to the residual's rounding level. A kinematic drive (mass = infinity) returns v.
template <class Force>
double implicit_end_velocity(const FrictionInput& in, Force&& force) {
  if (!std::isfinite(in.mass)) return in.v;
  constexpr double kEps = std::numeric_limits<double>::epsilon();
  constexpr int kMaxExpansions = 200;
  constexpr int kMaxIterations = 100;
  const double m = in.mass;
  const double dt = in.dt;
  const double fa = in.applied_force;
  const double v = in.v;
  // residual and the size of its terms, for a rounding-level stopping test
  double scale = 0;
  const auto residual = [&](double v1) {
    const double f = force(v1);
    scale = m * (std::abs(v1) + std::abs(v)) + dt * (std::abs(fa) + std::abs(f));
    return m * (v1 - v) - dt * (fa - f);
  };
  const auto converged = [&](double r) { return std::abs(r) <= 4 * kEps * scale; };

  // explicit guess: exact whenever f does not depend on v1
  double x = v + dt * (fa - force(v)) / m;
  double r = residual(x);
  if (converged(r)) return x;

  double lo = x, r_lo = r, hi = x, r_hi = r;
  double step = std::max({std::abs(r) / m, kEps * std::abs(x), std::numeric_limits<double>::min()});
  for (int k = 0; (r_lo > 0) == (r_hi > 0); ++k) {
    if (k == kMaxExpansions || !std::isfinite(r_lo) || !std::isfinite(r_hi))
      throw std::runtime_error("friction: no force balance for this tick");
    if (r > 0) {
      hi = lo;
      r_hi = r_lo;
      lo -= step;
      r_lo = residual(lo);
      if (converged(r_lo)) return lo;
    } else {
      lo = hi;
      r_lo = r_hi;
      hi += step;
      r_hi = residual(hi);
      if (converged(r_hi)) return hi;
    }
    step *= 2;
  }

  double best = std::abs(r_lo) < std::abs(r_hi) ? lo : hi;
  double best_r = std::min(std::abs(r_lo), std::abs(r_hi));
  int side = 0;
  for (int k = 0; k < kMaxIterations; ++k) {
    double xn = (lo * r_hi - hi * r_lo) / (r_hi - r_lo);
    if (!(xn > lo && xn < hi)) xn = 0.5 * (lo + hi);
    if (!(xn > lo && xn < hi)) break;  // lo and hi are neighbouring doubles
    const double rn = residual(xn);
    if (converged(rn)) return xn;
    if (std::abs(rn) < best_r) {
      best = xn;
      best_r = std::abs(rn);
    }
    // Illinois: halve the stale end's residual so both ends converge
    if (rn < 0) {
      lo = xn;
      r_lo = rn;
      if (side == -1) r_hi *= 0.5;
      side = -1;
    } else {
      hi = xn;
      r_hi = rn;
      if (side == 1) r_lo *= 0.5;
      side = 1;
    }
  }
  return best;
}

}  // namespace sliderlab::friction
