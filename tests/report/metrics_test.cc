// Every metric of metrics.h on synthetic traces whose answers are known on paper.
//
// Times are k/64 s, exact in binary, over 10 s: the last 10 % is t >= 9 s, rows
// 576 .. 640, so tail counts and switching rows are exact.
#include "report/metrics.h"

#include <gtest/gtest.h>

#include <cmath>
#include <functional>
#include <string>

namespace sliderlab::report {
namespace {

constexpr double kDt = 1.0 / 64;  // s
constexpr int kRows = 641;        // t = 0 .. 10 s
constexpr int kTailRows = 65;     // t = 9 .. 10 s
constexpr double kRounding = 1e-12;

using TimeFunction = std::function<double(double)>;

// a position-control trace with reference r(t) and position p(t)
Trace position_trace(const TimeFunction& r, const TimeFunction& p) {
  Trace trace;
  for (int k = 0; k < kRows; ++k) {
    TraceRow row;
    row.t = k * kDt;
    row.r_p = r(row.t);
    row.p = p(row.t);
    trace.rows.push_back(row);
  }
  return trace;
}

Metrics position_metrics(const TimeFunction& r, const TimeFunction& p, double delay = 0) {
  return compute_metrics(position_trace(r, p), TrackedSignal::position, delay);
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

TEST(Metrics, FinalErrorIsTheSignedErrorOfTheLastRowAndDurationItsTime) {
  const Metrics m = position_metrics(kUnitStep, [](double t) { return 1.0 + 0.1 * t; });
  EXPECT_NEAR(m.final_error, -1.0, kRounding);
  EXPECT_EQ(m.duration, 10.0);
}

TEST(Metrics, VelocityModeMeasuresTheVelocityColumnsOnly) {
  const Trace position = position_trace(kUnitStep, [](double t) { return 1.0 - std::exp(-t); });
  Trace velocity = position;
  for (TraceRow& row : velocity.rows) {
    row.r_v = row.r_p;
    row.v = row.p;
    row.r_p = -7.0;  // the position columns must not matter
    row.p = 3.0;
  }
  const Metrics p = compute_metrics(position, TrackedSignal::position);
  const Metrics v = compute_metrics(velocity, TrackedSignal::velocity);
  EXPECT_EQ(v.tracked, TrackedSignal::velocity);
  EXPECT_EQ(v.iae, p.iae);
  EXPECT_EQ(v.ise, p.ise);
  EXPECT_EQ(v.settling_time_2pct, p.settling_time_2pct);
  EXPECT_EQ(v.overshoot_pct, p.overshoot_pct);
  EXPECT_EQ(v.steady_state_error, p.steady_state_error);
  EXPECT_EQ(v.final_error, p.final_error);
}

TEST(Metrics, EmptyTraceHasZeroMetrics) {
  const Metrics m = compute_metrics(Trace{}, TrackedSignal::position);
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

}  // namespace
}  // namespace sliderlab::report
