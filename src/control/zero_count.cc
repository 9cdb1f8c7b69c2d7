#include "control/zero_count.h"

#include <algorithm>
#include <cmath>
#include <numbers>
#include <stdexcept>
#include <utility>

namespace sliderlab::control {

namespace {

using cd = std::complex<double>;
constexpr double kPi = std::numbers::pi;

struct PhaseWalk {
  const QuasiPolynomial& q;
  double sigma;
  std::vector<double> on_line;
  int evaluations = 0;

  cd at(double omega) {
    ++evaluations;
    const cd s(sigma, omega);
    const cd value = q(s);
    if (std::abs(value) <= 1e-12 * q.magnitude(s)) note_root(omega);
    return value;
  }
  void note_root(double omega) {
    for (double w : on_line)
      if (std::abs(w - omega) <= 1e-7 * std::max(1.0, omega)) return;
    on_line.push_back(omega);
  }
  // phase change from a to b, bisecting until no step exceeds 0.3 rad
  double change(double a, cd fa, double b, cd fb, int depth) {
    if (fa == 0.0 || fb == 0.0) return 0.0;  // an exact zero on the line; counted apart
    const double d = phase_step(fa, fb);
    if (std::abs(d) <= 0.3) return d;
    if (depth > 70 || b - a <= 1e-14 * std::max(1.0, b)) {
      // the phase jumps over a vanishing interval: a zero on the line
      note_root(0.5 * (a + b));
      return d;
    }
    const double m = 0.5 * (a + b);
    const cd fm = at(m);
    return change(a, fa, m, fm, depth + 1) + change(m, fm, b, fb, depth + 1);
  }
};

ZeroCount count_on_line(const QuasiPolynomial& q, double sigma) {
  const Polynomial& p0 = q.terms().front().p;
  const int n = p0.degree();
  ZeroCount result;
  if (n <= 0) return result;
  const double lead = p0.coefficient(n);
  const double tau_max = q.terms().back().delay;
  const double top = std::max(dominance_radius(q, sigma, 0.5), 1e-3);

  // a uniform grid fine for the fastest delay term, and a logarithmic one near w = 0
  const double step = std::min(top / 400.0, tau_max > 0 ? 0.2 / tau_max : top);
  std::vector<double> grid;
  for (int k = 200; k >= 1; --k) grid.push_back(step * std::pow(10.0, -k / 20.0));
  const auto count = static_cast<long>(std::ceil(top / step));
  for (long i = 0; i <= count; ++i) grid.push_back(std::min(top, static_cast<double>(i) * step));
  grid.push_back(0.0);
  std::sort(grid.begin(), grid.end());
  grid.erase(std::unique(grid.begin(), grid.end()), grid.end());

  PhaseWalk walk{q, sigma, {}, 0};
  double total = 0;
  cd previous = walk.at(grid.front());
  for (size_t i = 1; i < grid.size(); ++i) {
    const cd value = walk.at(grid[i]);
    total += walk.change(grid[i - 1], previous, grid[i], value, 0);
    previous = value;
  }
  // beyond `top` Delta / (lead s^n) stays within 1/2 of 1: the rest of the change is exact
  const cd s_top(sigma, top);
  total +=
      n * (kPi / 2 - std::atan2(top, sigma)) - std::arg(previous / (lead * std::pow(s_top, n)));

  const double raw = n / 2.0 - total / kPi;
  result.right = static_cast<int>(std::lround(raw));
  result.residual = std::abs(raw - result.right);
  result.on_line = walk.on_line;
  result.evaluations = walk.evaluations;
  return result;
}

}  // namespace

ZeroCount count_zeros_right_of(const QuasiPolynomial& quasi, double sigma) {
  if (quasi.is_zero()) throw std::invalid_argument("count_zeros_right_of: zero quasi-polynomial");
  const QuasiPolynomial q = quasi.normalized();
  if (!q.is_retarded())
    throw std::invalid_argument(
        "count_zeros_right_of: not retarded (a delayed term has the "
        "highest degree): " +
        quasi.to_string());
  ZeroCount first = count_on_line(q, sigma);
  if (first.on_line.empty()) return first;
  // count the zeros strictly right of the line: step just past those on it
  ZeroCount shifted = count_on_line(q, sigma + 1e-7 * std::max(1.0, std::abs(sigma)));
  shifted.on_line = first.on_line;
  std::sort(shifted.on_line.begin(), shifted.on_line.end());
  shifted.evaluations += first.evaluations;
  return shifted;
}

RightmostRoots rightmost_roots(const QuasiPolynomial& quasi, int how_many) {
  RightmostRoots result;
  if (quasi.is_zero()) return result;
  const QuasiPolynomial q = quasi.normalized();
  // a k-fold root comes out as k points ~eps^{1/k} apart: report their mean and k
  const auto keep_upper = [&](const std::vector<cd>& raw) {
    std::vector<std::pair<cd, int>> clusters;
    std::vector<bool> used(raw.size(), false);
    for (size_t i = 0; i < raw.size(); ++i) {
      if (used[i]) continue;
      cd sum = 0;
      int members = 0;
      for (size_t j = i; j < raw.size(); ++j)
        if (!used[j] && std::abs(raw[j] - raw[i]) <= 1e-2 * (1.0 + std::abs(raw[i]))) {
          used[j] = true;
          sum += raw[j];
          ++members;
        }
      clusters.emplace_back(sum / static_cast<double>(members), members);
    }
    std::sort(clusters.begin(), clusters.end(), [](const auto& a, const auto& b) {
      return a.first.real() != b.first.real() ? a.first.real() > b.first.real()
                                              : a.first.imag() > b.first.imag();
    });
    for (const auto& [r, k] : clusters) {
      if (r.imag() < -1e-9 * std::max(1.0, std::abs(r)) ||
          static_cast<int>(result.roots.size()) >= how_many)
        continue;
      result.roots.emplace_back(
          r.real(), std::abs(r.imag()) <= 1e-9 * std::max(1.0, std::abs(r)) ? 0.0 : r.imag());
      result.multiplicity.push_back(k);
    }
  };
  if (!q.has_delays()) {
    keep_upper(q.terms().front().p.roots());
    result.verified = true;
    return result;
  }
  if (!q.is_retarded()) return result;

  // a left edge with at least one zero to its right
  const double tau_max = q.terms().back().delay;
  double sigma = 0;
  while (count_zeros_right_of(q, sigma).right == 0) {
    sigma = sigma == 0 ? -0.5 : 2 * sigma;
    if (sigma * tau_max < -14) return result;
  }
  const double radius = 1.01 * dominance_radius(q, sigma, 1.0) + 1e-6;

  // Newton from a grid over the region that holds every zero right of sigma
  std::vector<cd> found;
  constexpr int kRe = 32, kIm = 64;
  for (int i = 0; i <= kRe; ++i)
    for (int k = 0; k <= kIm; ++k) {
      cd s(sigma + (radius - sigma) * i / kRe, radius * k / kIm);
      bool converged = false;
      for (int it = 0; it < 100; ++it) {
        const cd f = q(s), df = q.derivative(s);
        if (df == 0.0 || !std::isfinite(std::abs(s))) break;
        const cd next = s - f / df;
        const bool small = std::abs(next - s) <= 1e-14 * (1.0 + std::abs(s));
        s = next;
        if (small) {
          converged = true;
          break;
        }
        if (s.real() < sigma - 1.0 - std::abs(sigma) || std::abs(s) > 4.0 * radius) break;
      }
      if (!std::isfinite(std::abs(s)) || s.real() < sigma - 1e-9 * (1.0 + std::abs(sigma)))
        continue;
      if (!converged && std::abs(q(s)) > 1e-8 * q.magnitude(s)) continue;
      if (std::abs(q(s)) > 1e-6 * q.magnitude(s)) continue;
      const cd root(s.real(), std::abs(s.imag()) < 1e-10 * (1.0 + std::abs(s)) ? 0.0 : s.imag());
      bool duplicate = false;
      for (const cd r : found)
        if (std::abs(r - root) <= 1e-6 * (1.0 + std::abs(root)) ||
            std::abs(std::conj(r) - root) <= 1e-6 * (1.0 + std::abs(root)))
          duplicate = true;
      if (!duplicate) found.push_back(root);
    }
  std::vector<cd> all = found;
  for (const cd r : found)
    if (r.imag() != 0.0) all.push_back(std::conj(r));
  keep_upper(all);
  // Newton's points are distinct approximations, not a multiplicity
  std::fill(result.multiplicity.begin(), result.multiplicity.end(), 1);
  if (result.roots.empty()) return result;
  const double top = result.roots.front().real();
  const double eps = 1e-6 * (1.0 + std::abs(top));
  result.verified = count_zeros_right_of(q, top + eps).right == 0 &&
                    count_zeros_right_of(q, top - eps).right >= 1;
  return result;
}

}  // namespace sliderlab::control
