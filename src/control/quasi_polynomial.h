// Quasi-polynomials and their ratios: the algebra of loops with exact transport delays.
//
//   Q(s) = sum_i p_i(s) e^{-tau_i s},   L(s) = num(s)/den(s) with num, den quasi-polynomials
//
// A delayed loop is not rational, but its numerator and denominator stay sums of delayed
// polynomials under +, - and *, so they are kept in that form rather than approximated
// (no Pade): every zero count and margin is then taken of the exact loop. Units: s in 1/s,
// delays in s.
//
// see also: zero_count.h (zeros right of a line), frequency_response.h (L(j w)),
// margins.h, loop_model.h (num and den of each loop as realised), stability_verdict.h
#pragma once

#include <complex>
#include <string>
#include <vector>

#include "control/polynomial.h"
#include "control/transfer_function.h"

namespace sliderlab::control {

// sum_i p_i(s) e^{-tau_i s}; terms sorted by delay, equal delays merged, zero terms dropped.
class QuasiPolynomial {
 public:
  struct Term {
    Polynomial p;
    double delay = 0;  // s
  };

  QuasiPolynomial() = default;
  QuasiPolynomial(const Polynomial& p, double delay = 0.0);  // NOLINT: a polynomial is one

  const std::vector<Term>& terms() const { return terms_; }
  bool is_zero() const { return terms_.empty(); }
  bool has_delays() const;

  std::complex<double> operator()(std::complex<double> s) const;
  std::complex<double> derivative(std::complex<double> s) const;
  // sum of |p_i(s) e^{-tau_i s}|: the scale against which |value| counts as zero
  double magnitude(std::complex<double> s) const;

  QuasiPolynomial operator+(const QuasiPolynomial& other) const;
  QuasiPolynomial operator-(const QuasiPolynomial& other) const;
  QuasiPolynomial operator*(const QuasiPolynomial& other) const;
  QuasiPolynomial operator*(double scale) const;
  QuasiPolynomial delayed(double tau) const;  // times e^{-tau s}

  // The same zeros with the least delay moved to 0 (multiplied by e^{tau_min s}).
  QuasiPolynomial normalized() const;
  // degree of the least-delayed polynomial
  int principal_degree() const;
  // least-delayed term has delay 0 after normalized() and strictly the highest degree
  bool is_retarded() const;
  // Drops delayed terms whose coefficients are all below relative * the largest coefficient
  // of the principal term (rounding left over where a matched predictor cancels a delay).
  QuasiPolynomial pruned(double relative = 1e-11) const;

  // first `count` Taylor coefficients at s = 0
  std::vector<double> taylor(int count) const;
  // order of the zero at s = 0 (0 if none); a coefficient counts as zero when it is below
  // relative * the sum of the magnitudes that make it up
  int order_at_origin(double relative = 1e-9) const;

  // "(s^2 + 4 s) + (4) e^{-0.2 s}"
  std::string to_string(int precision = 6) const;

 private:
  void merge(const Polynomial& p, double delay);
  std::vector<Term> terms_;
};

// num/den, both quasi-polynomials.
struct QuasiRational {
  QuasiPolynomial num;
  QuasiPolynomial den{Polynomial{1.0}};

  static QuasiRational from(const TransferFunction& tf) { return {tf.num, tf.den}; }
  std::complex<double> operator()(std::complex<double> s) const { return num(s) / den(s); }
  QuasiRational operator*(const QuasiRational& o) const { return {num * o.num, den * o.den}; }
  QuasiRational operator+(const QuasiRational& o) const {
    return {num * o.den + o.num * den, den * o.den};
  }
  QuasiRational operator*(double k) const { return {num * k, den}; }
};

// Degree of p once leading coefficients below 1e-14 of its largest (rounding residue) are
// dropped.
int significant_degree(const Polynomial& p);

// Radius r beyond which |Q(s) - lead s^n| <= fraction |lead s^n| for every s with
// Re s >= sigma and |s| >= r (Q normalized and retarded, lead s^n its principal term's
// leading term): past it the principal term decides the phase and the size of Q.
double dominance_radius(const QuasiPolynomial& q, double sigma, double fraction);

// principal value of arg(b/a), rad: one step of a phase followed along a curve
inline double phase_step(std::complex<double> a, std::complex<double> b) {
  return std::arg(b / a);
}

}  // namespace sliderlab::control
