// Given keys a run does not read are named with the reason, one each; keys it reads are not.
#include "scenario/unused.h"

#include <gtest/gtest.h>

#include <map>

#include "scenario/cases.h"
#include "scenario/describe.h"
#include "test_support.h"

namespace sliderlab {
namespace {

using testing::load_scenario;

// key -> why, for the unused keys of a scenario
std::map<std::string, std::string> unused(const scenario::Scenario& s) {
  std::map<std::string, std::string> keys;
  for (const auto& u : scenario::unused_keys(s)) keys[u.key] = u.why;
  return keys;
}

const std::string kPositionStep =
    "[position_reference]\nshape = step\namplitude = 1\n[position_loop]\nK = 3\n"
    "[observer]\nk = 5\nmu = 1.2\n";

TEST(UnusedKeys, AScenarioThatReadsEveryKeyItGivesHasNone) {
  EXPECT_TRUE(unused(load_scenario(kPositionStep)).empty());
  EXPECT_TRUE(
      scenario::unused_keys(scenario::load(testing::kSourceDir + "/scenarios/thesis/4_1_step.ini"))
          .empty());
}

TEST(UnusedKeys, VelocityModeLeavesThePositionReferenceAndLoopUnread) {
  const auto keys = unused(load_scenario(kPositionStep, {"--controller.mode=velocity"}));
  const std::map<std::string, std::string> expected = {
      {"position_loop.K", "controller.mode = velocity has no position loop"},
      {"position_reference.amplitude", "controller.mode = velocity tracks velocity_reference only"},
      {"position_reference.shape", "controller.mode = velocity tracks velocity_reference only"}};
  EXPECT_EQ(keys, expected);
}

TEST(UnusedKeys, EachWarningNamesTheSourceThatGaveTheKey) {
  const auto s = load_scenario("[friction]\nmodel = lugre\n", {"--friction.zero_speed=stick"});
  const auto list = scenario::unused_keys(s);
  ASSERT_EQ(list.size(), 1u);
  EXPECT_EQ(scenario::warning_line(list.front()),
            "command line: friction.zero_speed: warning: not used: friction.model = lugre is "
            "dynamic: it has no zero-speed mode");
  // a static law does read it
  EXPECT_TRUE(unused(load_scenario("[friction]\nzero_speed = stick\n")).empty());
}

TEST(UnusedKeys, EveryChoiceThatLeavesAKeyUnreadIsNamed) {
  struct Case {
    std::string ini;
    std::vector<std::string> command_line;
    std::string key;
  };
  const std::vector<Case> cases = {
      {"[observer]\nenabled = false\nk = 3\n", {}, "observer.k"},
      {"[observer]\ntype = fixed\nmu = 2\n", {}, "observer.mu"},
      {"[observer]\nfixed_error = 0.1\n", {}, "observer.fixed_error"},
      {"[observer]\nfunction = atan\nmu = 2\n", {}, "observer.mu"},
      {"[observer]\nn = 2\n", {}, "observer.n"},  // power: k |v|^mu
      {"[drive]\namplitude = 3\n", {}, "drive.amplitude"},
      {"[controller]\ntype = open_loop\n[drive]\nsignal = constant\nrate = 2\n", {}, "drive.rate"},
      {"[controller]\ntype = open_loop\n[velocity_loop]\nK = 2\n", {}, "velocity_loop.K"},
      {"[controller]\ntype = p-p\n[velocity_loop]\nK = 2\n", {}, "velocity_loop.K"},
      {"[controller]\ntype = p-p\n[velocity_loop]\nI = 2\n", {}, "velocity_loop.I"},
      {"[velocity_loop]\nP = 2\n", {}, "velocity_loop.P"},              // smith
      {"[disturbance]\namplitude = 2\n", {}, "disturbance.amplitude"},  // shape zero
      {"[position_reference]\nshape = step\nslope = 2\n", {}, "position_reference.slope"},
      {"[position_reference]\nshape = ramp\namplitude = 2\n", {}, "position_reference.amplitude"},
      {"[friction]\nmodel = none\nzero_speed = stick\n", {}, "friction.zero_speed"},
      {"[plant]\ngravity = 9.8\n", {}, "plant.gravity"},  // friction given as force
      {"[friction]\nmodel = dahl\n[scenario]\n",
       {"--friction.zero_speed=stick"},
       "friction.zero_speed"},
  };
  for (const Case& c : cases) {
    const auto keys = unused(load_scenario(c.ini, c.command_line));
    EXPECT_EQ(keys.size(), 1u) << c.ini;
    EXPECT_TRUE(keys.count(c.key)) << c.ini << " should leave " << c.key << " unread";
  }
  // and the same keys where the run reads them
  const std::vector<std::string> read = {
      "[observer]\nfunction = even_power\nn = 2\n",
      "[observer]\ntype = fixed\nfixed_error = 0.1\n",
      "[controller]\ntype = pi-pi\n[velocity_loop]\nI = 2\n",
      "[controller]\ntype = open_loop\n[drive]\nsignal = ramp\nrate = 2\n",
      "[disturbance]\nshape = sine\namplitude = 2\nphase = 1\n",
      "[friction]\ngiven_as = coefficient\nb1 = 0.1\n[plant]\ngravity = 9.8\n",
  };
  for (const std::string& ini : read) EXPECT_TRUE(unused(load_scenario(ini)).empty()) << ini;
}

TEST(UnusedKeys, ACompareWarnsOnlyOfKeysNoCaseReads) {
  // the observer's gain is unread in the uncompensated case but read in the compensated one
  std::vector<scenario::Scenario> runs;
  for (const std::string& name : scenario::default_case_names())
    runs.push_back(scenario::load_text("[observer]\nk = 3\n[velocity_loop]\nP = 2\n", "s.ini",
                                       scenario::with_case({}, *scenario::find_case(name))));
  std::vector<const scenario::Scenario*> all;
  for (const auto& s : runs) all.push_back(&s);
  const auto list = scenario::unused_in_all(all);
  ASSERT_EQ(list.size(), 1u);
  EXPECT_EQ(list.front().key, "velocity_loop.P");
  EXPECT_EQ(list.front().source, "s.ini");
}

TEST(UnusedKeys, TheKeyReferenceNamesTheShapesThatReadASignalsAmplitude) {
  std::string meaning;
  for (const auto& info : scenario::all_keys())
    if (info.key == "disturbance.amplitude") meaning = info.meaning;
  for (const std::string shape : {"step", "ramp", "triangle", "sine", "square"}) {
    const auto s = load_scenario("[disturbance]\nshape = " + shape + "\namplitude = 2\n");
    const bool read = unused(s).empty();
    EXPECT_EQ(meaning.find(read ? shape : "(" + shape + " ignores it)") != std::string::npos, true)
        << shape << (read ? " reads" : " ignores") << " the amplitude; keys says: " << meaning;
  }
}

TEST(DescribeRun, TheSummaryNamesWhatRan) {
  EXPECT_EQ(scenario::describe_run(load_scenario(kPositionStep)),
            "Smith-predictor position control, thesis friction (naive at v = 0), observer on "
            "(adaptive, power g(v) = k |v|^mu (Friedland-Park))");
  EXPECT_EQ(scenario::describe_run(
                load_scenario("[friction]\nmodel = lugre\n[observer]\nenabled = false\n",
                              {"--friction.zero_speed=stick", "--controller.mode=velocity"})),
            "Smith-predictor velocity control, lugre friction (dynamic), observer off");
  EXPECT_EQ(scenario::describe_run(load_scenario(
                "[controller]\ntype = pi-pi\n[friction]\nzero_speed = stick\n[observer]\n"
                "type = fixed\nfixed_error = -0.2\ncompensation = actuator\n")),
            "pi-pi position control, thesis friction (stick at v = 0), observer on (fixed "
            "compensation, the rig's law -20 %, F_hat at the actuator)");
  EXPECT_EQ(scenario::describe_run(
                load_scenario("[controller]\ntype = open_loop\n[drive]\nsignal = ramp\nrate = 1\n"
                              "[friction]\nmodel = none\n[observer]\nenabled = false\n")),
            "open-loop drive (ramp), no friction (none), observer off");
}

}  // namespace
}  // namespace sliderlab
