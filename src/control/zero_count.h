// Zeros of a quasi-polynomial right of a vertical line, and the rightmost of them: the
// closed-loop modes a delayed loop has, counted without approximating its delays.
//
//   Z(sigma) = n/2 - (1/pi) * change of arg Q(sigma + j w) over w in [0, inf)
//
// Q is normalised so its least delay is 0 and must be retarded (the undelayed polynomial p0
// has the highest degree n); then the argument principle on the line Re s = sigma, closed to
// the right, gives Z above. The phase is followed by adaptive bisection (no step above
// 0.3 rad) up to a frequency W from a coefficient bound beyond which
// |Q - lead s^n| < |lead s^n|/2; the rest of the change is then known in closed form. Zeros
// on the line are detected (|Q| ~ 0) and reported; the count then excludes them. Rightmost
// roots come from Newton's method started on a grid over the region that must hold them,
// verified by the count just to the right and left of the rightmost real part; a delay-free
// Q uses the polynomial's roots directly. Units: s and sigma in 1/s, omega in rad/s.
//
// see also: quasi_polynomial.h, stability_verdict.h (counts a loop's closed-loop modes),
// frequency_response.h, margins.h, loop_model.h
#pragma once

#include <complex>
#include <vector>

#include "control/quasi_polynomial.h"

namespace sliderlab::control {

// Zeros of a retarded quasi-polynomial to the right of the line Re s = sigma.
struct ZeroCount {
  int right = 0;                // zeros with Re s > sigma (those on the line excluded)
  std::vector<double> on_line;  // omega >= 0 of zeros found on the line, rad/s
  double residual = 0;          // distance of the raw count from the integer (quality figure)
  int evaluations = 0;
};
// Throws std::invalid_argument for a zero or neutral quasi-polynomial. sigma in 1/s.
ZeroCount count_zeros_right_of(const QuasiPolynomial& q, double sigma = 0.0);

struct RightmostRoots {
  std::vector<std::complex<double>> roots;  // rightmost first, one of each conjugate pair, 1/s
  // of each root, from the polynomial's roots; 1 when found by Newton's method
  std::vector<int> multiplicity;
  bool verified = false;  // the count confirms that nothing lies right of roots.front()
};
RightmostRoots rightmost_roots(const QuasiPolynomial& q, int how_many = 3);

}  // namespace sliderlab::control
