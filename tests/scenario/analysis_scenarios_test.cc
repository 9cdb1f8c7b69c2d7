// The scenario's loops as `sliderlab analyze` builds them: the verdict and the critical
// gains against simulation of the same scenario, and the thesis' Smith designs.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <numbers>
#include <string>
#include <vector>

#include "control/stability_verdict.h"
#include "scenario/loop_models.h"
#include "test_support.h"

namespace sliderlab {
namespace {

using control::LoopModel;
constexpr double kPi = std::numbers::pi;

using scenario::ScenarioLoops;

ScenarioLoops loops_of(const scenario::Scenario& s) {
  return scenario::loop_models(s);
}

// whole-cascade verdict: the position loop's characteristic holds the velocity loop's
bool cascade_stable(const ScenarioLoops& l) {
  return control::stability(l.position ? *l.position : l.velocity, false).stable;
}

const std::string kBaseline =
    "[scenario]\nname = pp\nduration = 40\n[friction]\nmodel = none\n[observer]\n"
    "enabled = false\n[controller]\ntype = p-p\n[limits]\nmax_velocity = 50\n";

// max |error| over [from, to) s: position error in position mode, velocity error otherwise
double envelope(const sim::RunResult& r, bool position, double from, double to) {
  double peak = 0;
  for (const auto& row : r.trace.rows)
    if (row.t >= from && row.t < to)
      peak = std::max(peak, std::abs(position ? row.r_p - row.p : row.v_ref - row.v));
  return peak;
}

// below the critical gain the run settles, above it the error grows (or the run diverges)
void expect_simulation_agrees(const scenario::Scenario& s, bool stable) {
  const sim::RunResult r = testing::run(s);
  const bool position = s.position_mode();
  const double early = envelope(r, position, 5, 15);
  const double late = envelope(r, position, s.duration - 10, s.duration);
  if (stable) {
    EXPECT_FALSE(r.diverged) << r.divergence;
    EXPECT_LT(late, 0.5 * early);
  } else {
    EXPECT_TRUE(r.diverged || late > 2.0 * early) << "early " << early << ", late " << late;
  }
}

TEST(Verdict, PvelocityCriticalGainAgreesWithSimulation) {
  const double critical = kPi / (2 * 0.2);  // mass-normalised P loop, Td = 0.2 s
  for (double factor : {0.95, 1.05}) {
    SCOPED_TRACE("factor = " + std::to_string(factor));
    const scenario::Scenario s = testing::load_scenario(
        kBaseline, {"--controller.mode=velocity", "--velocity_reference.shape=step",
                    "--velocity_loop.P=" + std::to_string(factor * critical)});
    const ScenarioLoops loops = loops_of(s);
    const control::Margins m = control::margins(loops.velocity.loop());
    // below: the first crossing above the gain; above: the one the gain must drop back to
    const double k = factor < 1 ? m.gain_margin : m.lower_gain_margin;
    EXPECT_NEAR(s.velocity_loop.P * k, critical, 1e-9);
    const bool stable = cascade_stable(loops);
    EXPECT_EQ(stable, factor < 1);
    expect_simulation_agrees(s, stable);
  }
}

TEST(Verdict, PpositionCriticalGainAgreesWithSimulation) {
  // Pv = 4 fixed; the position gain's critical value from the position loop's gain margin
  const scenario::Scenario nominal =
      testing::load_scenario(kBaseline, {"--velocity_loop.P=4", "--position_loop.P=0.75"});
  const ScenarioLoops loops = loops_of(nominal);
  const double critical = 0.75 * control::margins(loops.position->loop()).gain_margin;
  EXPECT_NEAR(critical, 3.3241, 1e-3);
  for (double factor : {0.95, 1.05}) {
    SCOPED_TRACE("factor = " + std::to_string(factor));
    const scenario::Scenario s = testing::load_scenario(
        kBaseline,
        {"--velocity_loop.P=4", "--position_loop.P=" + std::to_string(factor * critical)});
    const bool stable = cascade_stable(loops_of(s));
    EXPECT_EQ(stable, factor < 1);
    expect_simulation_agrees(s, stable);
  }
  // the velocity gain's critical value with the position loop closed (L_u), checked by the
  // verdict on both sides
  const double k = control::margins(loops.actuator->loop()).gain_margin;
  EXPECT_TRUE(control::stability(loops.actuator->with_gain(0.99 * k), false).stable);
  EXPECT_FALSE(control::stability(loops.actuator->with_gain(1.01 * k), false).stable);
  EXPECT_LT(4 * k, kPi / (2 * 0.2));  // closing the position loop lowers Pv's limit
}

TEST(Verdict, PiPiThesisGainsAreStableAndNyquistAgrees) {
  const scenario::Scenario s = testing::load_scenario(
      kBaseline, {"--controller.type=pi-pi", "--velocity_loop.P=25.212", "--velocity_loop.I=2.225",
                  "--velocity_loop.mass_normalised=false", "--position_loop.P=0.842",
                  "--position_loop.I=0.276"});
  const ScenarioLoops loops = loops_of(s);
  for (const LoopModel& m : {loops.velocity, *loops.position, *loops.actuator}) {
    SCOPED_TRACE(m.name);
    const control::Verdict v = control::stability(m);
    EXPECT_TRUE(v.stable);
    EXPECT_TRUE(v.nyquist_agrees);
  }
}

struct ThesisDesign {
  std::string section;
  std::vector<std::string> keys;
};

class ThesisSmithDesigns : public ::testing::TestWithParam<ThesisDesign> {};

TEST_P(ThesisSmithDesigns, AreStableWithMatchedModels) {
  const scenario::Scenario s = testing::load_scenario(
      "[scenario]\nname = smith\n[friction]\nmodel = none\n", GetParam().keys);
  const ScenarioLoops loops = loops_of(s);
  std::vector<LoopModel> models{loops.velocity};
  if (loops.position) models.push_back(*loops.position);
  for (const LoopModel& m : models) {
    SCOPED_TRACE(m.name);
    const control::LoopAnalysis a = control::analyze(m);
    EXPECT_TRUE(a.verdict.stable);
    EXPECT_EQ(a.verdict.unstable_roots, 0);
    EXPECT_TRUE(a.verdict.nyquist_agrees);
    EXPECT_GT(a.margins.gain_margin, 1.0);
    EXPECT_GT(a.margins.phase_margin, 0.0);
    EXPECT_GT(a.margins.delay_margin, 0.0);
    ASSERT_FALSE(a.verdict.rightmost.roots.empty());
    EXPECT_LT(a.verdict.rightmost.roots.front().real(), 0.0);
  }
}

INSTANTIATE_TEST_SUITE_P(
    Thesis, ThesisSmithDesigns,
    ::testing::Values(
        ThesisDesign{"4_1", {"--velocity_loop.K=1", "--position_loop.K=3"}},
        ThesisDesign{"4_3",
                     {"--velocity_loop.objective=ramp", "--velocity_loop.K=1",
                      "--position_loop.objective=ramp", "--position_loop.K=5"}},
        ThesisDesign{"4_5",
                     {"--velocity_loop.objective=constant_disturbance", "--velocity_loop.K=2",
                      "--position_loop.objective=constant_disturbance", "--position_loop.K=3"}},
        ThesisDesign{"4_7",
                     {"--velocity_loop.objective=constant_disturbance+ramp_disturbance",
                      "--velocity_loop.K=1", "--velocity_loop.alpha4=0.5",
                      "--position_loop.objective=constant_disturbance+ramp_disturbance",
                      "--position_loop.K=3.5", "--position_loop.alpha4=1.5"}},
        ThesisDesign{"4_8",
                     {"--velocity_loop.objective=constant_disturbance+sine_disturbance",
                      "--velocity_loop.K=1", "--velocity_loop.alpha4=2", "--velocity_loop.alpha5=3",
                      "--velocity_loop.wd=1.5",
                      "--position_loop.objective=constant_disturbance+sine_disturbance",
                      "--position_loop.K=4", "--position_loop.alpha4=3", "--position_loop.alpha5=5",
                      "--position_loop.wd=1.5"}},
        ThesisDesign{"4_9", {"--velocity_loop.K=2", "--position_loop.K=4"}},
        ThesisDesign{"4_10", {"--velocity_loop.K=1", "--position_loop.K=5"}},
        ThesisDesign{"4_11",
                     {"--controller.mode=velocity",
                      "--velocity_loop.objective=constant_disturbance", "--velocity_loop.K=1"}}),
    [](const auto& param_info) { return "section_" + param_info.param.section; });

// The predictor's model of the delay is 0: C_v = M C0v, a P loop with gain K on the delayed
// integrator; K = 10 > pi/(2 Td) must be unstable and diverge in simulation.
TEST(Verdict, MismatchedModelDelayIsUnstableAndDiverges) {
  const scenario::Scenario s = testing::load_scenario(
      "[scenario]\nname = mismatch\nduration = 20\n[friction]\nmodel = none\n[observer]\n"
      "enabled = false\n[controller]\nmode = velocity\nmodel_delay = 0\n[velocity_loop]\nK = 10\n"
      "[velocity_reference]\nshape = step\n[limits]\nmax_velocity = 50\n");
  const control::Verdict v = control::stability(loops_of(s).velocity);
  EXPECT_FALSE(v.stable);
  EXPECT_EQ(v.unstable_roots, 2);
  EXPECT_TRUE(v.nyquist_agrees);
  ASSERT_FALSE(v.rightmost.roots.empty());
  EXPECT_GT(v.rightmost.roots.front().real(), 0.5);
  EXPECT_TRUE(testing::run(s).diverged);

  // the same design with the right model is stable, and a 10 % delay error is tolerated
  EXPECT_TRUE(cascade_stable(loops_of(
      testing::load_scenario("[controller]\nmode = velocity\n[velocity_loop]\nK = 10\n"))));
  EXPECT_TRUE(cascade_stable(loops_of(testing::load_scenario(
      "[controller]\nmode = velocity\nmodel_delay = 0.18\n[velocity_loop]\nK = 2\n"))));
}

TEST(Verdict, MismatchedPositionLoopIsUnstable) {
  // thesis 4.5 designs with a predictor that ignores the delay, high position gain
  const scenario::Scenario s = testing::load_scenario(
      "[controller]\nmodel_delay = 0\n[velocity_loop]\nobjective = constant_disturbance\nK = 6\n"
      "[position_loop]\nobjective = constant_disturbance\nK = 6\n");
  const ScenarioLoops loops = loops_of(s);
  const control::Verdict v = control::stability(*loops.position);
  EXPECT_FALSE(v.stable);
  EXPECT_TRUE(v.nyquist_agrees);
}

}  // namespace
}  // namespace sliderlab
