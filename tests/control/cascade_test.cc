// The cascade alone: the position loop's command becomes the velocity loop's reference.
//
//   v_ref = r_v + C_p(r_p, p),  u = C_v(v_ref, v);  velocity mode: v_ref = r_v
#include "control/cascade.h"

#include <gtest/gtest.h>

#include <memory>
#include <stdexcept>
#include <vector>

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

}  // namespace
}  // namespace sliderlab::control
