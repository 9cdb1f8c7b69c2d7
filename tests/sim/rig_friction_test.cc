// The Bullet rig with its friction hook against an independent integration of
// M v' = F_applied - F(v), x' = v (semi-implicit Euler, as one Bullet tick), per model.
#include <gtest/gtest.h>

#include <cmath>

#include "friction/registry.h"
#include "sim/rig.h"

namespace sliderlab {
namespace {

class RigFriction : public ::testing::TestWithParam<std::string> {};

double drive(double t) {
  return 9.0 * std::sin(1.3 * t) + 2.0 * std::sin(4.1 * t);
}

void compare(const std::string& name, friction::ZeroSpeedMode mode) {
  const friction::ModelInfo& info = *friction::find_model(name);
  const double mass = 5.0, dt = 1e-3;
  const sim::RigParameters parameters{.mass = mass, .dt = dt};
  sim::Rig rig(parameters, friction::make_model(info, {}, mode));
  auto model = friction::make_model(info, {}, mode);
  double x = 0, v = 0;
  double worst_x = 0, worst_v = 0;
  for (int k = 0; k < 10000; ++k) {
    const double t = k * dt;
    const double applied = drive(t);
    rig.step(applied);
    const double f = model->force({t, v, applied, mass, dt});
    EXPECT_NEAR(rig.last_friction(), f, 1e-9 * (1 + std::abs(f))) << name << " t = " << t;
    v += (applied - f) * (1.0 / mass * dt);
    x += dt * v;
    worst_x = std::max(worst_x, std::abs(rig.position() - x));
    worst_v = std::max(worst_v, std::abs(rig.velocity() - v));
  }
  EXPECT_LT(worst_v, 1e-9) << name;
  EXPECT_LT(worst_x, 1e-9) << name;
}

TEST_P(RigFriction, BulletTickEqualsSemiImplicitEuler) {
  compare(GetParam(), friction::ZeroSpeedMode::naive);
  compare(GetParam(), friction::ZeroSpeedMode::stick);
}

std::vector<std::string> model_names() {
  std::vector<std::string> names;
  for (const auto& info : friction::all_models()) names.push_back(info.name);
  return names;
}

INSTANTIATE_TEST_SUITE_P(EveryModel, RigFriction, ::testing::ValuesIn(model_names()));

TEST(Rig, SlidesFreelyWithoutFrictionAndNeverSleeps) {
  const sim::RigParameters parameters{
      .mass = 5.0, .dt = 1e-3, .initial_velocity = 0.01};  // below Bullet's sleeping threshold
  sim::Rig rig(parameters, friction::make_model(*friction::find_model("none"), {},
                                                friction::ZeroSpeedMode::naive));
  for (int k = 0; k < 5000; ++k) rig.step(0.0);
  EXPECT_NEAR(rig.position(), 0.01 * 5.0, 1e-12);
  EXPECT_EQ(rig.velocity(), 0.01);
}

}  // namespace
}  // namespace sliderlab
