// The spring, anchor, load and load-friction keys as the scenario language reads them:
// their warnings when unread, the record that loads back to the same scenario, the load's
// own friction (coefficient form on the load's weight), and rig files that hold them.
#include <gtest/gtest.h>

#include <map>

#include "scenario/build.h"
#include "scenario/unused.h"
#include "sim/rig.h"
#include "test_support.h"

namespace sliderlab {
namespace {

using testing::load_scenario;

std::map<std::string, std::string> unused(const scenario::Scenario& s) {
  std::map<std::string, std::string> keys;
  for (const auto& u : scenario::unused_keys(s)) keys[u.key] = u.why;
  return keys;
}

TEST(ComplianceKeys, AnchorWithoutSpringAndLoadKeysWithoutLoadAreNamedUnused) {
  const auto keys = unused(
      load_scenario("[anchor]\nshape = ramp\nslope = 0.1\n[load]\nstiffness = 5\n[load_friction]\n"
                    "model = coulomb\n"));
  const std::string no_spring = "spring.stiffness and spring.damping are 0: there is no spring";
  const std::string no_load = "load.mass = 0: there is no load body";
  const std::map<std::string, std::string> expected = {{"anchor.shape", no_spring},
                                                       {"anchor.slope", no_spring},
                                                       {"load.stiffness", no_load},
                                                       {"load_friction.model", no_load}};
  EXPECT_EQ(keys, expected);
  // with a spring the ramp reads its slope but not its amplitude
  const auto with_spring = unused(load_scenario(
      "[spring]\nstiffness = 2\n[anchor]\nshape = ramp\nslope = 0.1\namplitude = 3\n"));
  ASSERT_EQ(with_spring.size(), 1u);
  EXPECT_EQ(with_spring.at("anchor.amplitude"), "anchor.shape = ramp does not read it");
}

TEST(ComplianceKeys, TheRecordLoadsBackToTheSameScenario) {
  scenario::LoadOptions options;
  options.command_line = {"--scenario.rig=" + testing::kSourceDir + "/models/two_mass_rig.ini",
                          "--load_friction.model=lugre", "--load_friction.sigma2=0.3",
                          "--spring.stiffness=4", "--anchor.shape=sine"};
  const scenario::Scenario s =
      scenario::load(testing::kSourceDir + "/scenarios/thesis/4_1_step.ini", options);
  EXPECT_NE(s.resolved_ini.find("[load_friction]\nmodel = lugre\nzero_speed = naive\n"),
            std::string::npos);
  EXPECT_NE(s.resolved_ini.find("F_v = 0.3\n"), std::string::npos);
  const scenario::Scenario again = testing::load_scenario(s.resolved_ini);
  // the same keys; the record of s also names the rig in a comment line
  EXPECT_EQ(again.resolved_ini, s.resolved_ini.substr(s.resolved_ini.find('\n') + 1));
  EXPECT_EQ(again.two_mass.load_mass, 3.0);
  EXPECT_EQ(again.spring.stiffness, 4.0);
}

TEST(ComplianceKeys, LoadFrictionInCoefficientFormActsOnTheLoadsWeight) {
  // mu = 0.1 on a 3 kg load under 10 m/s^2: 3 N of Coulomb friction on the load alone
  const scenario::Scenario s = load_scenario(
      "[plant]\nmass = 1\ngravity = 10\n[friction]\nmodel = none\ngiven_as = coefficient\n"
      "[load]\nmass = 3\nstiffness = 100\n[load_friction]\nmodel = coulomb\na_c = 0.1\n");
  sim::SimulationSetup setup = scenario::build_simulation(s);
  ASSERT_TRUE(setup.load_friction);
  sim::Rig rig(setup.rig, std::move(setup.friction), std::move(setup.load_friction));
  for (int k = 0; k < 2000; ++k) rig.step(10.0);
  EXPECT_EQ(rig.last_load_friction(), 3.0);
  EXPECT_EQ(rig.last_motor_friction(), 0.0);
}

TEST(ComplianceKeys, ARigFileMayHoldTheSpringAndTheLoad) {
  const scenario::Scenario s =
      load_scenario("[scenario]\nrig = " + testing::kSourceDir + "/models/two_mass_rig.ini\n");
  EXPECT_TRUE(s.two_mass_rig());
  EXPECT_EQ(s.load_friction_model, "thesis");
  EXPECT_EQ(s.two_mass.encoder, sim::EncoderSide::motor);
  const scenario::Scenario flipped =
      load_scenario("[scenario]\nrig = " + testing::kSourceDir + "/models/two_mass_rig.ini\n",
                    {"--load.encoder=load"});
  const sim::RunResult a = testing::run(s), b = testing::run(flipped);
  // the same motion seen from the two sides: the positions differ by the coupling's stretch
  ASSERT_EQ(a.trace.rows.size(), b.trace.rows.size());
  EXPECT_NE(a.trace.rows.back().p, b.trace.rows.back().p);
}

}  // namespace
}  // namespace sliderlab
