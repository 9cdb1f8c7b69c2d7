#include "control/frequency_response.h"

#include <algorithm>
#include <cmath>
#include <functional>
#include <limits>
#include <numbers>
#include <stdexcept>

#include "util/decimal.h"
#include "util/interrupt.h"
#include "util/work_limits.h"

namespace sliderlab::control {

namespace {

using cd = std::complex<double>;
constexpr double kPi = std::numbers::pi;
constexpr double kInf = std::numeric_limits<double>::infinity();

// counts the evaluations of one response against the work limit; a loop of huge gain or
// delay would otherwise be refined for minutes and gigabytes
class PointBudget {
 public:
  explicit PointBudget(const char* what) : what_(what) {}
  void spend() {
    if (static_cast<double>(++spent_) > util::work_limits().frequency_points)
      throw FrequencyPointLimit(std::string(what_) + ": more than " +
                                util::shortest_decimal(util::work_limits().frequency_points) +
                                " frequency points (a very large loop gain or gain x delay); " +
                                "lower the gains, or --force for 100 times more");
    if ((spent_ & 0xfff) == 0) util::throw_if_interrupted();
  }

 private:
  const char* what_;
  unsigned long spent_ = 0;
};

}  // namespace

std::vector<NyquistPoint> nyquist_curve(const QuasiRational& loop, double omega_min,
                                        double omega_max, int points_per_decade) {
  if (!(omega_min > 0) || !(omega_max > omega_min))
    throw std::invalid_argument("nyquist_curve: need 0 < omega_min < omega_max");
  PointBudget budget("Nyquist curve");
  const auto at = [&](double w) {
    budget.spend();
    return NyquistPoint{w, loop(cd(0.0, w))};
  };
  const int count = std::max(
      2, static_cast<int>(std::ceil(std::log10(omega_max / omega_min) * points_per_decade)) + 1);
  std::vector<NyquistPoint> base;
  base.reserve(static_cast<size_t>(count));
  for (int i = 0; i < count; ++i)
    base.push_back(at(omega_min * std::pow(omega_max / omega_min, i / (count - 1.0))));

  std::vector<NyquistPoint> out{base.front()};
  const std::function<void(const NyquistPoint&, const NyquistPoint&, int)> refine =
      [&](const NyquistPoint& a, const NyquistPoint& b, int depth) {
        const double small = std::min(std::abs(a.value), std::abs(b.value));
        const bool far = std::abs(b.value - a.value) > 0.02 * (1.0 + small);
        const bool turns = small > 1e-2 && std::abs(phase_step(a.value, b.value)) > 0.2;
        if (depth < 24 && (far || turns)) {
          const NyquistPoint m = at(std::sqrt(a.omega * b.omega));
          refine(a, m, depth + 1);
          refine(m, b, depth + 1);
          return;
        }
        out.push_back(b);
      };
  for (size_t i = 1; i < base.size(); ++i) refine(base[i - 1], base[i], 0);
  return out;
}

namespace {

double largest_delay(const QuasiRational& loop) {
  double tau = 0;
  for (const auto* q : {&loop.num, &loop.den})
    for (const auto& t : q->terms()) tau = std::max(tau, std::abs(t.delay));
  return tau;
}

BodePoint bode_point(double omega, cd L, double phase) {
  const double one_plus = 20 * std::log10(std::abs(1.0 + L));
  const double gain = 20 * std::log10(std::abs(L));
  return {omega, gain, phase * 180 / kPi, -one_plus, gain - one_plus};
}

}  // namespace

std::vector<BodePoint> bode_response(const QuasiRational& loop, double omega_min, double omega_max,
                                     int origin_order, const std::vector<double>& include,
                                     int points_per_decade) {
  if (!(omega_min > 0) || !(omega_max > omega_min) || points_per_decade < 1)
    throw std::invalid_argument("bode_response: need 0 < omega_min < omega_max");
  const int count = std::max(
      2, static_cast<int>(std::ceil(std::log10(omega_max / omega_min) * points_per_decade)) + 1);
  std::vector<double> grid;
  grid.reserve(static_cast<size_t>(count) + include.size());
  for (int i = 0; i < count; ++i)
    grid.push_back(omega_min * std::pow(omega_max / omega_min, i / (count - 1.0)));
  grid.back() = omega_max;
  for (double w : include)
    if (w > omega_min && w < omega_max) grid.push_back(w);
  std::sort(grid.begin(), grid.end());
  grid.erase(std::unique(grid.begin(), grid.end()), grid.end());

  const double widest = largest_delay(loop) > 0 ? kBodePhaseStep / largest_delay(loop) : kInf;
  PointBudget budget("Bode response");
  const auto L = [&](double w) {
    budget.spend();
    return loop(cd(0.0, w));
  };
  cd previous = L(grid.front());
  // the branch nearest the low-frequency asymptote's -k 90 deg
  const double asymptote = -origin_order * kPi / 2;
  double phase = std::arg(previous);
  phase += 2 * kPi * std::round((asymptote - phase) / (2 * kPi));
  std::vector<BodePoint> out{bode_point(grid.front(), previous, phase)};
  const std::function<void(double, double, cd, int)> walk = [&](double a, double b, cd Lb,
                                                                int depth) {
    const double step = phase_step(previous, Lb);
    if (depth < 40 && (std::abs(step) > kBodePhaseStep || b - a > widest)) {
      const double m = std::sqrt(a * b);
      walk(a, m, L(m), depth + 1);
      walk(m, b, Lb, depth + 1);
      return;
    }
    phase += phase_step(previous, Lb);
    previous = Lb;
    out.push_back(bode_point(b, Lb, phase));
  };
  for (size_t i = 1; i < grid.size(); ++i) walk(grid[i - 1], grid[i], L(grid[i]), 0);
  return out;
}

FrequencyRange frequency_range(const QuasiRational& loop) {
  if (loop.den.is_zero() || loop.num.is_zero())
    throw std::invalid_argument("frequency_range: zero numerator or denominator");
  const QuasiPolynomial den = loop.den.normalized();
  if (!den.is_retarded())
    throw std::invalid_argument("frequency_range: the loop's denominator is not retarded");
  const Polynomial& p0 = den.terms().front().p;
  const int n = p0.degree();
  int top_num = -1;
  for (const auto& t : loop.num.terms()) top_num = std::max(top_num, significant_degree(t.p));
  if (top_num >= n) throw std::invalid_argument("frequency_range: the loop is not strictly proper");
  // |num(j w)| <= sum |c_k| w^k, |den(j w)| >= |lead| w^n / 2 beyond the tail radius
  std::vector<double> bound(static_cast<size_t>(top_num) + 1, 0.0);
  for (const auto& t : loop.num.terms())
    for (int k = 0; k <= t.p.degree() && k <= top_num; ++k)
      bound[static_cast<size_t>(k)] += std::abs(t.p.coefficient(k));
  const double lead = std::abs(p0.coefficient(n));
  const auto magnitude_bound = [&](double w) {
    double total = 0;
    for (int k = 0; k <= top_num; ++k) total += bound[static_cast<size_t>(k)] * std::pow(w, k - n);
    return total / (0.5 * lead);
  };
  double w = std::max(1.0, dominance_radius(den, 0.0, 0.5));
  while (magnitude_bound(w) > 1e-3 && w < 1e7) w *= 1.5;
  return FrequencyRange{1e-4, w};
}

int clockwise_encirclements(const QuasiRational& loop, int origin_order,
                            const FrequencyRange& range, const std::vector<double>& axis_poles) {
  PointBudget budget("Nyquist encirclement count");
  const auto F = [&](double w) {
    budget.spend();
    return 1.0 + loop(cd(0.0, w));
  };
  const double start = range.omega_min;
  const int count = static_cast<int>(std::ceil(std::log10(range.omega_max / start) * 100)) + 1;
  const std::function<double(double, cd, double, cd, int)> change = [&](double a, cd fa, double b,
                                                                        cd fb, int depth) {
    const double d = phase_step(fa, fb);
    if (std::abs(d) <= 0.3 || depth > 50) return d;
    const double m = 0.5 * (a + b);
    const cd fm = F(m);
    return change(a, fa, m, fm, depth + 1) + change(m, fm, b, fb, depth + 1);
  };
  double total = 0;
  double w_prev = start;
  const cd f_start = F(start);
  cd f_prev = f_start;
  std::vector<double> poles;
  for (const double w : axis_poles)
    if (w > start && w < range.omega_max) poles.push_back(w);
  std::sort(poles.begin(), poles.end());
  size_t next_pole = 0;
  constexpr double kArc = 1e-7;  // the arc's radius, relative to w_p
  for (int i = 1; i < count; ++i) {
    const double w = start * std::pow(range.omega_max / start, i / (count - 1.0));
    // up to each pole below w, around it clockwise (arg L: -pi), on from just past it
    while (next_pole < poles.size() && poles[next_pole] <= w) {
      const double below = poles[next_pole] * (1 - kArc), above = poles[next_pole] * (1 + kArc);
      ++next_pole;
      if (below <= w_prev) continue;  // two poles closer than the arc: the first one's
      const cd f_below = F(below), f_above = F(above);
      total += change(w_prev, f_prev, below, f_below, 0);
      const double raw = std::arg(f_above / f_below);
      total += raw - 2 * kPi * std::round((raw + kPi) / (2 * kPi));
      w_prev = above;
      f_prev = f_above;
    }
    const cd f = F(w);
    total += change(w_prev, f_prev, w, f, 0);
    w_prev = w;
    f_prev = f;
  }
  total -= std::arg(f_prev);  // |L| < 1e-3 beyond: 1 + L goes to 1 without turning
  // the indentation around s = 0 joins conj(F(j start)) to F(j start): -k pi up to the ends
  const double phi = std::arg(f_start);
  const double turns = std::round((-origin_order * kPi - 2 * phi) / (2 * kPi));
  const double indent = 2 * phi + 2 * kPi * turns;
  const double whole = 2 * total + indent;  // counterclockwise change of arg(1 + L)
  return static_cast<int>(std::lround(-whole / (2 * kPi)));
}

}  // namespace sliderlab::control
