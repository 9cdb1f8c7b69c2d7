#include "control/margins.h"

#include <algorithm>
#include <cmath>
#include <functional>
#include <limits>
#include <numbers>

namespace sliderlab::control {

namespace {

using cd = std::complex<double>;
constexpr double kPi = std::numbers::pi;

}  // namespace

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

FrequencyRange bode_band(const Margins& m, const FrequencyRange& range) {
  double low = std::numeric_limits<double>::infinity(), high = 0;
  const auto take = [&](double omega) {
    if (!(omega > 0)) return;  // NaN: no such crossover
    low = std::min(low, omega);
    high = std::max(high, omega);
  };
  for (const Crossing& c : m.gain_crossovers) take(c.omega);
  take(m.phase_crossover_omega);
  take(m.lower_phase_crossover_omega);
  if (high == 0) return {std::max(range.omega_min, 1e-3), range.omega_max};
  return {std::max(range.omega_min, low / 100), std::min(range.omega_max, 10 * high)};
}

}  // namespace sliderlab::control
