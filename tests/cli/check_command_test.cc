// `sliderlab check` as a user runs it: exit 0 when every verdict is the expected one, 4
// when one is not, 2 for bad input with nothing written; --json, --out, and the README's
// table, which must be the command's own --markdown output.
#include <gtest/gtest.h>

#include <nlohmann/json.hpp>

#include "cli/cli_support.h"

namespace sliderlab {
namespace {

namespace fs = std::filesystem;
using CheckCommand = testing::CommandTest;

const std::string kScenario = "[scenario]\nname = short\nrig = " + SLIDERLAB_SOURCE_DIR +
                              "/models/thesis_rig.ini\nduration = 6\n"
                              "[case off]\nobserver.enabled = false\n"
                              "[case on]\nobserver.enabled = true\n";

std::string claim(const std::string& expect) {
  return "[claim better]\nref = 4.1, Fig. 4.1\ntext = the observer helps\n"
         "expr = on.iae < off.iae\nexpect = " +
         expect + (expect == "holds" ? "" : "\nreason = flipped on purpose") + "\n";
}

TEST_F(CheckCommand, ExitsZeroWhenEveryVerdictIsAsExpected) {
  const fs::path file = write("s.ini", kScenario + claim("holds"));
  const fs::path json = dir_ / "check.json";
  const auto r = sliderlab("check '" + file.string() + "' --json '" + json.string() + "'");
  ASSERT_EQ(r.exit_code, 0) << r.err;
  EXPECT_EQ(r.out.rfind("claim", 0), 0u) << r.out;
  EXPECT_NE(r.out.find("short/better  4.1, Fig. 4.1  holds     holds"), std::string::npos) << r.out;
  EXPECT_NE(r.out.find("1 of 1 claims as expected\n"), std::string::npos);
  const nlohmann::json doc = nlohmann::json::parse(testing::slurp(json));
  EXPECT_EQ(doc["claims"], 1);
  EXPECT_EQ(doc["as_expected"], 1);
  const auto& c = doc["scenarios"][0]["claims"][0];
  EXPECT_EQ(c["observed"], "holds");
  // the margin is b - a of the two cases' IAE as the JSON reports them
  const auto& cases = doc["scenarios"][0]["cases"];
  EXPECT_DOUBLE_EQ(c["margin"].get<double>(), cases[0]["metrics"]["iae"].get<double>() -
                                                  cases[1]["metrics"]["iae"].get<double>());
}

TEST_F(CheckCommand, AFlippedExpectationExitsFourAndIsMarked) {
  const fs::path file = write("s.ini", kScenario + claim("does_not_hold"));
  const auto r = sliderlab("check '" + file.string() + "'");
  EXPECT_EQ(r.exit_code, 4) << r.err;
  EXPECT_NE(r.out.find("does not hold  holds"), std::string::npos) << r.out;
  EXPECT_NE(r.out.find("UNEXPECTED"), std::string::npos) << r.out;
  EXPECT_NE(r.out.find("0 of 1 claims as expected\n"), std::string::npos);
}

TEST_F(CheckCommand, BadInputExitsTwoWithOneLineAndWritesNothing) {
  const fs::path file = write(
      "s.ini", kScenario + "[claim c]\nref = 4.1\nexpr = on.iae < nobody.iae\nexpect = holds\n");
  const fs::path json = dir_ / "check.json";
  const auto r = sliderlab("check '" + file.string() + "' --json '" + json.string() + "' --out '" +
                           (dir_ / "o").string() + "'");
  EXPECT_EQ(r.exit_code, 2);
  EXPECT_EQ(r.err,
            "sliderlab check: " + file.string() +
                ": claim 'c': expr: unknown case 'nobody' in 'nobody.iae' (cases: off, on)\n");
  EXPECT_FALSE(fs::exists(json));
  EXPECT_FALSE(fs::exists(dir_ / "o"));
  EXPECT_EQ(sliderlab("check").exit_code, 2);
  EXPECT_EQ(sliderlab("check '" + file.string() + "' --json /nonexistent/x.json").exit_code, 2);
}

TEST_F(CheckCommand, OutKeepsEachCasesTraceAndMetrics) {
  const fs::path file = write("s.ini", kScenario + claim("holds"));
  const fs::path out = dir_ / "o";
  const auto r = sliderlab("check '" + file.string() + "' -q --out '" + out.string() + "'");
  ASSERT_EQ(r.exit_code, 0) << r.err;
  EXPECT_EQ(r.out, "");
  for (const char* c : {"off", "on"}) {
    EXPECT_TRUE(fs::exists(out / "s" / c / "trace.csv")) << c;
    EXPECT_TRUE(fs::exists(out / "s" / c / "metrics.json")) << c;
  }
}

TEST_F(CheckCommand, CasesAndScenarioKeysApplyToEveryFile) {
  const fs::path a = write("a.ini", kScenario + claim("holds"));
  const fs::path b = write("b.ini", kScenario + "[case spare]\nobserver.k = 2\n");
  const fs::path json = dir_ / "check.json";
  const auto r = sliderlab("check '" + a.string() + "' '" + b.string() +
                           "' --cases on -q --scenario.duration=2 --json '" + json.string() + "'");
  ASSERT_EQ(r.exit_code, 0) << r.err;
  const nlohmann::json doc = nlohmann::json::parse(testing::slurp(json));
  ASSERT_EQ(doc["scenarios"].size(), 2u);
  for (const auto& s : doc["scenarios"]) {
    ASSERT_EQ(s["cases"].size(), 1u);
    EXPECT_EQ(s["cases"][0]["name"], "on");
  }
  EXPECT_EQ(doc["claims"], 0);  // `better` names `off`, left out
  EXPECT_EQ(doc["scenarios"][0]["skipped_claims"], 1);
  // the key reached the run: 2 s of the same case, measured by compare on its own
  const auto one = sliderlab("compare '" + a.string() + "' --cases on -q --no-plot --out '" +
                             (dir_ / "c").string() + "' --scenario.duration=2");
  ASSERT_EQ(one.exit_code, 0) << one.err;
  const nlohmann::json metrics = nlohmann::json::parse(testing::slurp(dir_ / "c/on/metrics.json"));
  EXPECT_EQ(doc["scenarios"][0]["cases"][0]["metrics"]["iae"], metrics["iae"]);
}

TEST_F(CheckCommand, AnUnknownCaseIsOneLineNamingTheFileAndTheCase) {
  const fs::path a = write("a.ini", kScenario);
  const fs::path b = write("b.ini", "[scenario]\nname = other\nrig = " + SLIDERLAB_SOURCE_DIR +
                                        "/models/thesis_rig.ini\nduration = 1\n"
                                        "[case lone]\nobserver.enabled = true\n");
  const fs::path out = dir_ / "o";
  const auto r = sliderlab("check '" + a.string() + "' '" + b.string() + "' --cases on --out '" +
                           out.string() + "'");
  EXPECT_EQ(r.exit_code, 2);
  EXPECT_EQ(r.err,
            "sliderlab check: " + b.string() + ": --cases: unknown case 'on' (cases: lone)\n");
  EXPECT_FALSE(fs::exists(out));
}

// docs/thesis.md's table between its markers is `sliderlab check scenarios/thesis --markdown`
TEST_F(CheckCommand, TheReadmeTableIsTheGeneratedOne) {
  const std::string readme = testing::slurp(SLIDERLAB_SOURCE_DIR + "/docs/thesis.md");
  const std::string begin = "<!-- check-table:begin -->\n", end = "<!-- check-table:end -->";
  const size_t from = readme.find(begin), to = readme.find(end);
  ASSERT_NE(from, std::string::npos);
  ASSERT_NE(to, std::string::npos);
  const auto r = sliderlab("check scenarios/thesis --markdown");
  ASSERT_EQ(r.exit_code, 0) << r.err;
  EXPECT_EQ(readme.substr(from + begin.size(), to - from - begin.size()), r.out)
      << "regenerate with: build/sliderlab check scenarios/thesis --markdown";
}

}  // namespace
}  // namespace sliderlab
