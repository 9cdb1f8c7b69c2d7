// The cascade alone: the position loop's command becomes the velocity loop's reference.
//
//   v_ref = r_v + C_p(r_p, p),  u = C_v(v_ref, v);  velocity mode: v_ref = r_v
#include "control/cascade.h"

#include <gtest/gtest.h>

#include <cmath>
#include <memory>
#include <stdexcept>
#include <vector>

#include "control/smith_position.h"
#include "control/smith_velocity.h"

namespace sliderlab::control {
namespace {

// A loop that records what it was given and answers reference - 2 measured + offset.
class RecordingLoop final : public LoopController {
 public:
  struct Call {
    double reference;
    double measured;
  };
  RecordingLoop(std::vector<Call>& calls, int& resets, double offset)
      : calls_(calls), resets_(resets), offset_(offset) {}
  double step(double reference, double measured) override {
    calls_.push_back({reference, measured});
    return reference - 2.0 * measured + offset_;
  }
  void reset() override { ++resets_; }

 private:
  std::vector<Call>& calls_;
  int& resets_;
  double offset_;
};

struct Recorded {
  std::vector<RecordingLoop::Call> position_calls;
  std::vector<RecordingLoop::Call> velocity_calls;
  int position_resets = 0;
  int velocity_resets = 0;
};

Cascade position_cascade(Recorded& r) {
  return Cascade(std::make_unique<RecordingLoop>(r.position_calls, r.position_resets, 0.5),
                 std::make_unique<RecordingLoop>(r.velocity_calls, r.velocity_resets, 0.0));
}

const Measurement kMeasurement{.t = 0.3, .p = 0.25, .v = -0.5, .r_p = 1.0, .r_v = 0.125};

TEST(Cascade, ReportsNoVelocityReferenceBeforeItsFirstCommand) {
  Recorded recorded;
  EXPECT_EQ(position_cascade(recorded).velocity_reference(), 0.0);
}

TEST(Cascade, PositionLoopSeesThePositionReferenceAndMeasurement) {
  Recorded recorded;
  Cascade cascade = position_cascade(recorded);
  cascade.command(kMeasurement);
  ASSERT_EQ(recorded.position_calls.size(), 1u);
  EXPECT_EQ(recorded.position_calls[0].reference, kMeasurement.r_p);
  EXPECT_EQ(recorded.position_calls[0].measured, kMeasurement.p);
}

TEST(Cascade, PositionCommandPlusFeedForwardIsTheVelocityReference) {
  Recorded recorded;
  Cascade cascade = position_cascade(recorded);
  const double u = cascade.command(kMeasurement);
  // position loop: 1 - 2 * 0.25 + 0.5 = 1; v_ref = r_v + 1
  const double v_ref = kMeasurement.r_v + 1.0;
  ASSERT_EQ(recorded.velocity_calls.size(), 1u);
  EXPECT_EQ(recorded.velocity_calls[0].reference, v_ref);
  EXPECT_EQ(recorded.velocity_calls[0].measured, kMeasurement.v);
  EXPECT_EQ(cascade.velocity_reference(), v_ref);
  EXPECT_EQ(u, v_ref - 2.0 * kMeasurement.v);
}

TEST(Cascade, VelocityModeHasNoPositionLoop) {
  Recorded recorded;
  Cascade cascade(nullptr, std::make_unique<RecordingLoop>(recorded.velocity_calls,
                                                           recorded.velocity_resets, 0.0));
  const double u = cascade.command(kMeasurement);
  ASSERT_EQ(recorded.velocity_calls.size(), 1u);
  EXPECT_EQ(recorded.velocity_calls[0].reference, kMeasurement.r_v);
  EXPECT_EQ(cascade.velocity_reference(), kMeasurement.r_v);
  EXPECT_EQ(u, kMeasurement.r_v - 2.0 * kMeasurement.v);
  cascade.reset();
  EXPECT_EQ(recorded.velocity_resets, 1);
}

TEST(Cascade, ResetResetsBothLoopsAndTheReportedReference) {
  Recorded recorded;
  Cascade cascade = position_cascade(recorded);
  cascade.command(kMeasurement);
  cascade.reset();
  EXPECT_EQ(recorded.position_resets, 1);
  EXPECT_EQ(recorded.velocity_resets, 1);
  EXPECT_EQ(cascade.velocity_reference(), 0.0);
}

TEST(Cascade, RequiresAVelocityLoop) {
  Recorded recorded;
  EXPECT_THROW(Cascade(std::make_unique<RecordingLoop>(recorded.position_calls,
                                                       recorded.position_resets, 0.0),
                       nullptr),
               std::invalid_argument);
}

// Anti-windup by conditioning (Hanus): after condition(actual) the cascade must be in the
// state it would be in had its position reference been the one whose command is `actual`.
// That reference is found here without the conditioning code: the command is affine in
// r_p, so two replays of the unconditioned cascade from the start give it.
namespace conditioning {

constexpr double kMass = 5.0, kDt = 1e-3;  // kg, s
constexpr int kDelayTicks = 200;           // 0.2 s
constexpr int kTicks = 60;

// thesis 4.3's ramp designs: C0v = (2s + 1)/s, C0p = (10s + 25)/s, T0v = (2s + 1)/(s + 1)^2
Cascade ramp_cascade() {
  const auto c0v = TransferFunction::from_descending({2.0, 1.0}, {1.0, 0.0});
  const auto c0p = TransferFunction::from_descending({10.0, 25.0}, {1.0, 0.0});
  const auto t0v = TransferFunction::from_descending({2.0, 1.0}, {1.0, 2.0, 1.0});
  return Cascade(std::make_unique<SmithPositionController>(c0p, t0v, kDelayTicks, kDt),
                 std::make_unique<SmithVelocityController>(c0v, kMass, kDelayTicks, kDt));
}

Measurement measured_at(int k) {
  const double t = k * kDt;
  return {.t = t, .p = 0.3 * std::sin(40 * t), .v = 0.2 * std::cos(70 * t), .r_p = 1.0};
}

// the commands of an unconditioned cascade given these position references, tick by tick
std::vector<double> replay(const std::vector<double>& references) {
  Cascade cascade = ramp_cascade();
  std::vector<double> commands;
  for (int k = 0; k < static_cast<int>(references.size()); ++k) {
    Measurement m = measured_at(k);
    m.r_p = references[static_cast<std::size_t>(k)];
    commands.push_back(cascade.command(m));
  }
  return commands;
}

TEST(Cascade, ConditioningLeavesTheStateOfTheRealisableReference) {
  Cascade conditioned = ramp_cascade();
  std::vector<double> realisable, limited;
  for (int k = 0; k < kTicks; ++k) {
    const double asked = conditioned.command(measured_at(k));
    // every third tick the actuator delivers only 30 % of the command
    const double actual = k % 3 == 0 ? 0.3 * asked : asked;
    if (actual != asked) conditioned.condition(actual);
    limited.push_back(actual);
    // the reference at tick k whose command is `actual`, after the realisable past
    std::vector<double> probe = realisable;
    probe.push_back(0.0);
    const double at_zero = replay(probe).back();
    probe.back() = 1.0;
    const double slope = replay(probe).back() - at_zero;
    ASSERT_GT(std::abs(slope), 1.0) << k;  // the command depends on r_p now: C0p biproper
    realisable.push_back((actual - at_zero) / slope);
  }
  const std::vector<double> replayed = replay(realisable);
  for (int k = 0; k < kTicks; ++k)
    EXPECT_NEAR(replayed[static_cast<std::size_t>(k)], limited[static_cast<std::size_t>(k)],
                1e-9 * std::max(1.0, std::abs(limited[static_cast<std::size_t>(k)])))
        << k;
  // the unlimited ticks ask the same as the replay: the conditioned state carries on
  Cascade again = ramp_cascade();
  for (int k = 0; k < kTicks; ++k) {
    Measurement m = measured_at(k);
    m.r_p = realisable[static_cast<std::size_t>(k)];
    again.command(m);
  }
  EXPECT_NEAR(again.command(measured_at(kTicks)), conditioned.command(measured_at(kTicks)), 1e-9);
}

}  // namespace conditioning

}  // namespace
}  // namespace sliderlab::control
