#include "report/metrics.h"

#include <algorithm>
#include <bit>
#include <cmath>
#include <complex>
#include <cstdint>
#include <cstdio>
#include <cstring>
#include <stdexcept>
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

// settled: inside the band to the end and a quiet tail; also fills the settling time
void judge_settling(long rows, long last_outside, double settled_from, double band, Metrics& m) {
  const double force_scale = m.breakaway_force > 0 ? m.breakaway_force : m.u_peak;
  const double force_limit = kQuietForceFraction * force_scale;
  std::string why;
  const auto add = [&](const std::string& reason) { why += (why.empty() ? "" : "; ") + reason; };
  if (last_outside + 1 >= rows) add("ends outside the 2 % band");
  if (m.tail_error_pp > band)
    add("tail error swings " +
        quantity(m.tail_error_pp, m.tracked == sim::TrackedSignal::position ? "m" : "m/s") +
        " p-p, more than 2 % of the reference");
  if (m.tail_u_pp > force_limit)
    add("tail command u swings " + newtons(m.tail_u_pp) + " p-p, more than " +
        newtons(force_limit));
  if (m.tail_f_hat_pp > force_limit)
    add("tail F_hat swings " + newtons(m.tail_f_hat_pp) + " p-p, more than " +
        newtons(force_limit));
  m.settled = why.empty();
  m.not_settled = why;
  if (why.empty()) m.settling_time_2pct = settled_from;
}

// same bits: a plan's final reference must be the very value the last row holds
bool same_value(double a, double b) {
  return std::bit_cast<std::uint64_t>(a) == std::bit_cast<std::uint64_t>(b);
}

}  // namespace

void StallWatch::add(const sim::TraceRow& row, double breakaway) {
  const double applied = std::abs(row.u_delayed + row.F_comp + row.d);
  peak_applied_ = std::max(peak_applied_, applied);
  largest_breakaway_ = std::max(largest_breakaway_, breakaway);
  // the closest row is row 0 until a smaller margin comes
  if (empty_ || breakaway - applied < least_margin_) {
    if (breakaway - applied < least_margin_) least_margin_ = breakaway - applied;
    empty_ = false;
    closest_t_ = row.t;
    closest_applied_ = applied;
    closest_breakaway_ = breakaway;
  }
}

// stalled: friction somewhere and the force on the body apart from it never above break-away
void StallWatch::apply(Metrics& m) const {
  m.peak_applied_force = peak_applied_;
  m.breakaway_force = largest_breakaway_;
  m.stalled = m.breakaway_force > 0 && least_margin_ >= 0;
  if (!m.stalled) return;
  char at[48];
  std::snprintf(at, sizeof at, "%.4g s", closest_t_);
  m.stall =
      "the force on the body apart from friction, |u_delayed + F_comp + d|, never exceeds "
      "the break-away force (closest at t = " +
      std::string(at) + ": " + newtons(closest_applied_) + " against " +
      newtons(closest_breakaway_) + ")";
}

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
  // bins 0 .. padded / 2 only: the same values as the full spectrum's, in half the memory
  Eigen::FFT<double> fft;
  fft.SetFlag(Eigen::FFT<double>::HalfSpectrum);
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

MetricsAccumulator::MetricsAccumulator(const MetricsPlan& plan)
    : plan_(plan), band_(kBand * std::abs(plan.final_reference)) {
  if (!(plan.reference_delay >= 0))
    throw std::invalid_argument("metrics: the reference delay must be >= 0 s");
}

void MetricsAccumulator::add(const sim::TraceRow& row, double breakaway) {
  const bool position = plan_.tracked == sim::TrackedSignal::position;
  const double reference = position ? row.r_p : row.r_v;
  const double output = position ? row.p : row.v;
  const double e = reference - output;
  if (rows_ > 0) {
    const double dt = row.t - previous_t_;
    iae_ += std::abs(previous_e_) * dt;
    ise_ += previous_e_ * previous_e_ * dt;
    u_total_variation_ += std::abs(row.u - previous_u_);
  }
  sum_squares_ += row.u * row.u;
  u_peak_ = std::max(u_peak_, std::abs(row.u));
  peak_velocity_ = std::max(peak_velocity_, std::abs(row.v));
  peak_friction_estimate_ = std::max(peak_friction_estimate_, std::abs(row.F_hat));
  stall_.add(row, breakaway);
  if (rows_ == 0) settled_from_ = row.t;
  if (std::abs(e) > band_)
    last_outside_ = rows_;
  else if (last_outside_ == rows_ - 1)
    settled_from_ = row.t;
  worst_past_reference_ = std::max(worst_past_reference_, (output - plan_.final_reference) *
                                                              (plan_.final_reference > 0 ? 1 : -1));
  // the tail needs dt, the spacing of rows 0 and 1
  if (rows_ == 0) {
    first_ = row;
    first_e_ = e;
  } else {
    if (rows_ == 1) {
      start_tail(row.t - first_.t);
      add_timed(first_, first_e_);
    }
    add_timed(row, e);
  }
  previous_t_ = row.t;
  previous_e_ = e;
  previous_u_ = row.u;
  last_reference_ = reference;
  final_error_ = e;
  ++rows_;
}

void MetricsAccumulator::start_tail(double dt) {
  timed_ = true;
  dt_ = dt;
  // the last 10 % of the ticks; the margin keeps a row on the boundary despite rounding
  const double duration = static_cast<double>(plan_.rows) * dt;
  tail_start_ = first_.t + 0.9 * duration - 1e-9 * dt;
  // the delayed reference is the row Td earlier (none before row 0)
  if (dt > 0) {
    const double lag_rows = plan_.reference_delay / dt;
    lag_ = lag_rows < static_cast<double>(plan_.rows) ? std::lround(lag_rows) : plan_.rows;
  }
  if (lag_ > 0 && lag_ < plan_.rows) recent_references_.assign(static_cast<size_t>(lag_), 0.0);
  // room for the tail and the frequency's zero padding, so neither copies the samples
  size_t padded = 1;
  while (padded < static_cast<size_t>(std::max(plan_.rows / 10 + 2, 0L))) padded *= 2;
  tail_error_.reserve(padded);
}

// the tail's sums, ranges and samples; rows arrive here in order, each once
void MetricsAccumulator::add_timed(const sim::TraceRow& row, double e) {
  const bool position = plan_.tracked == sim::TrackedSignal::position;
  const double reference = position ? row.r_p : row.r_v;
  const long index = timed_rows_++;
  double delayed_reference = 0.0;
  if (lag_ == 0) {
    delayed_reference = reference;
  } else if (!recent_references_.empty()) {
    double& slot = recent_references_[static_cast<size_t>(index % lag_)];
    if (index >= lag_) delayed_reference = slot;
    slot = reference;
  }
  if (row.t < tail_start_) return;
  if (reference != plan_.final_reference) constant_tail_ = false;
  tail_sum_ += std::abs(e);
  tail_max_ = std::max(tail_max_, std::abs(e));
  tail_sum_delayed_ += std::abs(delayed_reference - (position ? row.p : row.v));
  e_range_.add(e);
  v_range_.add(row.v);
  u_range_.add(row.u);
  f_hat_range_.add(row.F_hat);
  tail_error_.push_back(e);
}

MetricsPlan MetricsAccumulator::actual_plan() const {
  MetricsPlan plan = plan_;
  plan.rows = rows_;
  plan.final_reference = last_reference_;
  return plan;
}

std::optional<Metrics> MetricsAccumulator::finish() {
  Metrics m;
  m.tracked = plan_.tracked;
  if (rows_ != plan_.rows || (rows_ > 0 && !same_value(last_reference_, plan_.final_reference)))
    return std::nullopt;
  if (rows_ == 0) return m;
  if (!timed_) {  // a single row: no spacing, the row is its own tail
    start_tail(0.0);
    add_timed(first_, first_e_);
  }
  m.iae = iae_;
  m.ise = ise_;
  m.duration = static_cast<double>(rows_) * dt_;
  m.final_error = final_error_;
  m.u_peak = u_peak_;
  m.peak_velocity = peak_velocity_;
  m.peak_friction_estimate = peak_friction_estimate_;
  m.u_total_variation = u_total_variation_;
  m.u_rms = std::sqrt(sum_squares_ / static_cast<double>(rows_));
  if (plan_.breakaway) stall_.apply(m);
  const size_t count = tail_error_.size();
  m.max_tail_error = tail_max_;
  m.steady_state_error = count ? tail_sum_ / static_cast<double>(count) : 0.0;
  m.steady_state_error_delayed = count ? tail_sum_delayed_ / static_cast<double>(count) : 0.0;
  m.tail_error_pp = e_range_.span();
  m.tail_velocity_pp = v_range_.span();
  m.tail_u_pp = u_range_.span();
  m.tail_f_hat_pp = f_hat_range_.span();
  m.tail_error_frequency_hz = dominant_frequency(std::move(tail_error_), dt_);
  const double final_reference = last_reference_;
  if (final_reference != 0.0 && constant_tail_) {
    judge_settling(rows_, last_outside_, settled_from_, band_, m);
    m.overshoot_pct = 100.0 * worst_past_reference_ / std::abs(final_reference);
  }
  return m;
}

Metrics compute_metrics(const sim::Trace& trace, sim::TrackedSignal tracked, double reference_delay,
                        const std::vector<double>& breakaway) {
  const auto& rows = trace.rows;
  MetricsPlan plan{tracked, reference_delay, static_cast<long>(rows.size()), 0.0,
                   !rows.empty() && breakaway.size() == rows.size()};
  if (!rows.empty())
    plan.final_reference =
        tracked == sim::TrackedSignal::position ? rows.back().r_p : rows.back().r_v;
  MetricsAccumulator accumulator(plan);
  for (size_t i = 0; i < rows.size(); ++i)
    accumulator.add(rows[i], plan.breakaway ? breakaway[i] : 0.0);
  return *accumulator.finish();
}

}  // namespace sliderlab::report
