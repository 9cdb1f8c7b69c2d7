// check_scenario on scenario files written here: the cases it runs, their metrics against
// a run measured apart, every claim evaluated whatever it expects, and bad claims refused
// before anything runs.
#include "check/check.h"

#include <gtest/gtest.h>
#include <unistd.h>

#include <fstream>

#include "sweep/point_measure.h"
#include "test_support.h"

namespace sliderlab {
namespace {

namespace fs = std::filesystem;

class Check : public ::testing::Test {
 protected:
  void SetUp() override {
    dir_ = fs::temp_directory_path() / ("sliderlab_check_test_" + std::to_string(::getpid()));
    fs::create_directories(dir_);
  }
  void TearDown() override { fs::remove_all(dir_); }
  fs::path write(const std::string& name, const std::string& text) {
    std::ofstream(dir_ / name) << text;
    return dir_ / name;
  }
  std::string error_of(const fs::path& file) {
    try {
      check::prepare_check(file);
    } catch (const scenario::ScenarioError& e) {
      return e.what();
    }
    return "(no error)";
  }
  fs::path dir_;
};

// 4.1's step, shortened: 6 s is long enough for the observer to matter
const std::string kHead = "[scenario]\nname = short\nrig = " + testing::kSourceDir +
                          "/models/thesis_rig.ini\nduration = 6\n"
                          "[position_reference]\nshape = step\namplitude = 1\n";
const std::string kCases =
    "[case off]\nobserver.enabled = false\n"
    "[case on]\nfigure = Fig. 4.1\nobserver.enabled = true\n";

std::string claim(const std::string& name, const std::string& expr, const std::string& expect) {
  return "[claim " + name + "]\nref = 4.1\ntext = t\nexpr = " + expr + "\nexpect = " + expect +
         (expect == "holds" ? "" : "\nreason = measured otherwise") + "\n";
}

TEST_F(Check, RunsTheFilesCasesAndEvaluatesEveryClaimOnTheirMetrics) {
  const fs::path file =
      write("s.ini", kHead + kCases + claim("better", "on.iae < off.iae", "holds") +
                         claim("flipped", "on.iae < off.iae", "does_not_hold"));
  const check::ScenarioCheck c = check::check_scenario(file);
  EXPECT_EQ(c.name, "short");
  EXPECT_EQ(c.case_names, (std::vector<std::string>{"off", "on"}));
  EXPECT_EQ(c.cases[1].figure, "Fig. 4.1");
  // the metrics are those of the case's scenario measured on its own
  const scenario::Scenario on = scenario::load_text(kHead, "inline.ini");
  const report::Metrics direct = sweep::measure_point(on);
  EXPECT_EQ(c.cases[1].metrics.iae, direct.iae);
  ASSERT_EQ(c.claims.size(), 2u);
  // both claims are evaluated: the same observation, two expectations
  for (const check::ClaimResult& r : c.claims) {
    EXPECT_EQ(r.observed_holds, direct.iae < c.cases[0].metrics.iae) << r.name;
    ASSERT_TRUE(r.margin);
    EXPECT_DOUBLE_EQ(*r.margin, c.cases[0].metrics.iae - direct.iae);
  }
  EXPECT_TRUE(c.claims[0].as_expected());
  EXPECT_FALSE(c.claims[1].as_expected());
  EXPECT_FALSE(c.as_expected());
}

TEST_F(Check, AFileWithoutCasesRunsTheDefaultsAndTheBuiltInsItsClaimsName) {
  const fs::path file =
      write("s.ini", kHead + claim("c", "unmodified_observer.iae > compensated.iae", "holds"));
  const check::PreparedCheck p = check::prepare_check(file);
  std::vector<std::string> names;
  for (const scenario::Case& c : p.cases) names.push_back(c.name);
  EXPECT_EQ(names, (std::vector<std::string>{"no_friction", "uncompensated", "compensated",
                                             "unmodified_observer"}));
}

TEST_F(Check, AClaimNamingAnUnknownCaseOrMetricIsOneLineNamingFileClaimAndName) {
  const fs::path a = write("a.ini", kHead + kCases + claim("c", "of.iae < on.iae", "holds"));
  EXPECT_EQ(error_of(a), a.string() +
                             ": claim 'c': expr: unknown case 'of' in 'of.iae' (cases: "
                             "off, on)");
  const fs::path b = write("b.ini", kHead + kCases + claim("c", "off.iea < on.iae", "holds"));
  EXPECT_EQ(error_of(b), b.string() +
                             ": claim 'c': expr: unknown metric 'iea' in 'off.iea' "
                             "(cases: off, on)");
  const fs::path d = write("d.ini", kHead + kCases + claim("c", "off.iae <", "holds"));
  EXPECT_EQ(error_of(d).rfind(d.string() + ": claim 'c': expr: 'off.iae <': ", 0), 0u)
      << error_of(d);
}

TEST_F(Check, AFolderStandsForItsScenarioFilesInNaturalOrder) {
  for (const char* name : {"4_10_x.ini", "4_2_x.ini", "4_1_x.ini", "notes.txt"}) write(name, kHead);
  std::vector<std::string> names;
  for (const fs::path& f : check::scenario_files(dir_)) names.push_back(f.filename().string());
  EXPECT_EQ(names, (std::vector<std::string>{"4_1_x.ini", "4_2_x.ini", "4_10_x.ini"}));
  EXPECT_EQ(check::scenario_files(dir_ / "4_2_x.ini").size(), 1u);
}

}  // namespace
}  // namespace sliderlab
