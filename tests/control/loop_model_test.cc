// Each loop builder's num/den against the loop written as the controllers' transfer
// functions (smith_velocity.h, smith_position.h, the baselines' C(s)), evaluated directly
// at points off the axis, and the characteristic functions known on paper.
#include "control/loop_model.h"

#include <gtest/gtest.h>

#include <complex>
#include <vector>

namespace sliderlab {
namespace {

using control::LoopModel;
using control::PlantModel;
using control::Polynomial;
using control::TransferFunction;
using cd = std::complex<double>;
constexpr double kAgreement = 1e-12;  // relative: the same loop evaluated two ways

// thesis section 4.5: C0v's pole at 0.8 is unstable, T0v = (4.8 s + 4)/(s + 2)^2
const TransferFunction kC0v = TransferFunction::from_descending({4.8, 4}, {1, -0.8});
const TransferFunction kT0v = TransferFunction::from_descending({4.8, 4}, {1, 4, 4});
const TransferFunction kC0p = TransferFunction::from_descending({7.8, 9}, {1, -1.8});
// a model that differs from the rig, so no term cancels by accident
const PlantModel kPlant{.mass = 5.0, .delay = 0.2, .model_mass = 4.5, .model_delay = 0.17};
const std::vector<cd> kPoints{{0.3, 1.7}, {-0.5, 4.0}, {1.2, -0.6}};

cd plant(const PlantModel& m, cd s) {
  return std::exp(-m.delay * s) / (m.mass * s);
}

// C_v = M^ C0v / (1 + C0v (1 - e^{-Td^ s})/s)
cd smith_velocity_controller(cd s) {
  return kPlant.model_mass * kC0v(s) /
         (1.0 + kC0v(s) * (1.0 - std::exp(-kPlant.model_delay * s)) / s);
}

void expect_loop(const LoopModel& model, cd s, cd expected) {
  EXPECT_LE(std::abs(model.loop()(s) - expected), kAgreement * std::abs(expected))
      << model.name << " at s = " << s;
}

TEST(LoopModel, SmithVelocityLoopIsCvTimesThePlant) {
  const LoopModel m = control::smith_velocity_loop(kC0v, kPlant);
  for (const cd s : kPoints) expect_loop(m, s, smith_velocity_controller(s) * plant(kPlant, s));
}

// with a matched model the window cancels the delay: Delta_v = d s + n = (s + 2)^2, T0v's
// denominator (the delay-free design)
TEST(LoopModel, MatchedSmithVelocityCharacteristicIsTheDesignedOne) {
  const PlantModel matched{.mass = 5.0, .delay = 0.2, .model_mass = 5.0, .model_delay = 0.2};
  const control::QuasiPolynomial delta =
      control::smith_velocity_loop(kC0v, matched).characteristic();
  ASSERT_FALSE(delta.has_delays());
  const Polynomial& p = delta.terms().front().p;
  ASSERT_EQ(p.degree(), 2);
  for (int k = 0; k <= 2; ++k) EXPECT_NEAR(p.coefficient(k), kT0v.den.coefficient(k), 1e-12);
}

// L_p = C_p T_v / s, C_p = C0p / (1 + C0p (1 - T0v e^{-Td^ s})/s), T_v = L_v / (1 + L_v)
TEST(LoopModel, SmithPositionLoopIsCpTvOverS) {
  const LoopModel m = control::smith_position_loop(kC0p, kC0v, kT0v, kPlant);
  for (const cd s : kPoints) {
    const cd lv = smith_velocity_controller(s) * plant(kPlant, s);
    const cd cp =
        kC0p(s) / (1.0 + kC0p(s) * (1.0 - kT0v(s) * std::exp(-kPlant.model_delay * s)) / s);
    expect_loop(m, s, cp * lv / (1.0 + lv) / s);
  }
  // the predictor's copy of T0v is a mode L cancels
  EXPECT_EQ(m.hidden_modes.ascending(), kT0v.den.ascending());
}

TEST(LoopModel, ClassicalLoopsAreTheBaselineCascade) {
  const TransferFunction cv = TransferFunction::from_descending({25.212, 2.225}, {1, 0});
  const TransferFunction cp = TransferFunction::from_descending({0.842, 0.276}, {1, 0});
  const double scale = 1.5;
  const LoopModel velocity = control::classical_velocity_loop(cv, scale, kPlant);
  const LoopModel position = control::classical_position_loop(cp, cv, scale, kPlant);
  const LoopModel actuator = control::classical_actuator_loop(cp, cv, scale, kPlant);
  for (const cd s : kPoints) {
    const cd lv = scale * cv(s) * plant(kPlant, s);
    expect_loop(velocity, s, lv);
    expect_loop(position, s, cp(s) * lv / (1.0 + lv) / s);
    expect_loop(actuator, s, lv * (1.0 + cp(s) / s));
  }
}

TEST(LoopModel, WithGainScalesTheLoopOnly) {
  const LoopModel m = control::smith_velocity_loop(kC0v, kPlant);
  const LoopModel doubled = m.with_gain(2.0);
  for (const cd s : kPoints) {
    expect_loop(doubled, s, 2.0 * m.loop()(s));
    EXPECT_EQ(doubled.den(s), m.den(s));
  }
}

}  // namespace
}  // namespace sliderlab
