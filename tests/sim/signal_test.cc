// Every signal shape of signal.h against its formula, its offset before start and its start.
#include "sim/signal.h"

#include <gtest/gtest.h>

#include <cmath>
#include <numbers>
#include <stdexcept>
#include <string>

#include "util/field_error.h"

namespace sliderlab::sim {
namespace {

// the formulas are evaluated once more here; they differ from the code's by rounding
constexpr double kRounding = 1e-12;

// a spec of the given shape with every parameter away from its default
SignalSpec spec_of(const std::string& shape) {
  SignalSpec spec;
  spec.shape = util::parse_enum<SignalShape>(shape).value();
  spec.amplitude = 1.5;
  spec.offset = 0.25;
  spec.start = 2.0;
  spec.slope = -0.75;
  spec.period = 4.0;
  spec.frequency = 3.0;
  spec.phase = 0.5;
  return spec;
}

const char* const kShapesWithAStart[] = {"step", "ramp", "triangle", "sine", "square"};

TEST(Signal, ZeroIsZeroWhateverItsOffset) {
  const Signal zero(spec_of("zero"));
  for (double t : {-1.0, 0.0, 2.0, 7.3}) EXPECT_EQ(zero(t), 0.0) << t;
}

TEST(Signal, DefaultSignalIsZero) {
  EXPECT_EQ(Signal()(5.0), 0.0);
}

TEST(Signal, EveryShapeHoldsItsOffsetBeforeStart) {
  for (const char* shape : kShapesWithAStart) {
    const Signal signal(spec_of(shape));
    for (double t : {-3.0, 0.0, 1.999}) EXPECT_EQ(signal(t), 0.25) << shape << " at " << t;
  }
}

TEST(Signal, StartDelaysTheWholeShape) {
  for (const char* shape : kShapesWithAStart) {
    SignalSpec at_zero = spec_of(shape);
    at_zero.start = 0.0;
    const Signal delayed(spec_of(shape));
    const Signal undelayed(at_zero);
    for (double tau : {0.0, 0.3, 1.1, 2.9, 5.5, 9.25})
      EXPECT_NEAR(delayed(2.0 + tau), undelayed(tau), kRounding) << shape << " at " << tau;
  }
}

TEST(Signal, StepIsOffsetPlusAmplitudeFromStartOn) {
  const Signal step(spec_of("step"));
  for (double t : {2.0, 2.001, 10.0}) EXPECT_EQ(step(t), 0.25 + 1.5) << t;
}

TEST(Signal, RampRisesAtItsSlopeFromTheOffset) {
  const Signal ramp(spec_of("ramp"));
  for (double t : {2.0, 3.0, 7.5}) EXPECT_NEAR(ramp(t), 0.25 - 0.75 * (t - 2.0), kRounding) << t;
}

TEST(Signal, TriangleStartsAtZeroRisingWithSlopeFourAmplitudeOverPeriod) {
  // A = 1.5, P = 4: slope 4 A/P = 1.5 per second, peak A at P/4, -A at 3P/4
  const Signal triangle(spec_of("triangle"));
  const double slope = 4 * 1.5 / 4.0;
  EXPECT_NEAR(triangle(2.0), 0.25, kRounding);
  for (double tau : {0.1, 0.5, 0.9})
    EXPECT_NEAR(triangle(2.0 + tau), 0.25 + slope * tau, kRounding);
  EXPECT_NEAR(triangle(2.0 + 1.0), 0.25 + 1.5, kRounding);
  EXPECT_NEAR(triangle(2.0 + 2.0), 0.25, kRounding);
  EXPECT_NEAR(triangle(2.0 + 2.5), 0.25 - slope * 0.5, kRounding);
  EXPECT_NEAR(triangle(2.0 + 3.0), 0.25 - 1.5, kRounding);
  EXPECT_NEAR(triangle(2.0 + 3.5), 0.25 - slope * 0.5, kRounding);
}

TEST(Signal, TriangleIsPeriodicWithZeroMean) {
  const Signal triangle(spec_of("triangle"));
  // the midpoint rule is exact for a piecewise-linear signal whose kinks fall on cell edges
  const int cells = 400;
  double sum = 0;
  for (int i = 0; i < cells; ++i) {
    const double t = 2.0 + (i + 0.5) * 4.0 / cells;
    sum += triangle(t) - 0.25;
    EXPECT_NEAR(triangle(t + 3 * 4.0), triangle(t), kRounding) << t;
  }
  EXPECT_NEAR(sum / cells, 0.0, kRounding);
}

TEST(Signal, SineIsOffsetPlusAmplitudeSineOfFrequencyTimesElapsedPlusPhase) {
  const Signal sine(spec_of("sine"));
  for (double t : {2.0, 2.4, 5.0, 11.7})
    EXPECT_NEAR(sine(t), 0.25 + 1.5 * std::sin(3.0 * (t - 2.0) + 0.5), kRounding) << t;
}

TEST(Signal, SquareIsOffsetPlusAmplitudeSignOfTheSineOfItsPeriod) {
  const Signal square(spec_of("square"));
  for (double tau : {0.01, 0.7, 1.99, 2.01, 3.3, 3.99, 4.5, 6.1, 9.9}) {
    const double sign = std::sin(2 * std::numbers::pi * tau / 4.0) > 0 ? 1.0 : -1.0;
    EXPECT_EQ(square(2.0 + tau), 0.25 + 1.5 * sign) << tau;
  }
}

TEST(Signal, SquareTakesItsNewLevelAtEachSwitchingInstant) {
  // where sin(2 pi tau/P) = 0 the square is already at the level that follows
  const Signal square(spec_of("square"));
  EXPECT_EQ(square(2.0), 0.25 + 1.5);
  EXPECT_EQ(square(2.0 + 2.0), 0.25 - 1.5);
  EXPECT_EQ(square(2.0 + 4.0), 0.25 + 1.5);
}

TEST(Signal, TheShapeCodecKnowsEveryShapeAndNothingElse) {
  for (const char* shape : {"zero", "step", "ramp", "triangle", "sine", "square"}) {
    const auto parsed = util::parse_enum<SignalShape>(shape);
    ASSERT_TRUE(parsed) << shape;
    EXPECT_EQ(util::enum_name(*parsed), shape);
  }
  EXPECT_FALSE(util::parse_enum<SignalShape>("sawtooth"));
  EXPECT_EQ(util::enum_choices<SignalShape>(), "zero | step | ramp | triangle | sine | square");
}

TEST(Signal, PeriodicShapesNeedAPositivePeriod) {
  for (const char* shape : {"triangle", "square"}) {
    SignalSpec spec = spec_of(shape);
    spec.period = 0.0;
    try {
      Signal{spec};
      FAIL() << shape << ": no exception";
    } catch (const util::FieldError& e) {
      EXPECT_EQ(e.field(), "period") << shape;
    }
  }
}

}  // namespace
}  // namespace sliderlab::sim
