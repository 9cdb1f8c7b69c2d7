// Real polynomial in the Laplace variable s.
//
// Coefficients are stored lowest power first: c[i] multiplies s^i. Text and JSON
// outputs use highest power first, as control texts print them.
#pragma once

#include <complex>
#include <initializer_list>
#include <string>
#include <vector>

namespace sliderlab::control {

class Polynomial {
 public:
  Polynomial() = default;
  // lowest power first: Polynomial({K, 1}) is s + K
  Polynomial(std::initializer_list<double> ascending);
  explicit Polynomial(std::vector<double> ascending);
  static Polynomial from_descending(const std::vector<double>& descending);
  static Polynomial monomial(int power, double coefficient = 1.0);

  // degree of the highest non-zero coefficient; -1 for the zero polynomial
  int degree() const;
  double coefficient(int power) const;
  const std::vector<double>& ascending() const { return c_; }
  std::vector<double> descending() const;
  bool is_zero() const { return degree() < 0; }

  double operator()(double s) const;
  std::complex<double> operator()(std::complex<double> s) const;
  Polynomial derivative() const;
  // Divides by s^k, dropping the k lowest coefficients (callers ensure they vanish).
  Polynomial shifted_down(int k) const;
  std::vector<std::complex<double>> roots() const;
  // true when every root lies strictly in the open left half plane (constants count)
  bool is_hurwitz() const;

  Polynomial operator+(const Polynomial& other) const;
  Polynomial operator-(const Polynomial& other) const;
  Polynomial operator*(const Polynomial& other) const;
  Polynomial operator*(double scale) const;
  friend Polynomial operator*(double scale, const Polynomial& p) { return p * scale; }

  // "2.5 s^2 + s - 0.5", highest power first
  std::string to_string(int precision = 6) const;

 private:
  void trim();
  std::vector<double> c_;
};

}  // namespace sliderlab::control
