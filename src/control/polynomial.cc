#include "control/polynomial.h"

#include <Eigen/Dense>
#include <algorithm>
#include <cmath>
#include <sstream>
#include <stdexcept>
#include <unsupported/Eigen/Polynomials>

namespace sliderlab::control {

Polynomial::Polynomial(std::initializer_list<double> ascending) : c_(ascending) {
  trim();
}

Polynomial::Polynomial(std::vector<double> ascending) : c_(std::move(ascending)) {
  trim();
}

Polynomial Polynomial::from_descending(const std::vector<double>& descending) {
  return Polynomial(std::vector<double>(descending.rbegin(), descending.rend()));
}

Polynomial Polynomial::monomial(int power, double coefficient) {
  std::vector<double> c(static_cast<size_t>(power) + 1, 0.0);
  c.back() = coefficient;
  return Polynomial(std::move(c));
}

void Polynomial::trim() {
  while (!c_.empty() && c_.back() == 0.0) c_.pop_back();
}

int Polynomial::degree() const {
  return static_cast<int>(c_.size()) - 1;
}

double Polynomial::coefficient(int power) const {
  return power >= 0 && power < static_cast<int>(c_.size()) ? c_[static_cast<size_t>(power)] : 0.0;
}

std::vector<double> Polynomial::descending() const {
  if (c_.empty()) return {0.0};
  return std::vector<double>(c_.rbegin(), c_.rend());
}

double Polynomial::operator()(double s) const {
  double value = 0.0;
  for (auto it = c_.rbegin(); it != c_.rend(); ++it) value = value * s + *it;
  return value;
}

std::complex<double> Polynomial::operator()(std::complex<double> s) const {
  std::complex<double> value = 0.0;
  for (auto it = c_.rbegin(); it != c_.rend(); ++it) value = value * s + *it;
  return value;
}

Polynomial Polynomial::derivative() const {
  std::vector<double> d;
  for (size_t i = 1; i < c_.size(); ++i) d.push_back(static_cast<double>(i) * c_[i]);
  return Polynomial(std::move(d));
}

Polynomial Polynomial::shifted_down(int k) const {
  if (k >= static_cast<int>(c_.size())) return Polynomial();
  return Polynomial(std::vector<double>(c_.begin() + k, c_.end()));
}

std::vector<std::complex<double>> Polynomial::roots() const {
  const int n = degree();
  if (n < 1) return {};
  Eigen::VectorXd coefficients(n + 1);
  for (int i = 0; i <= n; ++i) coefficients(i) = c_[static_cast<size_t>(i)];
  Eigen::PolynomialSolver<double, Eigen::Dynamic> solver(coefficients);
  std::vector<std::complex<double>> result;
  result.reserve(static_cast<size_t>(solver.roots().size()));
  for (int i = 0; i < solver.roots().size(); ++i) result.push_back(solver.roots()(i));
  // deterministic order: by real part, then imaginary part
  std::sort(result.begin(), result.end(), [](auto a, auto b) {
    return a.real() != b.real() ? a.real() > b.real() : a.imag() > b.imag();
  });
  return result;
}

bool Polynomial::is_hurwitz() const {
  if (is_zero()) return false;
  for (const auto& r : roots())
    if (!(r.real() < 0.0)) return false;
  return true;
}

Polynomial Polynomial::operator+(const Polynomial& other) const {
  std::vector<double> sum(std::max(c_.size(), other.c_.size()), 0.0);
  for (size_t i = 0; i < c_.size(); ++i) sum[i] += c_[i];
  for (size_t i = 0; i < other.c_.size(); ++i) sum[i] += other.c_[i];
  return Polynomial(std::move(sum));
}

Polynomial Polynomial::operator-(const Polynomial& other) const {
  return *this + other * -1.0;
}

Polynomial Polynomial::operator*(const Polynomial& other) const {
  if (c_.empty() || other.c_.empty()) return Polynomial();
  std::vector<double> product(c_.size() + other.c_.size() - 1, 0.0);
  for (size_t i = 0; i < c_.size(); ++i)
    for (size_t j = 0; j < other.c_.size(); ++j) product[i + j] += c_[i] * other.c_[j];
  return Polynomial(std::move(product));
}

Polynomial Polynomial::operator*(double scale) const {
  std::vector<double> scaled = c_;
  for (double& x : scaled) x *= scale;
  return Polynomial(std::move(scaled));
}

std::string Polynomial::to_string(int precision) const {
  if (c_.empty()) return "0";
  std::ostringstream out;
  out.precision(precision);
  bool first = true;
  for (int i = degree(); i >= 0; --i) {
    const double a = c_[static_cast<size_t>(i)];
    if (a == 0.0) continue;
    const double magnitude = std::abs(a);
    if (first) {
      if (a < 0) out << "-";
    } else {
      out << (a < 0 ? " - " : " + ");
    }
    if (magnitude != 1.0 || i == 0) out << magnitude;
    if (i > 0) out << (magnitude != 1.0 ? " s" : "s");
    if (i > 1) out << "^" << i;
    first = false;
  }
  return out.str();
}

}  // namespace sliderlab::control
