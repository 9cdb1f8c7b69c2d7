// The servo's keys: each bad value is one error naming its key, the keys a run does not
// read are warned of, and a run without them records no new columns.
#include <gtest/gtest.h>

#include <set>

#include "scenario/build.h"
#include "scenario/unused.h"
#include "test_support.h"

namespace sliderlab {
namespace {

const std::string kIni = "[scenario]\nduration = 1\n";

std::string blamed(const std::string& flag) {
  try {
    testing::load_scenario(kIni, {flag});
  } catch (const scenario::ScenarioError& e) {
    EXPECT_EQ(std::string(e.what()).find('\n'), std::string::npos) << e.what();
    return e.key();
  }
  return "(accepted)";
}

TEST(ServoKeys, EachBadValueBlamesItsKey) {
  EXPECT_EQ(blamed("--actuator.u_max=0"), "actuator.u_max");
  EXPECT_EQ(blamed("--actuator.slew_rate=-1"), "actuator.slew_rate");
  EXPECT_EQ(blamed("--sensor.resolution=-1e-6"), "sensor.resolution");
  EXPECT_EQ(blamed("--sensor.noise=-1"), "sensor.noise");
  EXPECT_EQ(blamed("--sensor.seed=1.5"), "sensor.seed");
  EXPECT_EQ(blamed("--sensor.delay=0.0015"), "sensor.delay");
  EXPECT_EQ(blamed("--sensor.velocity=tacho"), "sensor.velocity");
  EXPECT_EQ(blamed("--sensor.velocity=filtered"), "sensor.velocity_cutoff");
  EXPECT_EQ(blamed("--observer.velocity_deadband=-0.1"), "observer.velocity_deadband");
  EXPECT_EQ(blamed("--controller.sample_time=0"), "controller.sample_time");
}

TEST(ServoKeys, LimitsWithCompensationAtTheActuatorAreRefused) {
  try {
    testing::load_scenario(kIni, {"--actuator.u_max=5", "--observer.compensation=actuator"});
    ADD_FAILURE() << "accepted";
  } catch (const scenario::ScenarioError& e) {
    EXPECT_EQ(e.key(), "actuator.u_max");
    // the message says why and what to set
    const std::string what = e.what();
    EXPECT_NE(what.find("known only Td after the controller issued u"), std::string::npos) << what;
    EXPECT_NE(what.find("set observer.compensation = command"), std::string::npos) << what;
    EXPECT_EQ(what.find('\n'), std::string::npos) << what;
  }
}

TEST(ServoKeys, KeysTheRunDoesNotReadAreWarnedOf) {
  const auto s = testing::load_scenario(
      kIni, {"--actuator.anti_windup=false", "--sensor.seed=3", "--sensor.velocity_cutoff=10"});
  std::set<std::string> warned;
  for (const auto& u : scenario::unused_keys(s)) warned.insert(u.key);
  EXPECT_EQ(warned, (std::set<std::string>{"actuator.anti_windup", "sensor.seed",
                                           "sensor.velocity_cutoff"}));
  const auto read = testing::load_scenario(
      kIni, {"--actuator.u_max=3", "--actuator.anti_windup=false", "--sensor.noise=1e-6",
             "--sensor.seed=3", "--sensor.velocity=filtered", "--sensor.velocity_cutoff=10"});
  EXPECT_TRUE(scenario::unused_keys(read).empty());
  EXPECT_EQ(scenario::trace_extras(read), sim::kTraceLimiter | sim::kTraceSensor);
  EXPECT_EQ(scenario::trace_extras(testing::load_scenario(kIni)), 0u);
}

}  // namespace
}  // namespace sliderlab
