// Each loop designed once per run: loading keeps the designs validation made, building
// reuses them while the loops' specs are unchanged, and designs afresh once a spec moves.
#include <complex>

#include "control/design.h"
#include "scenario/build.h"
#include "test_support.h"

namespace sliderlab {
namespace {

scenario::Scenario thesis_step(std::vector<std::string> command_line = {}) {
  scenario::LoadOptions options;
  options.command_line = std::move(command_line);
  return scenario::load(testing::kSourceDir + "/scenarios/thesis/4_1_step.ini", options);
}

// C0 of the two designs agree at a few frequencies
void expect_same_controller(const control::LoopDesign& a, const control::LoopDesign& b) {
  for (const double w : {0.1, 1.0, 10.0}) {
    const std::complex<double> s(0.0, w);
    EXPECT_EQ(a.C0(s), b.C0(s)) << "w = " << w;
  }
}

TEST(DesignedOnce, LoadingKeepsTheDesignsValidationMade) {
  const scenario::Scenario s = thesis_step();
  ASSERT_NE(s.designed_loops, nullptr);
  ASSERT_EQ(s.designed_loops->size(), 2U);
  EXPECT_EQ((*s.designed_loops)[0].loop, scenario::LoopRole::velocity);
  EXPECT_EQ((*s.designed_loops)[1].loop, scenario::LoopRole::position);
  // the thesis' velocity loop, K = 1 on the integrator plant, designed here independently
  control::LoopDesignSpec spec;
  spec.K = s.velocity_loop.K;
  spec.delay = s.controller_delay();
  spec.objective = (*s.designed_loops)[0].spec.objective;
  spec.q_denominator = (*s.designed_loops)[0].spec.q_denominator;
  expect_same_controller((*s.designed_loops)[0].design, control::design_loop(spec));
}

TEST(DesignedOnce, BuildingReusesTheKeptDesigns) {
  scenario::Scenario s = thesis_step();
  // a kept design marked by a doubled C0: a redesign would lose the mark
  auto marked = *s.designed_loops;
  marked[0].design.C0.num = marked[0].design.C0.num * 2.0;
  s.designed_loops = std::make_shared<const std::vector<scenario::DesignedLoop>>(marked);
  const auto loops = scenario::design_loops(s);
  ASSERT_EQ(loops.size(), 2U);
  expect_same_controller(loops[0].design, marked[0].design);
}

TEST(DesignedOnce, AChangedSpecIsDesignedAfresh) {
  scenario::Scenario s = thesis_step();
  const auto kept = s.designed_loops;
  s.velocity_loop.K = 2.0;  // changed after loading: the kept designs are stale
  const auto loops = scenario::design_loops(s);
  const auto fresh = scenario::design_loops(thesis_step({"--velocity_loop.K=2"}));
  ASSERT_EQ(loops.size(), 2U);
  EXPECT_DOUBLE_EQ(loops[0].spec.K, 2.0);
  expect_same_controller(loops[0].design, fresh[0].design);
  expect_same_controller(loops[1].design, fresh[1].design);
  EXPECT_NE(loops[0].design.C0(std::complex<double>(0.0, 1.0)),
            (*kept)[0].design.C0(std::complex<double>(0.0, 1.0)));
}

TEST(DesignedOnce, ALoopOnTheClosedVelocityLoopFollowsAChangedVelocityLoop) {
  scenario::Scenario s = thesis_step({"--position_loop.plant=velocity_loop"});
  ASSERT_TRUE((*s.designed_loops)[1].through_velocity_loop);
  s.velocity_loop.K = 2.0;  // the position loop's own spec is unchanged, its plant is not
  const auto loops = scenario::design_loops(s);
  const auto fresh = scenario::design_loops(
      thesis_step({"--position_loop.plant=velocity_loop", "--velocity_loop.K=2"}));
  expect_same_controller(loops[1].design, fresh[1].design);
}

TEST(DesignedOnce, BaselinesHaveNoDesigns) {
  const scenario::Scenario s =
      scenario::load(testing::kSourceDir + "/scenarios/thesis/4_2_pp.ini", {});
  ASSERT_NE(s.designed_loops, nullptr);
  EXPECT_TRUE(s.designed_loops->empty());
}

}  // namespace
}  // namespace sliderlab
