#include "control/analysis.h"

#include <algorithm>
#include <cmath>
#include <functional>
#include <numbers>
#include <sstream>
#include <stdexcept>

namespace sliderlab::control {

namespace {

using cd = std::complex<double>;
constexpr double kPi = std::numbers::pi;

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

const Polynomial kS{0.0, 1.0};

// Radius r beyond which |Q(s) - lead s^n| <= fraction |lead s^n| for every s with
// Re s >= sigma and |s| >= r (Q normalized and retarded). Each bound term is c r^{k-n},
// decreasing in r, so the condition at r holds beyond it.
double tail_radius(const QuasiPolynomial& q, double sigma, double fraction) {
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

// principal value of arg(b/a)
double phase_step(cd a, cd b) {
  return std::arg(b / a);
}

}  // namespace

// ---------------------------------------------------------------------------------------
// QuasiPolynomial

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

// ---------------------------------------------------------------------------------------
// zero counting

namespace {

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
  const double top = std::max(tail_radius(q, sigma, 0.5), 1e-3);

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
  const double radius = 1.01 * tail_radius(q, sigma, 1.0) + 1e-6;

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

// ---------------------------------------------------------------------------------------
// frequency response

std::vector<NyquistPoint> nyquist_curve(const QuasiRational& loop, double omega_min,
                                        double omega_max, int points_per_decade) {
  if (!(omega_min > 0) || !(omega_max > omega_min))
    throw std::invalid_argument("nyquist_curve: need 0 < omega_min < omega_max");
  const auto at = [&](double w) { return NyquistPoint{w, loop(cd(0.0, w))}; };
  const int count = std::max(
      2, static_cast<int>(std::ceil(std::log10(omega_max / omega_min) * points_per_decade)) + 1);
  std::vector<NyquistPoint> base;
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

FrequencyRange frequency_range(const QuasiRational& loop) {
  if (loop.den.is_zero() || loop.num.is_zero())
    throw std::invalid_argument("frequency_range: zero numerator or denominator");
  const QuasiPolynomial den = loop.den.normalized();
  if (!den.is_retarded())
    throw std::invalid_argument("frequency_range: the loop's denominator is not retarded");
  const Polynomial& p0 = den.terms().front().p;
  const int n = p0.degree();
  int top_num = -1;
  for (const auto& t : loop.num.terms()) top_num = std::max(top_num, cleaned(t.p).degree());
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
  double w = std::max(1.0, tail_radius(den, 0.0, 0.5));
  while (magnitude_bound(w) > 1e-3 && w < 1e7) w *= 1.5;
  return FrequencyRange{1e-4, w};
}

Margins margins(const QuasiRational& loop) {
  return margins(loop, frequency_range(loop));
}

Margins margins(const QuasiRational& loop, const FrequencyRange& range) {
  const auto L = [&](double w) { return loop(cd(0.0, w)); };
  const auto bisect = [&](double a, double b, const std::function<double(double)>& f) {
    double fa = f(a);
    for (int i = 0; i < 200 && b - a > 1e-15 * b; ++i) {
      const double m = 0.5 * (a + b);
      const double fm = f(m);
      if (fm == 0.0) return m;
      if ((fm < 0) == (fa < 0)) {
        a = m;
        fa = fm;
      } else {
        b = m;
      }
    }
    return 0.5 * (a + b);
  };
  const auto log_gain = [&](double w) { return std::log(std::abs(L(w))); };
  const auto imag = [&](double w) { return L(w).imag(); };

  Margins m;
  const std::vector<NyquistPoint> curve = nyquist_curve(loop, range.omega_min, range.omega_max, 60);
  for (size_t i = 1; i < curve.size(); ++i) {
    const NyquistPoint& a = curve[i - 1];
    const NyquistPoint& b = curve[i];
    const double ga = std::log(std::abs(a.value)), gb = std::log(std::abs(b.value));
    if ((ga > 0) != (gb > 0)) {
      const double w = bisect(a.omega, b.omega, log_gain);
      m.gain_crossovers.push_back({w, L(w)});
    }
    if ((a.value.imag() > 0) != (b.value.imag() > 0) &&
        (a.value.real() < 0 || b.value.real() < 0)) {
      const double w = bisect(a.omega, b.omega, imag);
      const cd value = L(w);
      if (value.real() < 0) m.phase_crossovers.push_back({w, value});
    }
  }
  for (const Crossing& c : m.phase_crossovers) {
    const double k = 1.0 / std::abs(c.value);
    if (k > 1 && k < m.gain_margin) {
      m.gain_margin = k;
      m.phase_crossover_omega = c.omega;
    }
    if (k < 1 && k > m.lower_gain_margin) {
      m.lower_gain_margin = k;
      m.lower_phase_crossover_omega = c.omega;
    }
  }
  for (const Crossing& c : m.gain_crossovers) {
    double pm = std::arg(c.value) + kPi;  // (0, 2 pi]
    const double around = pm >= 2 * kPi ? pm - 2 * kPi : pm;
    if (pm > kPi) pm -= 2 * kPi;
    if (pm < m.phase_margin) {
      m.phase_margin = pm;
      m.gain_crossover_omega = c.omega;
    }
    const double delay = around / c.omega;
    if (delay < m.delay_margin) {
      m.delay_margin = delay;
      m.delay_margin_omega = c.omega;
    }
  }
  return m;
}

int clockwise_encirclements(const QuasiRational& loop, int origin_order,
                            const FrequencyRange& range) {
  const auto F = [&](double w) { return 1.0 + loop(cd(0.0, w)); };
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
  for (int i = 1; i < count; ++i) {
    const double w = start * std::pow(range.omega_max / start, i / (count - 1.0));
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

// ---------------------------------------------------------------------------------------
// loops as realised

LoopModel LoopModel::with_gain(double k) const {
  LoopModel out = *this;
  out.num = num * k;
  return out;
}

LoopModel smith_velocity_loop(const TransferFunction& c0v, const PlantModel& plant) {
  const QuasiPolynomial n(c0v.num);
  LoopModel m;
  m.name = "velocity";
  m.description = "L_v = C_v P, C_v = M^ C0v / (1 + C0v (1 - e^{-Td^ s})/s)";
  // the plant integrator times the controller's characteristic d + n (1 - e^{-Td^ s})/s
  m.den = (QuasiPolynomial(c0v.den * kS) + n - n.delayed(plant.model_delay)).pruned();
  m.num = QuasiPolynomial(c0v.num * (plant.model_mass / plant.mass), plant.delay);
  return m;
}

LoopModel smith_position_loop(const TransferFunction& c0p, const TransferFunction& c0v,
                              const TransferFunction& t0v, const PlantModel& plant) {
  const QuasiPolynomial inner = smith_velocity_loop(c0v, plant).characteristic();
  const Polynomial& tn = t0v.num;
  const Polynomial& td = t0v.den;
  // C0p's d_p and one copy of T0v's t_d times (1 + C0p (1 - T0v e^{-Td^ s})/s), times s:
  // the position integrator
  const QuasiPolynomial controller = QuasiPolynomial(c0p.den * td * kS) +
                                     QuasiPolynomial(c0p.num * td) -
                                     QuasiPolynomial(c0p.num * tn, plant.model_delay);
  LoopModel m;
  m.name = "position";
  m.description = "L_p = C_p T_v / s, C_p = C0p / (1 + C0p (1 - T0v e^{-Td^ s})/s)";
  m.den = (controller * inner).pruned();
  m.num = QuasiPolynomial(c0p.num * td * c0v.num * (plant.model_mass / plant.mass), plant.delay);
  m.hidden_modes = td;
  return m;
}

LoopModel classical_velocity_loop(const TransferFunction& cv, double scale,
                                  const PlantModel& plant) {
  LoopModel m;
  m.name = "velocity";
  m.description = "L_v = C_v P, C_v = scale C(s)";
  m.den = QuasiPolynomial(cv.den * kS * plant.mass);
  m.num = QuasiPolynomial(cv.num * scale, plant.delay);
  return m;
}

LoopModel classical_position_loop(const TransferFunction& cp, const TransferFunction& cv,
                                  double scale, const PlantModel& plant) {
  const QuasiPolynomial inner = classical_velocity_loop(cv, scale, plant).characteristic();
  LoopModel m;
  m.name = "position";
  m.description = "L_p = C_p T_v / s";
  m.den = QuasiPolynomial(cp.den * kS) * inner;
  m.num = QuasiPolynomial(cp.num * cv.num * scale, plant.delay);
  return m;
}

LoopModel classical_actuator_loop(const TransferFunction& cp, const TransferFunction& cv,
                                  double scale, const PlantModel& plant) {
  LoopModel m;
  m.name = "actuator";
  m.description = "L_u = C_v P (1 + C_p/s)";
  m.den = QuasiPolynomial(cv.den * kS * plant.mass * cp.den * kS);
  m.num = QuasiPolynomial(cv.num * scale * (cp.den * kS + cp.num), plant.delay);
  return m;
}

// ---------------------------------------------------------------------------------------
// verdict

Verdict stability(const LoopModel& model, bool with_rightmost) {
  Verdict v;
  const QuasiPolynomial delta = model.characteristic();
  const ZeroCount closed = count_zeros_right_of(delta, 0.0);
  v.unstable_roots = closed.right;
  v.axis_roots = closed.on_line;
  v.count_residual = closed.residual;
  std::vector<cd> hidden = model.hidden_modes.roots();
  for (const cd r : hidden) {
    if (r.real() > 1e-9)
      ++v.unstable_roots;
    else if (r.real() > -1e-9)
      v.axis_roots.push_back(std::abs(r.imag()));
  }
  v.stable = v.unstable_roots == 0 && v.axis_roots.empty();
  if (with_rightmost) {
    v.rightmost = rightmost_roots(delta);
    // the hidden modes are stable blocks; list one if it is further right than those found
    for (const cd r : hidden) {
      auto& roots = v.rightmost.roots;
      if (r.imag() < 0 || roots.empty() || r.real() <= roots.back().real()) continue;
      bool known = false;
      for (const cd x : roots) known = known || std::abs(x - r) <= 1e-2 * (1.0 + std::abs(r));
      if (known) continue;
      const auto at =
          std::find_if(roots.begin(), roots.end(), [&](cd x) { return x.real() < r.real(); });
      const auto index = at - roots.begin();
      roots.insert(at, r);
      v.rightmost.multiplicity.insert(v.rightmost.multiplicity.begin() + index, 1);
      roots.pop_back();
      v.rightmost.multiplicity.pop_back();
    }
  }

  // Nyquist: Z = P + N with the origin indented around
  const QuasiRational L = model.loop();
  const int den_order = model.den.order_at_origin();
  v.origin_poles = std::max(0, den_order - model.num.order_at_origin());
  // den's zeros at the origin lie left of the indented contour; step just past them
  v.open_loop_unstable = count_zeros_right_of(model.den, den_order > 0 ? 1e-5 : 0.0).right;
  v.encirclements = clockwise_encirclements(L, v.origin_poles, frequency_range(L));
  v.nyquist_unstable = v.open_loop_unstable + v.encirclements;
  v.nyquist_agrees = v.nyquist_unstable == closed.right;
  return v;
}

LoopAnalysis analyze(const LoopModel& model) {
  LoopAnalysis a;
  a.model = model;
  const QuasiRational L = model.loop();
  const FrequencyRange range = frequency_range(L);
  a.margins = margins(L, range);
  a.verdict = stability(model);
  a.nyquist = nyquist_curve(L, 1e-3, range.omega_max, 100);
  // the exact crossovers belong on the curve
  for (const auto* crossings : {&a.margins.gain_crossovers, &a.margins.phase_crossovers})
    for (const Crossing& c : *crossings)
      if (c.omega > 1e-3) a.nyquist.push_back({c.omega, c.value});
  std::sort(a.nyquist.begin(), a.nyquist.end(),
            [](const NyquistPoint& x, const NyquistPoint& y) { return x.omega < y.omega; });
  return a;
}

}  // namespace sliderlab::control
