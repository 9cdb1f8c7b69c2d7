#include "control/stability_verdict.h"

#include <algorithm>
#include <cmath>

namespace sliderlab::control {

namespace {

using cd = std::complex<double>;

}  // namespace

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
  const FrequencyRange range = frequency_range(L);
  // below the range's start the contour's indentation at s = 0 covers them (and a zero at
  // the origin shows there as spurious near-axis ones)
  for (const double omega : count_zeros_right_of(model.den, 0.0).on_line)
    if (omega >= range.omega_min) v.open_loop_axis_poles.push_back(omega);
  v.encirclements = clockwise_encirclements(L, v.origin_poles, range, v.open_loop_axis_poles);
  v.nyquist_unstable = v.open_loop_unstable + v.encirclements;
  v.nyquist_agrees = v.nyquist_unstable == closed.right;
  return v;
}

std::optional<CriticalGain> critical_gain(const LoopModel& model) {
  const Margins m = margins(model.loop());
  const Verdict nominal = stability(model, false);
  const double k = nominal.stable ? m.gain_margin : m.lower_gain_margin;
  if (!std::isfinite(k) || k <= 0) return std::nullopt;
  return CriticalGain{k, stability(model.with_gain(0.99 * k), false).stable,
                      stability(model.with_gain(1.01 * k), false).stable};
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
