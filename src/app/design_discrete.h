// `sliderlab design SCENARIO --discrete`: each loop's difference equations at the
// controller's sample time (controller.sample_time, default scenario.dt), as the run
// executes them and a drive would: the zero-order-hold image of every block
// (control/difference_equation.h) in the structure of its loop.
//
//   smith velocity (3.24):  w[k] = Ts/M (u[k-1] + ... + u[k-N]),  e = v_ref - v - w,
//                           u[k] = M C0v(z) e
//   smith position:         q = (1 - T0v)/s (z) v_cmd,  s[k] = Ts (v_cmd[k-1] + ... + v_cmd[k-N]),
//                           w = T0v(z) s,  e = r_p - p - q - w,  v_cmd = C0p(z) e
//   p-p, pi-pi:             command = scale C(z) (reference - measured)
//
// N = the model delay / Ts. --json: one object per loop, coefficients of z^0, z^-1, ...
#pragma once

#include <ostream>

#include "scenario/spec.h"

namespace sliderlab::app {

void print_discrete_design(std::ostream& out, const scenario::Scenario& scenario, bool json);

}  // namespace sliderlab::app
