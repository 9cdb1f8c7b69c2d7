// check_scenario on scenario files written here: the cases it runs, their metrics against
// a run measured apart, every claim evaluated whatever it expects, and bad claims refused
// before anything runs.
#include "check/check.h"

#include <gtest/gtest.h>
#include <unistd.h>

#include <algorithm>
#include <fstream>

#include "scenario/measure.h"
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
  const report::Metrics direct = scenario::measure(on).metrics;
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
  for (const check::PreparedCase& c : p.cases) names.push_back(c.label);
  EXPECT_EQ(names, (std::vector<std::string>{"no_friction", "uncompensated", "compensated",
                                             "unmodified_observer"}));
}

TEST_F(Check, AClaimNamingAnUnknownCaseOrMetricIsOneLineNamingFileClaimAndName) {
  const fs::path a = write("a.ini", kHead + kCases + claim("c", "of.iae < on.iae", "holds"));
  EXPECT_EQ(error_of(a), a.string() +
                             ": claim 'c': expr: unknown case 'of' in 'of.iae' (cases: "
                             "off, on)");
  const fs::path b = write("b.ini", kHead + kCases + claim("c", "off.iea < on.iae", "holds"));
  EXPECT_EQ(error_of(b), b.string() + ": claim 'c': expr: unknown metric 'iea' in 'off.iea'");
  const fs::path d = write("d.ini", kHead + kCases + claim("c", "off.iae <", "holds"));
  EXPECT_EQ(error_of(d).rfind(d.string() + ": claim 'c': expr: 'off.iae <': ", 0), 0u)
      << error_of(d);
}

TEST_F(Check, CasesPicksAmongTheFilesCasesAndSkipsTheClaimsNamingOthers) {
  const fs::path file = write("s.ini", kHead + kCases + "[case stiff]\nobserver.k = 20\n" +
                                           claim("better", "on.iae < off.iae", "holds") +
                                           claim("on_small", "on.iae < 100", "holds"));
  check::CheckOptions options;
  options.cases = {"stiff", "on"};
  const check::ScenarioCheck c = check::check_scenario(file, options);
  EXPECT_EQ(c.case_names, (std::vector<std::string>{"stiff", "on"}));  // in --cases order
  ASSERT_EQ(c.claims.size(), 1u);
  EXPECT_EQ(c.claims[0].name, "on_small");
  EXPECT_EQ(c.skipped_claims, 1u);
  options.cases = {"on", "nobody"};
  try {
    check::prepare_check(file, options);
    ADD_FAILURE() << "an unknown case was accepted";
  } catch (const scenario::ScenarioError& e) {
    EXPECT_EQ(std::string(e.what()),
              file.string() + ": --cases: unknown case 'nobody' (cases: off, on, stiff)");
  }
  options.cases = {"on", "on"};
  EXPECT_THROW(check::prepare_check(file, options), scenario::ScenarioError);
}

TEST_F(Check, CommandLineKeysApplyToEveryCase) {
  const fs::path file = write("s.ini", kHead + kCases);
  check::CheckOptions options;
  options.command_line = {"--scenario.duration=3"};
  const check::ScenarioCheck c = check::check_scenario(file, options);
  // each case measured as its scenario with the key given directly
  scenario::LoadOptions shorter;
  shorter.command_line = {"--scenario.duration=3"};
  const report::Metrics off =
      scenario::measure(
          scenario::load_text(kHead + "[observer]\nenabled = false\n", "inline.ini", shorter))
          .metrics;
  const report::Metrics long_off =
      scenario::measure(scenario::load_text(kHead + "[observer]\nenabled = false\n", "inline.ini"))
          .metrics;
  ASSERT_EQ(c.cases.size(), 2u);
  EXPECT_EQ(c.cases[0].metrics.iae, off.iae);
  EXPECT_NE(c.cases[0].metrics.iae, long_off.iae);  // the key did change the run
  // a case that sets the key to another value is refused, naming both
  options.command_line = {"--observer.enabled=false"};
  EXPECT_THROW(check::prepare_check(file, options), scenario::ScenarioError);
}

TEST_F(Check, AnImportedCaseRunsWithItsOwnFilesKeys) {
  // the other file: a ramp instead of a step, so its case differs from ours
  const std::string other = "[scenario]\nname = other\nrig = " + testing::kSourceDir +
                            "/models/thesis_rig.ini\nduration = 4\n"
                            "[position_reference]\nshape = ramp\namplitude = 1\n"
                            "[case plain]\nobserver.enabled = false\n";
  fs::create_directories(dir_ / "sub");
  write("sub/other.ini", other);
  const fs::path file = write("s.ini", kHead + kCases + "[import there]\nfile = sub/other.ini\n" +
                                           claim("cross", "off.iae > there.plain.iae", "holds"));
  const check::ScenarioCheck c = check::check_scenario(file);
  EXPECT_EQ(c.case_names, (std::vector<std::string>{"off", "on", "there.plain"}));
  const report::Metrics direct =
      scenario::measure(scenario::load_text(other + "[observer]\nenabled = false\n", "inline.ini"))
          .metrics;
  EXPECT_EQ(c.cases[2].metrics.iae, direct.iae);
  ASSERT_EQ(c.claims.size(), 1u);
  EXPECT_EQ(c.claims[0].observed_holds, c.cases[0].metrics.iae > direct.iae);
  EXPECT_DOUBLE_EQ(*c.claims[0].margin, c.cases[0].metrics.iae - direct.iae);
  // an import no claim names runs nothing
  const fs::path quiet = write("q.ini", kHead + kCases + "[import there]\nfile = sub/other.ini\n");
  EXPECT_EQ(check::prepare_check(quiet).cases.size(), 2u);
}

TEST_F(Check, ABadImportIsOneLineNamingFileSectionAndKeyBeforeAnythingRuns) {
  fs::create_directories(dir_ / "sub");
  write("sub/other.ini", kHead + "[case plain]\nobserver.enabled = false\n");
  const fs::path missing =
      write("m.ini", kHead + kCases + "[import there]\nfile = sub/nowhere.ini\n");
  EXPECT_EQ(error_of(missing).rfind(missing.string() + ": import 'there': file: ", 0), 0u)
      << error_of(missing);
  EXPECT_NE(error_of(missing).find("nowhere.ini"), std::string::npos) << error_of(missing);
  const fs::path unknown =
      write("u.ini", kHead + kCases + "[import there]\nfile = sub/other.ini\n" +
                         claim("c", "there.plane.iae < 1", "holds"));
  EXPECT_EQ(error_of(unknown), unknown.string() +
                                   ": claim 'c': expr: unknown case 'plane' of import 'there' in "
                                   "'there.plane.iae' (cases: plain)");
  const fs::path short_name =
      write("n.ini", kHead + kCases + "[import there]\nfile = sub/other.ini\n" +
                         claim("c", "there.iae < 1", "holds"));
  EXPECT_EQ(error_of(short_name),
            short_name.string() + ": claim 'c': expr: 'there.iae' is not IMPORT.CASE.METRIC");
}

TEST_F(Check, ASweepsPointsAreMeasuredOnTheirOwnAndReadWhole) {
  const fs::path file =
      write("s.ini", kHead + kCases +
                         "[sweep k]\nfigure = Fig. 4.6\ngrid = observer.k=1,5,20\n"
                         "observer.mu = 1\n" +
                         claim("range", "k.iae.max > k.iae.min", "holds"));
  const check::ScenarioCheck c = check::check_scenario(file);
  ASSERT_EQ(c.sweeps.size(), 1u);
  const check::SweepResult& k = c.sweeps[0];
  EXPECT_EQ(k.keys, (std::vector<std::string>{"observer.k"}));
  ASSERT_EQ(k.metrics.size(), 3u);
  std::vector<double> iae;
  for (const char* value : {"1", "5", "20"}) {
    const report::Metrics direct =
        scenario::measure(
            scenario::load_text(kHead + "[observer]\nmu = 1\nk = " + std::string(value) + "\n",
                                "inline.ini"))
            .metrics;
    iae.push_back(direct.iae);
  }
  for (size_t i = 0; i < 3; ++i) EXPECT_EQ(k.metrics[i].iae, iae[i]) << i;
  ASSERT_EQ(c.claims.size(), 1u);
  const double high = std::max({iae[0], iae[1], iae[2]}), low = std::min({iae[0], iae[1], iae[2]});
  EXPECT_TRUE(c.claims[0].observed_holds);
  EXPECT_DOUBLE_EQ(*c.claims[0].margin, high - low);
}

TEST_F(Check, ABadSweepIsOneLineNamingFileSectionAndKey) {
  const auto with = [&](const std::string& name, const std::string& sweep,
                        const std::string& expr = "k.iae.max > 0") {
    return error_of(write(name, kHead + kCases + sweep + claim("c", expr, "holds")));
  };
  EXPECT_EQ(with("a.ini", "[sweep k]\ngrid = observer.k\n"),
            (dir_ / "a.ini").string() + ": sweep 'k': grid: 'observer.k': not KEY=V1,V2,..., " +
                "KEY=START:STOP:N or KEY=log:START:STOP:N");
  EXPECT_EQ(with("b.ini", "[sweep k]\ngrid = observer.k=1:20:13\ngrid = observer.mu=1:2:5\n"),
            (dir_ / "b.ini").string() + ": sweep 'k': grid: 65 points; a [sweep] runs at most 64");
  EXPECT_EQ(with("c.ini", "[sweep k]\ngrid = observer.k=1,2\nobserver.k = 3\n"),
            (dir_ / "c.ini").string() + ": sweep 'k': observer.k: set and swept; drop one");
  EXPECT_EQ(with("d.ini", "[sweep k]\ngrid = observer.k=1,2\n", "k.iae.median > 0"),
            (dir_ / "d.ini").string() +
                ": claim 'c': expr: unknown statistic 'median' in 'k.iae.median' (min, max, "
                "mean, count, increasing, decreasing, reversals, monotone)");
  EXPECT_NE(with("e.ini", "[sweep k]\ngrid = observer.k=1,abc\n").find("sweep 'k'"),
            std::string::npos);
  // a range too long for a [sweep] is refused before its values are made, as the file's
  EXPECT_EQ(with("f.ini", "[sweep k]\ngrid = observer.k=1:2:1000000000\n"),
            (dir_ / "f.ini").string() +
                ": sweep 'k': grid: 'observer.k=1:2:1000000000': N over the limit of 64 points");
  EXPECT_EQ(with("g.ini", "[sweep k]\ngrid = observer.k=1,2\ngrid = observer.k=3\n"),
            (dir_ / "g.ini").string() + ": sweep 'k': grid: key 'observer.k' given twice");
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
