// Every metric of metrics.h on synthetic traces whose answers are known on paper.
//
// Times are k/64 s, exact in binary; 640 rows of one tick each make a 10 s run (rows
// t = 0 .. 10 - 1/64 s, as a simulation records them): the last 10 % is t >= 9 s, rows
// 576 .. 639, so tail counts and switching rows are exact.
#include "report/metrics.h"

#include <gtest/gtest.h>

#include <cmath>
#include <functional>
#include <string>
#include <vector>

#include "report/metric_table.h"

namespace sliderlab::report {
namespace {

constexpr double kDt = 1.0 / 64;  // s
constexpr int kRows = 640;        // t = 0 .. 10 - dt s
constexpr int kTailRows = 64;     // t = 9 .. 10 - dt s
constexpr double kRounding = 1e-12;

using TimeFunction = std::function<double(double)>;

// a position-control trace with reference r(t) and position p(t)
sim::Trace position_trace(const TimeFunction& r, const TimeFunction& p) {
  sim::Trace trace;
  for (int k = 0; k < kRows; ++k) {
    sim::TraceRow row;
    row.t = k * kDt;
    row.r_p = r(row.t);
    row.p = p(row.t);
    trace.rows.push_back(row);
  }
  return trace;
}

Metrics position_metrics(const TimeFunction& r, const TimeFunction& p, double delay = 0) {
  return compute_metrics(position_trace(r, p), sim::TrackedSignal::position, delay);
}

const TimeFunction kUnitStep = [](double) { return 1.0; };

TEST(Metrics, IntegralsOfAnExponentialErrorAreItsAreaWithinTheRectangleRule) {
  // e = A e^{-a t}: IAE = A/a, ISE = A^2/(2a) (up to the tail e^{-a T}, ~1e-9 here); the
  // left rectangle rule over-estimates a decreasing integrand by at most dt (e(0) - e(T))
  const double amplitude = 0.8;
  const double rate = 2.0;  // 1/s
  const auto p = [&](double t) { return 1.0 - amplitude * std::exp(-rate * t); };
  const Metrics m = position_metrics(kUnitStep, p);
  const double rectangle_rule_iae = amplitude * kDt;
  const double rectangle_rule_ise = amplitude * amplitude * kDt;
  EXPECT_NEAR(m.iae, amplitude / rate, rectangle_rule_iae);
  EXPECT_NEAR(m.ise, amplitude * amplitude / (2 * rate), rectangle_rule_ise);
  EXPECT_GT(m.iae, amplitude / rate - 1e-8);  // left rule on a decreasing error: above
}

TEST(Metrics, IntegralAbsoluteErrorIgnoresTheSignOfTheError) {
  const auto below = [](double t) { return 1.0 - std::exp(-t); };
  const auto above = [](double t) { return 1.0 + std::exp(-t); };
  EXPECT_DOUBLE_EQ(position_metrics(kUnitStep, below).iae, position_metrics(kUnitStep, above).iae);
}

TEST(Metrics, SettlingTimeIsTheFirstRowAfterTheLastExcursionOutsideTwoPercent) {
  // e = e^{-t} leaves the 2 % band for good at t = ln 50
  const Metrics m = position_metrics(kUnitStep, [](double t) { return 1.0 - std::exp(-t); });
  ASSERT_TRUE(m.settling_time_2pct.has_value());
  EXPECT_EQ(*m.settling_time_2pct, std::ceil(std::log(50.0) / kDt) * kDt);
  EXPECT_NEAR(*m.settling_time_2pct, std::log(50.0), kDt);
}

TEST(Metrics, SettlingTimeCountsALateExcursion) {
  // settled near 4 s, then a 5 % bump over [6, 6.5) s: settled again at 6.5 s
  const auto p = [](double t) { return 1.0 - std::exp(-t) + (t >= 6 && t < 6.5 ? 0.05 : 0.0); };
  EXPECT_EQ(position_metrics(kUnitStep, p).settling_time_2pct, 6.5);
}

TEST(Metrics, SettlingTimeIsTheStartWhenTheRunNeverLeavesTheBand) {
  EXPECT_EQ(position_metrics(kUnitStep, [](double) { return 1.01; }).settling_time_2pct, 0.0);
}

TEST(Metrics, SettlingTimeIsEmptyWhenTheRunEndsOutsideTheBand) {
  EXPECT_FALSE(position_metrics(kUnitStep, [](double) { return 0.5; }).settling_time_2pct);
}

TEST(Metrics, SettlingBandIsTwoPercentOfANegativeReference) {
  // r = -2: the band is 0.04; e = 0.05 e^{-(t - 5)} leaves it at 5 + ln(5/4)
  const auto r = [](double) { return -2.0; };
  const auto p = [](double t) { return t < 5 ? 0.0 : -2.0 + 0.05 * std::exp(-(t - 5)); };
  EXPECT_EQ(position_metrics(r, p).settling_time_2pct, std::ceil((5 + std::log(1.25)) / kDt) * kDt);
}

TEST(Metrics, OvershootIsTheLargestExcursionPastTheFinalReferenceInPercent) {
  // peak 1.3 at t = 2 s
  const auto p = [](double t) { return 1.0 + 0.3 * std::exp(-(t - 2) * (t - 2)); };
  ASSERT_TRUE(position_metrics(kUnitStep, p).overshoot_pct.has_value());
  EXPECT_NEAR(*position_metrics(kUnitStep, p).overshoot_pct, 30.0, kRounding);
}

TEST(Metrics, OvershootOfANegativeStepIsPastItInTheNegativeDirection) {
  const auto r = [](double) { return -2.0; };
  const auto p = [](double t) { return -2.0 - 0.5 * std::exp(-(t - 2) * (t - 2)); };
  EXPECT_NEAR(*position_metrics(r, p).overshoot_pct, 25.0, kRounding);
}

TEST(Metrics, OvershootIsZeroForAnApproachFromOneSide) {
  EXPECT_EQ(position_metrics(kUnitStep, [](double t) { return 1.0 - std::exp(-t); }).overshoot_pct,
            0.0);
}

TEST(Metrics, SettlingAndOvershootNeedAConstantNonZeroFinalReference) {
  const auto ramp = [](double t) { return t; };
  const auto zero = [](double) { return 0.0; };
  const auto late_step = [](double t) { return t < 9.5 ? 1.0 : 2.0; };
  for (const TimeFunction& r : {TimeFunction(ramp), TimeFunction(zero), TimeFunction(late_step)}) {
    const Metrics m = position_metrics(r, [](double t) { return 0.5 * t; });
    EXPECT_FALSE(m.settling_time_2pct);
    EXPECT_FALSE(m.overshoot_pct);
  }
}

TEST(Metrics, SteadyStateErrorIsTheMeanAbsoluteErrorOverTheLastTenPercent) {
  // before 9 s a large error that must not count; after, |e| = c with alternating sign
  // and one spike of 3c
  const double c = 0.01;
  const auto p = [&](double t) {
    if (t < 9) return 0.0;
    const long k = std::lround(t / kDt);
    if (k == 600) return 1.0 - 3 * c;
    return 1.0 + (k % 2 ? c : -c);
  };
  const Metrics m = position_metrics(kUnitStep, p);
  EXPECT_NEAR(m.steady_state_error, ((kTailRows - 1) * c + 3 * c) / kTailRows, kRounding);
  EXPECT_NEAR(m.max_tail_error, 3 * c, kRounding);
}

TEST(Metrics, DelayedSteadyStateErrorComparesWithTheReferenceTdEarlier) {
  // p(t) = r(t - Td) on a ramp: the plain error is Td, the delayed one zero
  const double delay = 0.25;  // s, 16 rows
  const Metrics m =
      position_metrics([](double t) { return t; }, [&](double t) { return t - delay; }, delay);
  EXPECT_NEAR(m.steady_state_error, delay, kRounding);
  EXPECT_EQ(m.steady_state_error_delayed, 0.0);
}

TEST(Metrics, FinalErrorIsTheSignedErrorOfTheLastRowAndDurationTheSimulatedTime) {
  // the last row is at 10 - dt and stands for the tick up to 10 s
  const Metrics m = position_metrics(kUnitStep, [](double t) { return 1.0 + 0.1 * t; });
  EXPECT_NEAR(m.final_error, -0.1 * (10 - kDt), kRounding);
  EXPECT_EQ(m.duration, 10.0);
}

TEST(Metrics, VelocityModeMeasuresTheVelocityColumnsOnly) {
  const sim::Trace position =
      position_trace(kUnitStep, [](double t) { return 1.0 - std::exp(-t); });
  sim::Trace velocity = position;
  for (sim::TraceRow& row : velocity.rows) {
    row.r_v = row.r_p;
    row.v = row.p;
    row.r_p = -7.0;  // the position columns must not matter
    row.p = 3.0;
  }
  const Metrics p = compute_metrics(position, sim::TrackedSignal::position);
  const Metrics v = compute_metrics(velocity, sim::TrackedSignal::velocity);
  EXPECT_EQ(v.tracked, sim::TrackedSignal::velocity);
  EXPECT_EQ(v.iae, p.iae);
  EXPECT_EQ(v.ise, p.ise);
  EXPECT_EQ(v.settling_time_2pct, p.settling_time_2pct);
  EXPECT_EQ(v.overshoot_pct, p.overshoot_pct);
  EXPECT_EQ(v.steady_state_error, p.steady_state_error);
  EXPECT_EQ(v.final_error, p.final_error);
}

TEST(Metrics, PeakVelocityIsTheLargestSpeedEitherWay) {
  // v = 0.3 sin(2 pi t / 2.5) - 0.1: its extremes are +0.2 and -0.4 m/s, reached at
  // t = 0.625 + 2.5 k and 1.875 + 2.5 k s, which are rows of the 1/64 s grid
  sim::Trace trace = position_trace(kUnitStep, [](double) { return 0.0; });
  for (sim::TraceRow& row : trace.rows) row.v = 0.3 * std::sin(2 * M_PI * row.t / 2.5) - 0.1;
  const Metrics m = compute_metrics(trace, sim::TrackedSignal::position);
  EXPECT_NEAR(m.peak_velocity, 0.4, kRounding);
}

TEST(Metrics, PeakFrictionEstimateIsTheLargestEstimateEitherWay) {
  // F_hat = 2 e^{-t} - 3 (1 - e^{-t}) runs from +2 N towards -3 N: |F_hat| peaks at the
  // last row, 3 - 5 e^{-t_last}, and never at the +2 N start
  sim::Trace trace = position_trace(kUnitStep, [](double) { return 0.0; });
  for (sim::TraceRow& row : trace.rows) row.F_hat = 5 * std::exp(-row.t) - 3;
  const Metrics m = compute_metrics(trace, sim::TrackedSignal::position);
  EXPECT_NEAR(m.peak_friction_estimate, 3 - 5 * std::exp(-trace.rows.back().t), kRounding);
}

TEST(Metrics, EmptyTraceHasZeroMetrics) {
  const Metrics m = compute_metrics(sim::Trace{}, sim::TrackedSignal::position);
  EXPECT_EQ(m.iae, 0.0);
  EXPECT_EQ(m.duration, 0.0);
  EXPECT_FALSE(m.settling_time_2pct);
}

TEST(Metrics, JsonWritesAnEmptyMetricAsNull) {
  const std::string json =
      metrics_json(position_metrics([](double t) { return t; }, [](double t) { return t; }));
  EXPECT_NE(json.find("\"settling_time_2pct\": null"), std::string::npos) << json;
  EXPECT_NE(json.find("\"overshoot_pct\": null"), std::string::npos) << json;
  EXPECT_NE(json.find("\"tracked\": \"position\""), std::string::npos) << json;
}

// ---- tail, effort, settling and stall (metrics.h) ----

// the trace above with every column given by a function of the row
using RowFunction = std::function<void(sim::TraceRow&)>;
sim::Trace trace_with(const RowFunction& fill, int rows = kRows, double dt = kDt) {
  sim::Trace trace;
  for (int k = 0; k < rows; ++k) {
    sim::TraceRow row;
    row.t = static_cast<double>(k) * dt;
    fill(row);
    trace.rows.push_back(row);
  }
  return trace;
}

constexpr double kTwoPi = 2 * M_PI;

TEST(Metrics, DurationIsTheSimulatedTimeOfARecordedRun) {
  // 20 000 ticks of 1 ms, rows t = k dt as the simulation records them: 20 s, not 19.999
  const sim::Trace trace = trace_with([](sim::TraceRow&) {}, 20000, 1e-3);
  EXPECT_EQ(compute_metrics(trace, sim::TrackedSignal::position).duration, 20.0);
}

TEST(Metrics, TailPeakToPeakCoversTheLastTenPercentOnly) {
  // from 9 s: e = A sin(8 pi t) (rows at pi/8 steps hit +-1 exactly), v, u, F_hat sines of
  // amplitudes B, C, D; before 9 s everything is 100 times larger and must not count
  const double a = 0.003, b = 0.02, c = 1.5, d = 4.0;
  const sim::Trace trace = trace_with([&](sim::TraceRow& r) {
    const double scale = r.t < 9 ? 100.0 : 1.0;
    const double s = std::sin(kTwoPi * 4 * r.t);
    r.r_p = 1.0;
    r.p = 1.0 - scale * a * s;
    r.v = scale * b * s;
    r.u = scale * c * s;
    r.F_hat = -scale * d * s;
  });
  const Metrics m = compute_metrics(trace, sim::TrackedSignal::position);
  EXPECT_NEAR(m.tail_error_pp, 2 * a, kRounding);
  EXPECT_NEAR(m.tail_velocity_pp, 2 * b, kRounding);
  EXPECT_NEAR(m.tail_u_pp, 2 * c, kRounding);
  EXPECT_NEAR(m.tail_f_hat_pp, 2 * d, kRounding);
}

// a 20 s run at 1 ms whose tail error is A sin(2 pi f t) + a drift
sim::Trace oscillating_tail(double frequency, double drift_per_second) {
  return trace_with(
      [&](sim::TraceRow& r) {
        r.r_p = 1.0;
        r.p = 1.0 - 1e-3 * std::sin(kTwoPi * frequency * r.t) - drift_per_second * r.t;
      },
      20000, 1e-3);
}

TEST(Metrics, TailFrequencyIsTheSineOfTheTailErrorBetweenDftBins) {
  // the tail is 2 s long: bins are 0.5 Hz apart; 26.3 Hz falls between bins 52 and 53 and
  // the parabolic refinement must place it within a tenth of a bin
  constexpr double kTenthOfABin = 0.05;  // Hz
  for (const double f : {26.3, 26.0, 3.7, 120.2}) {
    const Metrics m = compute_metrics(oscillating_tail(f, 0.0), sim::TrackedSignal::position);
    ASSERT_TRUE(m.tail_error_frequency_hz) << f;
    EXPECT_NEAR(*m.tail_error_frequency_hz, f, kTenthOfABin) << f;
  }
}

TEST(Metrics, TailFrequencyIgnoresALinearDrift) {
  // a drift of 10 times the sine's amplitude over the tail would lead a de-meaned DFT to its
  // lowest bin; the removed least-squares line leaves the sine
  const Metrics m = compute_metrics(oscillating_tail(26.3, 5e-3), sim::TrackedSignal::position);
  ASSERT_TRUE(m.tail_error_frequency_hz);
  EXPECT_NEAR(*m.tail_error_frequency_hz, 26.3, 0.05);
}

TEST(Metrics, TailFrequencyPicksTheLargerOfTwoSinesAndIsEmptyForAConstantError) {
  std::vector<double> x;
  for (int k = 0; k < 2000; ++k)
    x.push_back(0.2 * std::sin(kTwoPi * 5 * k * 1e-3) + std::sin(kTwoPi * 40 * k * 1e-3));
  ASSERT_TRUE(dominant_frequency(x, 1e-3));
  EXPECT_NEAR(*dominant_frequency(x, 1e-3), 40.0, 0.05);
  EXPECT_FALSE(dominant_frequency(std::vector<double>(2000, 0.25), 1e-3));
  // a prime length (zero-padded inside) finds the same sine
  std::vector<double> prime;
  for (int k = 0; k < 2003; ++k) prime.push_back(std::sin(kTwoPi * 26.3 * k * 1e-3));
  ASSERT_TRUE(dominant_frequency(prime, 1e-3));
  EXPECT_NEAR(*dominant_frequency(prime, 1e-3), 26.3, 0.05);
  EXPECT_FALSE(compute_metrics(oscillating_tail(0.0, 0.0), sim::TrackedSignal::position)
                   .tail_error_frequency_hz);
}

TEST(Metrics, EffortOfASquareWaveCommand) {
  // u = +-U switching every 8 rows: RMS U, peak U, 640/8 - 1 = 79 switches of 2U each
  const double u = 3.0;
  const sim::Trace trace = trace_with([&](sim::TraceRow& r) {
    const long k = std::lround(r.t / kDt);
    r.u = (k / 8) % 2 ? -u : u;
  });
  const Metrics m = compute_metrics(trace, sim::TrackedSignal::position);
  EXPECT_NEAR(m.u_rms, u, kRounding);
  EXPECT_EQ(m.u_peak, u);
  EXPECT_NEAR(m.u_total_variation, 79 * 2 * u, kRounding);
}

// a unit step settled at t = ln 50 (e = e^{-t}), with F_hat swinging +-swing in the tail
sim::Trace settled_step(double f_hat_swing, double u_swing) {
  return trace_with([&](sim::TraceRow& r) {
    const long k = std::lround(r.t / kDt);
    r.r_p = 1.0;
    r.p = 1.0 - std::exp(-r.t);
    r.F_hat = k % 2 ? f_hat_swing : -f_hat_swing;
    r.u = k % 2 ? u_swing : -u_swing;
  });
}

const std::vector<double> kBreakaway(kRows, 6.0);  // N: quiet limit 1 % of it, 0.06 N

TEST(Metrics, SettledNeedsAQuietForceTailNotOnlyTheBand) {
  const double limit = kQuietForceFraction * 6.0;
  // F_hat p-p just under the limit: settled at ln 50
  const Metrics quiet =
      compute_metrics(settled_step(0.45 * limit, 0.0), sim::TrackedSignal::position, 0, kBreakaway);
  EXPECT_EQ(quiet.settled, true);
  ASSERT_TRUE(quiet.settling_time_2pct);
  EXPECT_NEAR(*quiet.settling_time_2pct, std::log(50.0), kDt);
  // F_hat p-p just over it: the error is as settled as before, the run is not
  const Metrics f_hat =
      compute_metrics(settled_step(0.55 * limit, 0.0), sim::TrackedSignal::position, 0, kBreakaway);
  EXPECT_EQ(f_hat.settled, false);
  EXPECT_FALSE(f_hat.settling_time_2pct);
  EXPECT_NE(f_hat.not_settled.find("F_hat"), std::string::npos) << f_hat.not_settled;
  EXPECT_EQ(f_hat.max_tail_error, quiet.max_tail_error);
  // the command alike
  const Metrics u =
      compute_metrics(settled_step(0.0, 0.55 * limit), sim::TrackedSignal::position, 0, kBreakaway);
  EXPECT_EQ(u.settled, false);
  EXPECT_NE(u.not_settled.find("command u"), std::string::npos) << u.not_settled;
}

TEST(Metrics, SettledNeedsTheTailErrorSwingWithinTheBand) {
  // +-1.5 % around the reference: always inside the 2 % band, but 3 % peak to peak
  const sim::Trace trace = trace_with([](sim::TraceRow& r) {
    r.r_p = 1.0;
    r.p = 1.0 + 0.015 * (std::lround(r.t / kDt) % 2 ? 1 : -1);
  });
  const Metrics m = compute_metrics(trace, sim::TrackedSignal::position);
  EXPECT_EQ(m.settled, false);
  EXPECT_NE(m.not_settled.find("tail error"), std::string::npos) << m.not_settled;
}

TEST(Metrics, QuietForceScaleIsThePeakCommandWithoutFriction) {
  // no break-away given: the scale is peak |u| = 100 N, the limit 1 N
  sim::Trace trace = settled_step(0.4, 0.0);
  trace.rows[10].u = 100.0;
  EXPECT_EQ(compute_metrics(trace, sim::TrackedSignal::position).settled, true);
  for (sim::TraceRow& r : trace.rows) r.F_hat *= 1.5;  // 1.2 N p-p
  EXPECT_EQ(compute_metrics(trace, sim::TrackedSignal::position).settled, false);
}

TEST(Metrics, SettledIsEmptyWithoutAFinalStep) {
  EXPECT_FALSE(position_metrics([](double t) { return t; }, [](double t) { return t; }).settled);
}

// a run whose body-side forces u_delayed + F_comp + d are given, against break-away 5 N
Metrics stall_metrics(double u_delayed, double f_comp, double d, double breakaway = 5.0) {
  const sim::Trace trace = trace_with([&](sim::TraceRow& r) {
    const double ramp = r.t / 10;  // 0 .. 1 over the run
    r.u = r.u_delayed = u_delayed * ramp;
    r.F_comp = f_comp * ramp;
    r.d = d * ramp;
  });
  return compute_metrics(trace, sim::TrackedSignal::position, 0,
                         std::vector<double>(kRows, breakaway));
}

TEST(Metrics, StalledWhenTheForceOnTheBodyNeverExceedsBreakaway) {
  // peaks (at the last row, ramp 1 - 1/640) stay under 5 N
  const Metrics stalled = stall_metrics(4.0, 0.5, 0.4);
  EXPECT_TRUE(stalled.stalled);
  EXPECT_NE(stalled.stall.find("break-away"), std::string::npos) << stalled.stall;
  EXPECT_EQ(stalled.breakaway_force, 5.0);
  EXPECT_NEAR(stalled.peak_applied_force, 4.9 * (1 - 1.0 / kRows), kRounding);
  // the compensation counts: a command of 4 N with F_comp 1.2 N breaks away
  EXPECT_FALSE(stall_metrics(4.0, 1.2, 0.0).stalled);
  // and opposes: a command of 6 N held back by F_comp -2 N does not
  EXPECT_TRUE(stall_metrics(6.0, -2.0, 0.0).stalled);
  // the disturbance counts too
  EXPECT_FALSE(stall_metrics(4.0, 0.0, 1.2).stalled);
  // a negative push is judged by its size
  EXPECT_FALSE(stall_metrics(-5.5, 0.0, 0.0).stalled);
}

TEST(Metrics, NoStallVerdictWithoutFriction) {
  EXPECT_FALSE(stall_metrics(0.0, 0.0, 0.0, 0.0).stalled);
  EXPECT_FALSE(
      compute_metrics(trace_with([](sim::TraceRow&) {}), sim::TrackedSignal::position).stalled);
}

TEST(Metrics, JsonKeepsTheOldKeysAndAddsTheNewOnes) {
  const std::string json = metrics_json(stall_metrics(1.0, 0.0, 0.0));
  for (const char* key :
       {"\"iae\"", "\"steady_state_error_delayed\"", "\"duration\": 10.0", "\"tail_error_pp\"",
        "\"tail_velocity_pp\"", "\"tail_u_pp\"", "\"tail_f_hat_pp\"", "\"tail_error_frequency_hz\"",
        "\"u_rms\"", "\"u_peak\"", "\"u_total_variation\"", "\"settled\"", "\"breakaway_force\"",
        "\"peak_applied_force\"", "\"stalled\": true", "\"stall\""})
    EXPECT_NE(json.find(key), std::string::npos) << key << "\n" << json;
}

}  // namespace
}  // namespace sliderlab::report
