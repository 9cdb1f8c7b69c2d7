// Rational transfer function num(s)/den(s) of a single-input single-output LTI block.
#pragma once

#include <complex>
#include <string>
#include <vector>

#include "control/polynomial.h"

namespace sliderlab::control {

struct TransferFunction {
  Polynomial num;
  Polynomial den{1.0};

  static TransferFunction gain(double k) { return {Polynomial{k}, Polynomial{1.0}}; }
  // coefficients highest power first, as printed in the thesis
  static TransferFunction from_descending(const std::vector<double>& num,
                                          const std::vector<double>& den);

  std::complex<double> operator()(std::complex<double> s) const { return num(s) / den(s); }
  double dc_gain() const { return num(0.0) / den(0.0); }
  int relative_degree() const { return den.degree() - num.degree(); }
  bool is_proper() const { return relative_degree() >= 0; }
  bool is_strictly_proper() const { return relative_degree() >= 1; }
  std::vector<std::complex<double>> poles() const { return den.roots(); }
  std::vector<std::complex<double>> zeros() const { return num.roots(); }
  // scales numerator and denominator so the denominator is monic
  TransferFunction normalized() const;

  TransferFunction operator*(const TransferFunction& other) const {
    return {num * other.num, den * other.den};
  }

  // First `terms` Taylor coefficients at s = 0 (c[k] multiplies s^k).
  // Throws std::domain_error when s = 0 is a pole.
  std::vector<double> taylor(int terms) const;

  std::string to_string(int precision = 6) const;
};

}  // namespace sliderlab::control
