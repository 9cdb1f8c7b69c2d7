#include "control/quasi_polynomial.h"

#include <algorithm>
#include <cmath>
#include <sstream>

namespace sliderlab::control {

namespace {

using cd = std::complex<double>;

// delays closer than this are the same delay, s
bool same_delay(double a, double b) {
  return std::abs(a - b) <= 1e-12 * std::max(1.0, std::abs(a));
}

// Drops leading coefficients that are rounding residue (below 1e-14 of the largest).
Polynomial cleaned(const Polynomial& p) {
  std::vector<double> c = p.ascending();
  double largest = 0;
  for (double x : c) largest = std::max(largest, std::abs(x));
  while (!c.empty() && std::abs(c.back()) <= 1e-14 * largest) c.pop_back();
  return Polynomial(std::move(c));
}

double max_abs(const Polynomial& p) {
  double m = 0;
  for (double x : p.ascending()) m = std::max(m, std::abs(x));
  return m;
}

}  // namespace

QuasiPolynomial::QuasiPolynomial(const Polynomial& p, double delay) {
  merge(p, delay);
}

void QuasiPolynomial::merge(const Polynomial& p, double delay) {
  if (p.is_zero()) return;
  for (auto it = terms_.begin(); it != terms_.end(); ++it) {
    if (same_delay(it->delay, delay)) {
      it->p = it->p + p;
      if (it->p.is_zero()) terms_.erase(it);
      return;
    }
    if (it->delay > delay) {
      terms_.insert(it, Term{p, delay});
      return;
    }
  }
  terms_.push_back(Term{p, delay});
}

bool QuasiPolynomial::has_delays() const {
  return terms_.size() > 1 || (terms_.size() == 1 && terms_.front().delay != 0.0);
}

cd QuasiPolynomial::operator()(cd s) const {
  cd sum = 0;
  for (const auto& t : terms_) sum += t.p(s) * (t.delay == 0.0 ? cd(1.0) : std::exp(-t.delay * s));
  return sum;
}

cd QuasiPolynomial::derivative(cd s) const {
  cd sum = 0;
  for (const auto& t : terms_) {
    const cd e = t.delay == 0.0 ? cd(1.0) : std::exp(-t.delay * s);
    sum += (t.p.derivative()(s) - t.delay * t.p(s)) * e;
  }
  return sum;
}

double QuasiPolynomial::magnitude(cd s) const {
  double sum = 0;
  for (const auto& t : terms_) {
    // |p(s)| bounded by its terms, so that cancellation inside p shows as well
    double poly = 0;
    const double r = std::abs(s);
    for (int k = 0; k <= t.p.degree(); ++k) poly += std::abs(t.p.coefficient(k)) * std::pow(r, k);
    sum += poly * std::exp(-t.delay * s.real());
  }
  return sum;
}

QuasiPolynomial QuasiPolynomial::operator+(const QuasiPolynomial& other) const {
  QuasiPolynomial out = *this;
  for (const auto& t : other.terms_) out.merge(t.p, t.delay);
  return out;
}

QuasiPolynomial QuasiPolynomial::operator-(const QuasiPolynomial& other) const {
  return *this + other * -1.0;
}

QuasiPolynomial QuasiPolynomial::operator*(const QuasiPolynomial& other) const {
  QuasiPolynomial out;
  for (const auto& a : terms_)
    for (const auto& b : other.terms_) out.merge(a.p * b.p, a.delay + b.delay);
  return out;
}

QuasiPolynomial QuasiPolynomial::operator*(double scale) const {
  QuasiPolynomial out;
  if (scale == 0.0) return out;
  for (const auto& t : terms_) out.terms_.push_back(Term{t.p * scale, t.delay});
  return out;
}

QuasiPolynomial QuasiPolynomial::delayed(double tau) const {
  QuasiPolynomial out;
  for (const auto& t : terms_) out.merge(t.p, t.delay + tau);
  return out;
}

QuasiPolynomial QuasiPolynomial::normalized() const {
  if (terms_.empty()) return *this;
  const double least = terms_.front().delay;
  QuasiPolynomial out;
  for (const auto& t : terms_) out.terms_.push_back(Term{cleaned(t.p), t.delay - least});
  out.terms_.front().delay = 0.0;
  return out;
}

int QuasiPolynomial::principal_degree() const {
  return terms_.empty() ? -1 : cleaned(terms_.front().p).degree();
}

bool QuasiPolynomial::is_retarded() const {
  if (terms_.empty()) return false;
  const int n = principal_degree();
  for (size_t i = 1; i < terms_.size(); ++i)
    if (cleaned(terms_[i].p).degree() >= n) return false;
  return true;
}

QuasiPolynomial QuasiPolynomial::pruned(double relative) const {
  if (terms_.empty()) return *this;
  const double scale = max_abs(terms_.front().p);
  QuasiPolynomial out;
  for (size_t i = 0; i < terms_.size(); ++i)
    if (i == 0 || max_abs(terms_[i].p) > relative * scale) out.terms_.push_back(terms_[i]);
  return out;
}

std::vector<double> QuasiPolynomial::taylor(int count) const {
  std::vector<double> c(static_cast<size_t>(std::max(count, 0)), 0.0);
  for (const auto& t : terms_)
    for (int m = 0; m < count; ++m)
      for (int j = 0; j <= m && j <= t.p.degree(); ++j)
        c[static_cast<size_t>(m)] +=
            t.p.coefficient(j) * std::pow(-t.delay, m - j) / std::tgamma(m - j + 1.0);
  return c;
}

int QuasiPolynomial::order_at_origin(double relative) const {
  constexpr int kMaxOrder = 24;
  for (int m = 0; m < kMaxOrder; ++m) {
    double sum = 0, size = 0;
    for (const auto& t : terms_)
      for (int j = 0; j <= m && j <= t.p.degree(); ++j) {
        const double x = t.p.coefficient(j) * std::pow(-t.delay, m - j) / std::tgamma(m - j + 1.0);
        sum += x;
        size += std::abs(x);
      }
    if (std::abs(sum) > relative * size) return m;
  }
  return kMaxOrder;
}

std::string QuasiPolynomial::to_string(int precision) const {
  if (terms_.empty()) return "0";
  std::ostringstream out;
  out.precision(precision);
  for (size_t i = 0; i < terms_.size(); ++i) {
    if (i) out << " + ";
    out << "(" << terms_[i].p.to_string(precision) << ")";
    if (terms_[i].delay != 0.0) out << " e^{-" << terms_[i].delay << " s}";
  }
  return out.str();
}

int significant_degree(const Polynomial& p) {
  return cleaned(p).degree();
}

// Each bound term is c r^{k-n}, decreasing in r, so the condition at r holds beyond it.
double dominance_radius(const QuasiPolynomial& q, double sigma, double fraction) {
  const auto& terms = q.terms();
  const Polynomial& p0 = terms.front().p;
  const int n = p0.degree();
  const double target = fraction * std::abs(p0.coefficient(n));
  std::vector<double> bound(static_cast<size_t>(std::max(n, 0)), 0.0);
  for (const auto& term : terms) {
    const double factor = std::exp(-term.delay * sigma);
    const int top = &term == &terms.front() ? n - 1 : term.p.degree();
    for (int k = 0; k <= top; ++k)
      bound[static_cast<size_t>(k)] += factor * std::abs(term.p.coefficient(k));
  }
  const auto excess = [&](double r) {
    double total = 0;
    for (int k = 0; k < n; ++k) total += bound[static_cast<size_t>(k)] * std::pow(r, k - n);
    return total;
  };
  if (n == 0 || excess(1e-300) == 0.0) return 0.0;
  double hi = 1.0;
  while (excess(hi) > target && hi < 1e15) hi *= 2.0;
  double lo = hi / 2.0;
  if (excess(lo) <= target) return lo;
  for (int i = 0; i < 80; ++i) {
    const double mid = 0.5 * (lo + hi);
    (excess(mid) > target ? lo : hi) = mid;
  }
  return hi;
}

}  // namespace sliderlab::control
