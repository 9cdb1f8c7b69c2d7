// Tracking metrics of one run, on the error e = r_p - p (position control) or
// e = r_v - v (velocity control). Rows are evenly spaced by dt; row k stands for the
// tick [t_k, t_k + dt), so the run lasts duration = rows * dt (the simulated time) and
// "the tail" is the rows with t >= t_0 + 0.9 duration (the last 10 % of the ticks).
//
//   iae, ise            integral of |e| and e^2 over the run (rectangle rule, per tick)
//   settling_time_2pct  end of the last excursion outside 2 % of the final reference,
//                       given only for a settled run (see settled)
//   overshoot_pct       largest excursion past the final reference, % of it (>= 0)
// Both need a final reference: one that is non-zero and constant over the last 10 % of
// the run (a step); for other references they are empty.
//   steady_state_error  mean |e| over the last 10 % of the run
//   max_tail_error      max |e| over the last 10 % of the run
//   steady_state_error_delayed  mean |r(t - Td) - y(t)| over the last 10 %: the error
//                       against the reference delayed by the plant's transport delay,
//                       which is what a delay-free design (T = T0 e^{-Td s}) can null
//
// Tail (last 10 %): peak-to-peak (max - min) of e, v, u and F_hat, and
//   tail_error_frequency_hz  dominant frequency of e: the largest peak of the Hann-windowed
//                       DFT (zero-padded to a power of two) of the tail error with its
//                       least-squares line removed, refined
//                       by a parabola through the peak bin and its neighbours (empty when
//                       that residual is exactly zero or the tail has under 8 rows)
// Effort over the whole run: u_rms = sqrt(mean u^2), u_peak = max |u|,
//   u_total_variation = sum |u_k - u_{k-1}|; peak_velocity = max |v|;
//   peak_friction_estimate = max |F_hat| (an observer that ran away shows here).
// settled (empty without a final step reference): the error stays inside the 2 % band
//   from some row to the end AND the tail is quiet: tail p-p of e <= 2 % of |final
//   reference| and tail p-p of u and of F_hat each <= kQuietForceFraction of the force
//   scale, the largest break-away force of the run (or peak |u| on a friction-free rig).
//   not_settled says why when settled is false.
// Break-away (given per row by the caller, the rig friction's break-away at t): the force
//   reaching the body apart from friction is u_delayed + F_comp + d (an open-loop drive's
//   force is its u). stalled: the rig has friction (break-away > 0 somewhere) and that
//   force never exceeds the break-away, |u_delayed + F_comp + d| <= breakaway at every
//   row; stall says by how little. breakaway_force is the largest break-away of the run,
//   peak_applied_force the largest |u_delayed + F_comp + d|.
//
// Rows → MetricsAccumulator (a TraceSink) → Metrics, as the run ticks: every metric is a
// running sum, extreme or count, but for the tail, known in advance from the planned row
// count, which keeps only its error samples (for the frequency) and the references of the
// last Td (for the delayed error). The final reference, needed from the first row on for
// the settling band and the overshoot, is planned too (the reference signal at the last
// row's t). A run that stops early (diverged) misses its plan, and finish() says so: it is
// measured again against the rows it gave (scenario/measured_run.h). compute_metrics feeds a
// whole trace, whose plan it knows, through the same accumulator.
#pragma once

#include <algorithm>
#include <array>
#include <cmath>
#include <optional>
#include <string>
#include <vector>

#include "report/trace.h"
#include "util/enum_codec.h"

namespace sliderlab::report {

struct Metrics {
  sim::TrackedSignal tracked = sim::TrackedSignal::position;
  double iae = 0;
  double ise = 0;
  std::optional<double> settling_time_2pct;
  std::optional<double> overshoot_pct;
  double steady_state_error = 0;
  double max_tail_error = 0;
  double steady_state_error_delayed = 0;
  double final_error = 0;
  bool diverged = false;
  std::string divergence;
  double duration = 0;
  // tail
  double tail_error_pp = 0;
  double tail_velocity_pp = 0;
  double tail_u_pp = 0;
  double tail_f_hat_pp = 0;
  std::optional<double> tail_error_frequency_hz;
  // effort
  double u_rms = 0;
  double u_peak = 0;
  double u_total_variation = 0;
  double peak_velocity = 0;           // max |v| over the run, m/s
  double peak_friction_estimate = 0;  // max |F_hat| over the run, N
  // settling and stall
  std::optional<bool> settled;
  std::string not_settled;
  double breakaway_force = 0;
  double peak_applied_force = 0;
  bool stalled = false;
  std::string stall;
};

// largest tail p-p of u and F_hat of a quiet tail, as a fraction of the force scale
inline constexpr double kQuietForceFraction = 0.01;

// The smallest and largest of the values added.
struct ValueRange {
  double low = INFINITY;
  double high = -INFINITY;
  void add(double x) {
    low = std::min(low, x);
    high = std::max(high, x);
  }
  double span() const { return high >= low ? high - low : 0.0; }
};

// The stall verdict's running part: the largest applied and break-away forces and the row
// where the applied force came closest to the break-away.
class StallWatch {
 public:
  void add(const sim::TraceRow& row, double breakaway);  // breakaway at row.t, N
  void apply(Metrics& m) const;                          // breakaway_force ... stall

 private:
  double peak_applied_ = 0, largest_breakaway_ = 0;
  bool empty_ = true;
  double least_margin_ = INFINITY;  // breakaway - applied, N
  double closest_t_ = 0, closest_applied_ = 0, closest_breakaway_ = 0;
};

// What the accumulator must know before the first row.
struct MetricsPlan {
  sim::TrackedSignal tracked = sim::TrackedSignal::position;
  double reference_delay = 0;  // Td, s, >= 0, for steady_state_error_delayed
  long rows = 0;               // rows the run will give
  double final_reference = 0;  // tracked reference of its last row
  bool breakaway = true;       // rows carry the break-away force (false: no stall verdict)
};

class MetricsAccumulator : public sim::TraceSink {
 public:
  explicit MetricsAccumulator(const MetricsPlan& plan);
  void add(const sim::TraceRow& row, double breakaway) override;
  // The metrics, or nullopt when the rows did not follow the plan (a run that stopped
  // early: run it again with actual_plan()). diverged and divergence are left to the caller.
  // Call once, after the last row.
  std::optional<Metrics> finish();
  MetricsPlan actual_plan() const;  // the plan with the rows seen and the last reference

 private:
  void start_tail(double dt);  // once dt is known: the tail's start and the reference lag
  void add_timed(const sim::TraceRow& row, double e);

  MetricsPlan plan_;
  double band_ = 0;  // settling band, from the planned final reference
  long rows_ = 0;
  long timed_rows_ = 0;    // rows the tail has seen
  sim::TraceRow first_{};  // row 0, measured once dt is known
  double first_e_ = 0;
  bool timed_ = false;  // dt known
  double dt_ = 0, tail_start_ = 0;
  long lag_ = 0;                           // Td in rows
  std::vector<double> recent_references_;  // the last lag references, a ring
  double previous_t_ = 0, previous_e_ = 0, previous_u_ = 0, last_reference_ = 0;
  double iae_ = 0, ise_ = 0, sum_squares_ = 0, u_peak_ = 0, u_total_variation_ = 0;
  double peak_velocity_ = 0, peak_friction_estimate_ = 0;
  StallWatch stall_;
  long last_outside_ = -1;           // last row outside the band
  double settled_from_ = 0;          // t of the row after it (row 0's t when none)
  double worst_past_reference_ = 0;  // largest (y - r_final) sign(r_final)
  bool constant_tail_ = true;
  double tail_sum_ = 0, tail_sum_delayed_ = 0, tail_max_ = 0;
  ValueRange e_range_, v_range_, u_range_, f_hat_range_;
  std::vector<double> tail_error_;
  double final_error_ = 0;
};

// reference_delay: Td, s, for steady_state_error_delayed; breakaway: the rig friction's
// break-away force at each row's t, N (empty: unknown, no stall verdict)
Metrics compute_metrics(const sim::Trace& trace, sim::TrackedSignal tracked,
                        double reference_delay = 0, const std::vector<double>& breakaway = {});
// dominant frequency of evenly spaced samples, Hz, as tail_error_frequency_hz above
std::optional<double> dominant_frequency(std::vector<double> samples, double dt);

}  // namespace sliderlab::report
