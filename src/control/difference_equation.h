// A block's difference equation at a sample time: what a drive runs.
//
//   num(s)/den(s), Ts -> [ZOH, as lti_block.h] -> y[k] = sum b_i u[k-i] - sum a_i y[k-i]
//
// The same zero-order-hold image the loop's LtiBlock runs (Ad, Bd, C, D), turned into
// H(z) = C (zI - Ad)^{-1} Bd + D by Faddeev-LeVerrier (det(zI - Ad) and adj(zI - Ad) from
// traces, exact in exact arithmetic), with coefficients in powers of z^-1: a_0 = 1.
#pragma once

#include <string>
#include <vector>

#include "control/transfer_function.h"

namespace sliderlab::control {

struct DifferenceEquation {
  std::vector<double> b;  // b_0 .. b_n, of u[k] .. u[k-n]
  std::vector<double> a;  // a_0 = 1 .. a_n, of y[k] .. y[k-n]
  // "y[k] = 0.5 u[k-1] + 0.9 y[k-1]", names of the output and the input
  std::string to_string(const std::string& y, const std::string& u) const;
};

// Throws std::invalid_argument as LtiBlock does (improper, dt <= 0).
DifferenceEquation difference_equation(const TransferFunction& tf, double sample_time);

}  // namespace sliderlab::control
