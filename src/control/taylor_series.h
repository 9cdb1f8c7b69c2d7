// Truncated Taylor series at s = 0, the language of the interpolation conditions.
//
//   c[k] multiplies s^k;   e^{-Td s} = sum_k (-Td)^k / k! s^k
//
// The loop design (design.h) imposes derivative conditions at s = 0 on T0 e^{-Td s}, and
// the disturbance response (disturbance_response.h) reads the order of the sensitivity's
// zero and the integral of the response from the same series; a rational factor's series
// is TransferFunction::taylor.
#pragma once

#include <vector>

namespace sliderlab::control {

// first `terms` coefficients of e^{-delay s}, delay in s
std::vector<double> delay_series(double delay, int terms);

// Cauchy product of two series, as long as the shorter one
std::vector<double> series_product(const std::vector<double>& a, const std::vector<double>& b);

}  // namespace sliderlab::control
