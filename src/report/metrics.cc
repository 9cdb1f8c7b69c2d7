#include "report/metrics.h"

#include <algorithm>
#include <cmath>
#include <complex>
#include <cstdio>
#include <nlohmann/json.hpp>
#include <unsupported/Eigen/FFT>

namespace sliderlab::report {
namespace {

constexpr double kBand = 0.02;           // settling band, fraction of |final reference|
constexpr size_t kMinFrequencyRows = 8;  // fewer tail rows: no frequency

std::string quantity(double x, const char* unit) {
  char buffer[48];
  std::snprintf(buffer, sizeof buffer, "%.3g %s", x, unit);
  return buffer;
}
std::string newtons(double x) {
  return quantity(x, "N");
}

struct Range {
  double low = INFINITY;
  double high = -INFINITY;
  void add(double x) {
    low = std::min(low, x);
    high = std::max(high, x);
  }
  double span() const { return high >= low ? high - low : 0.0; }
};

// the effort metrics, over every row
void measure_effort(const std::vector<TraceRow>& rows, Metrics& m) {
  double sum_squares = 0;
  for (size_t i = 0; i < rows.size(); ++i) {
    sum_squares += rows[i].u * rows[i].u;
    m.u_peak = std::max(m.u_peak, std::abs(rows[i].u));
    if (i > 0) m.u_total_variation += std::abs(rows[i].u - rows[i - 1].u);
  }
  m.u_rms = std::sqrt(sum_squares / static_cast<double>(rows.size()));
}

// stalled: friction somewhere and the force on the body apart from it never above break-away
void measure_stall(const std::vector<TraceRow>& rows, const std::vector<double>& breakaway,
                   Metrics& m) {
  if (breakaway.size() != rows.size()) return;
  double least_margin = INFINITY;
  size_t closest = 0;
  for (size_t i = 0; i < rows.size(); ++i) {
    const double applied = std::abs(rows[i].u_delayed + rows[i].F_comp + rows[i].d);
    m.peak_applied_force = std::max(m.peak_applied_force, applied);
    m.breakaway_force = std::max(m.breakaway_force, breakaway[i]);
    if (breakaway[i] - applied < least_margin) {
      least_margin = breakaway[i] - applied;
      closest = i;
    }
  }
  m.stalled = m.breakaway_force > 0 && least_margin >= 0;
  if (m.stalled) {
    const TraceRow& r = rows[closest];
    char at[48];
    std::snprintf(at, sizeof at, "%.4g s", r.t);
    m.stall =
        "the force on the body apart from friction, |u_delayed + F_comp + d|, never exceeds "
        "the break-away force (closest at t = " +
        std::string(at) + ": " + newtons(std::abs(r.u_delayed + r.F_comp + r.d)) + " against " +
        newtons(breakaway[closest]) + ")";
  }
}

// settled: inside the band to the end and a quiet tail; also fills the settling time
void judge_settling(const std::vector<TraceRow>& rows, const std::vector<double>& error,
                    double final_reference, Metrics& m) {
  const double band = kBand * std::abs(final_reference);
  long last_outside = -1;
  for (size_t i = 0; i < rows.size(); ++i)
    if (std::abs(error[i]) > band) last_outside = static_cast<long>(i);
  const double force_scale = m.breakaway_force > 0 ? m.breakaway_force : m.u_peak;
  const double force_limit = kQuietForceFraction * force_scale;
  std::string why;
  const auto add = [&](const std::string& reason) { why += (why.empty() ? "" : "; ") + reason; };
  if (static_cast<size_t>(last_outside + 1) >= rows.size()) add("ends outside the 2 % band");
  if (m.tail_error_pp > band)
    add("tail error swings " +
        quantity(m.tail_error_pp, m.tracked == TrackedSignal::position ? "m" : "m/s") +
        " p-p, more than 2 % of the reference");
  if (m.tail_u_pp > force_limit)
    add("tail command u swings " + newtons(m.tail_u_pp) + " p-p, more than " +
        newtons(force_limit));
  if (m.tail_f_hat_pp > force_limit)
    add("tail F_hat swings " + newtons(m.tail_f_hat_pp) + " p-p, more than " +
        newtons(force_limit));
  m.settled = why.empty();
  m.not_settled = why;
  if (!why.empty()) return;
  m.settling_time_2pct =
      last_outside < 0 ? rows.front().t : rows[static_cast<size_t>(last_outside) + 1].t;
}

}  // namespace

std::optional<double> dominant_frequency(std::vector<double> x, double dt) {
  const size_t n = x.size();
  if (n < kMinFrequencyRows || !(dt > 0)) return std::nullopt;
  // remove the least-squares line a + b (k - mid)
  const double mid = 0.5 * static_cast<double>(n - 1);
  double mean = 0, slope_num = 0, slope_den = 0;
  for (double v : x) mean += v;
  mean /= static_cast<double>(n);
  for (size_t k = 0; k < n; ++k) {
    const double s = static_cast<double>(k) - mid;
    slope_num += s * (x[k] - mean);
    slope_den += s * s;
  }
  const double slope = slope_num / slope_den;
  bool any = false;
  for (size_t k = 0; k < n; ++k) {
    x[k] -= mean + slope * (static_cast<double>(k) - mid);
    any = any || x[k] != 0.0;
    // Hann window
    x[k] *= 0.5 - 0.5 * std::cos(2 * M_PI * static_cast<double>(k) / static_cast<double>(n - 1));
  }
  if (!any) return std::nullopt;
  // zero-padded to a power of two: a prime length would cost O(n^2)
  size_t padded = 1;
  while (padded < n) padded *= 2;
  x.resize(padded, 0.0);
  Eigen::FFT<double> fft;
  std::vector<std::complex<double>> spectrum;
  fft.fwd(spectrum, x);
  const size_t half = padded / 2;
  size_t peak = 1;
  for (size_t k = 2; k <= half; ++k)
    if (std::abs(spectrum[k]) > std::abs(spectrum[peak])) peak = k;
  double offset = 0;
  if (peak > 1 && peak < half) {
    const double a = std::abs(spectrum[peak - 1]);
    const double b = std::abs(spectrum[peak]);
    const double c = std::abs(spectrum[peak + 1]);
    const double curvature = a - 2 * b + c;
    if (curvature < 0) offset = 0.5 * (a - c) / curvature;
  }
  return (static_cast<double>(peak) + offset) / (static_cast<double>(padded) * dt);
}

Metrics compute_metrics(const Trace& trace, TrackedSignal tracked, double reference_delay,
                        const std::vector<double>& breakaway) {
  Metrics m;
  m.tracked = tracked;
  const auto& rows = trace.rows;
  if (rows.empty()) return m;
  const bool position = tracked == TrackedSignal::position;
  const auto reference = [&](const TraceRow& r) { return position ? r.r_p : r.r_v; };
  const auto output = [&](const TraceRow& r) { return position ? r.p : r.v; };
  std::vector<double> error(rows.size());
  for (size_t i = 0; i < rows.size(); ++i) error[i] = reference(rows[i]) - output(rows[i]);

  for (size_t i = 0; i + 1 < rows.size(); ++i) {
    const double e = error[i];
    const double dt = rows[i + 1].t - rows[i].t;
    m.iae += std::abs(e) * dt;
    m.ise += e * e * dt;
  }
  // rows are evenly spaced by dt, each one tick long
  const double dt = rows.size() > 1 ? rows[1].t - rows[0].t : 0.0;
  m.duration = static_cast<double>(rows.size()) * dt;
  m.final_error = error.back();
  // the last 10 % of the ticks; the margin keeps a row on the boundary despite rounding
  const double tail_start = rows.front().t + 0.9 * m.duration - 1e-9 * dt;

  measure_effort(rows, m);
  measure_stall(rows, breakaway, m);

  const double final_reference = reference(rows.back());
  bool constant_tail = true;
  double sum = 0;
  double sum_delayed = 0;
  Range e_range, v_range, u_range, f_hat_range;
  std::vector<double> tail_error;
  const long lag = dt > 0 ? std::lround(reference_delay / dt) : 0;
  for (size_t i = 0; i < rows.size(); ++i) {
    const TraceRow& r = rows[i];
    if (r.t < tail_start) continue;
    if (reference(r) != final_reference) constant_tail = false;
    const double e = std::abs(error[i]);
    sum += e;
    m.max_tail_error = std::max(m.max_tail_error, e);
    // the delayed reference is the row Td earlier
    const long j = static_cast<long>(i) - lag;
    const double delayed_reference = j >= 0 ? reference(rows[static_cast<size_t>(j)]) : 0.0;
    sum_delayed += std::abs(delayed_reference - output(r));
    e_range.add(error[i]);
    v_range.add(r.v);
    u_range.add(r.u);
    f_hat_range.add(r.F_hat);
    tail_error.push_back(error[i]);
  }
  const size_t count = tail_error.size();
  m.steady_state_error = count ? sum / static_cast<double>(count) : 0.0;
  m.steady_state_error_delayed = count ? sum_delayed / static_cast<double>(count) : 0.0;
  m.tail_error_pp = e_range.span();
  m.tail_velocity_pp = v_range.span();
  m.tail_u_pp = u_range.span();
  m.tail_f_hat_pp = f_hat_range.span();
  m.tail_error_frequency_hz = dominant_frequency(std::move(tail_error), dt);

  if (final_reference != 0.0 && constant_tail) {
    judge_settling(rows, error, final_reference, m);
    double worst = 0;
    for (const TraceRow& r : rows)
      worst = std::max(worst, (output(r) - final_reference) * (final_reference > 0 ? 1 : -1));
    m.overshoot_pct = 100.0 * worst / std::abs(final_reference);
  }
  return m;
}

std::string metrics_json(const Metrics& m) {
  using json = nlohmann::ordered_json;
  const auto optional = [](const std::optional<double>& x) { return x ? json(*x) : nullptr; };
  json j;
  j["tracked"] = util::enum_name(m.tracked);
  j["iae"] = m.iae;
  j["ise"] = m.ise;
  j["settling_time_2pct"] = optional(m.settling_time_2pct);
  j["overshoot_pct"] = optional(m.overshoot_pct);
  j["steady_state_error"] = m.steady_state_error;
  j["max_tail_error"] = m.max_tail_error;
  j["steady_state_error_delayed"] = m.steady_state_error_delayed;
  j["final_error"] = m.final_error;
  j["duration"] = m.duration;
  j["diverged"] = m.diverged;
  if (m.diverged) j["divergence"] = m.divergence;
  j["settled"] = m.settled ? json(*m.settled) : nullptr;
  if (m.settled && !*m.settled) j["not_settled"] = m.not_settled;
  j["tail_error_pp"] = m.tail_error_pp;
  j["tail_velocity_pp"] = m.tail_velocity_pp;
  j["tail_u_pp"] = m.tail_u_pp;
  j["tail_f_hat_pp"] = m.tail_f_hat_pp;
  j["tail_error_frequency_hz"] = optional(m.tail_error_frequency_hz);
  j["u_rms"] = m.u_rms;
  j["u_peak"] = m.u_peak;
  j["u_total_variation"] = m.u_total_variation;
  j["breakaway_force"] = m.breakaway_force;
  j["peak_applied_force"] = m.peak_applied_force;
  j["stalled"] = m.stalled;
  if (m.stalled) j["stall"] = m.stall;
  return j.dump(2) + "\n";
}

}  // namespace sliderlab::report
