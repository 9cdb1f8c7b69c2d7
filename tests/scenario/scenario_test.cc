#include "scenario/scenario.h"

#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>

#include "test_support.h"

namespace sliderlab {
namespace {

namespace fs = std::filesystem;

class ScenarioFiles : public ::testing::Test {
 protected:
  void SetUp() override {
    dir_ = fs::temp_directory_path() /
           ("sliderlab_scenario_" +
            std::string(::testing::UnitTest::GetInstance()->current_test_info()->name()));
    fs::remove_all(dir_);
    fs::create_directories(dir_ / "rigs");
  }
  void TearDown() override { fs::remove_all(dir_); }
  fs::path write(const std::string& name, const std::string& text) {
    std::ofstream(dir_ / name) << text;
    return dir_ / name;
  }
  fs::path dir_;
};

TEST_F(ScenarioFiles, PrecedenceIsCommandLineThenScenarioThenRigThenDefaults) {
  write("rigs/rig.ini", "[plant]\nmass = 7\ndelay = 0.1\n[friction]\nmodel = coulomb\na_c = 2\n");
  const auto file = write("s.ini", "[scenario]\nrig = rigs/rig.ini\n[plant]\nmass = 8\n");
  scenario::LoadOptions options;
  options.command_line = {"--friction.a_c=3"};
  const auto s = scenario::load(file, options);
  EXPECT_EQ(s.mass, 8.0);                           // scenario over rig
  EXPECT_EQ(s.delay, 0.1);                          // rig over default
  EXPECT_EQ(s.friction_parameters.at("a_c"), "3");  // command line over rig
  EXPECT_EQ(s.dt, 1e-3);                            // default
  EXPECT_EQ(s.rig_file, dir_ / "rigs/rig.ini");     // relative to the scenario file
}

TEST_F(ScenarioFiles, ErrorsNameTheFileAndTheKey) {
  const auto expect_error = [&](const std::string& text, const std::vector<std::string>& args,
                                const std::string& needle) {
    const auto file = write("bad.ini", text);
    scenario::LoadOptions options;
    options.command_line = args;
    try {
      scenario::load(file, options);
      ADD_FAILURE() << "no error for: " << text;
    } catch (const scenario::ScenarioError& e) {
      EXPECT_NE(std::string(e.what()).find(needle), std::string::npos) << e.what();
    }
  };
  const std::string f = (dir_ / "bad.ini").string();
  expect_error("[plant]\nmas = 3\n", {},
               f + ": unknown key 'plant.mas' (did you mean 'plant.mass'?)");
  expect_error("[plant]\nmass = -1\n", {}, f + ": plant.mass: must be > 0");
  expect_error("[plant]\nmass = heavy\n", {}, f + ": plant.mass: 'heavy' is not a number");
  expect_error("[plant]\nmass = nan\n", {}, f + ": plant.mass: 'nan' is not a finite number");
  expect_error("[plant]\ndelay = -0.1\n", {}, f + ": plant.delay: must be >= 0");
  expect_error("[plant]\ndelay = 0.2005\n", {}, "plant.delay: 0.2005 s is not a whole number");
  expect_error("[scenario]\ndt = 0\n", {}, f + ": scenario.dt: must be > 0");
  expect_error("[scenario]\nrig = missing.ini\n", {},
               f + ": scenario.rig: cannot open rig file 'missing.ini' (looked for " +
                   (dir_ / "missing.ini").string() + ", relative to the scenario file " + f + ")");
  expect_error("[friction]\nmodel = glue\n", {}, f + ": friction.model: unknown model 'glue'");
  expect_error("[friction]\nmodel = coulomb\nb1 = 3\n", {},
               f + ": friction.b1: not a parameter of model 'coulomb'");
  expect_error("[observer]\nenabled = maybe\n", {},
               "observer.enabled: 'maybe' is not true or false");
  expect_error("[velocity_loop]\nobjective = wobble\n", {}, "velocity_loop.objective");
  expect_error("[position_reference]\nshape = wave\n", {}, "position_reference.shape");
  expect_error("[plant]\nmass = 3\nmass = 4\n", {}, "plant.mass");
  // '#' starts a comment anywhere, so this name is empty: it would not print back (found
  // by the scenario fuzzer: the resolved INI then loaded with the default name)
  expect_error("[scenario]\nname = # a rig\n", {}, f + ": scenario.name: is empty");
  expect_error("", {"--plant.mass=0"}, "command line: plant.mass: must be > 0");
  expect_error("", {"--plant.ma=3"}, "command line: unknown key 'plant.ma'");
}

TEST_F(ScenarioFiles, ARigsOwnParametersDoNotBlockSwitchingTheModel) {
  write("rig.ini", "[friction]\nmodel = thesis\nb1 = 5\n");
  const auto file = write("s.ini", "[scenario]\nrig = rig.ini\n");
  scenario::LoadOptions options;
  options.command_line = {"--friction.model=none"};
  EXPECT_EQ(scenario::load(file, options).friction_model, "none");
}

TEST(ScenarioKeys, EveryKeyHasAMeaningAndTheThesisDefaults) {
  const auto keys = scenario::all_keys();
  ASSERT_GT(keys.size(), 40u);
  for (const auto& key : keys) EXPECT_FALSE(key.meaning.empty()) << key.key;
  const auto find = [&](const std::string& name) {
    for (const auto& k : keys)
      if (k.key == name) return k;
    return scenario::KeyInfo{};
  };
  EXPECT_EQ(find("plant.mass").default_value, "5");
  EXPECT_EQ(find("plant.mass").unit, "kg");
  EXPECT_EQ(find("plant.delay").default_value, "0.2");
  EXPECT_EQ(find("friction.b1").default_value, "5");
}

TEST(ScenarioFilesShipped, TheThesisScenarioLoads) {
  const auto s = scenario::load(testing::kSourceDir + "/scenarios/thesis/4_1_step.ini");
  EXPECT_EQ(s.name, "4_1_step");
  EXPECT_EQ(s.friction_model, "thesis");
  EXPECT_EQ(s.position_loop.K, 3.0);
  EXPECT_EQ(s.observer_mu, 1.2);
}

}  // namespace
}  // namespace sliderlab
