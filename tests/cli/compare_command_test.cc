// `sliderlab compare` over a scenario's own [case NAME] sections: every case in file
// order by default, --cases picking among them, an unknown name listing those on offer.
#include <gtest/gtest.h>

#include "cli/cli_support.h"

namespace sliderlab {
namespace {

namespace fs = std::filesystem;
using Compare = testing::CommandTest;

// two cases that differ only in the observer, the uncompensated one listed second
const std::string kScenario =
    "[scenario]\n"
    "rig = " +
    SLIDERLAB_SOURCE_DIR +
    "/models/thesis_rig.ini\n"
    "duration = 2\n"
    "[case soft]\n"
    "meaning = a gentle observer\n"
    "observer.k = 1\n"
    "[case off]\n"
    "observer.enabled = false\n";

// the case column of comparison.csv, top to bottom
std::vector<std::string> case_rows(const fs::path& csv) {
  std::istringstream lines(testing::slurp(csv));
  std::string line;
  std::getline(lines, line);  // header
  std::vector<std::string> names;
  while (std::getline(lines, line)) names.push_back(line.substr(0, line.find(',')));
  return names;
}

TEST_F(Compare, RunsTheFilesCasesInFileOrder) {
  const fs::path file = write("two.ini", kScenario);
  const fs::path out = dir_ / "cmp";
  const auto r =
      sliderlab("compare '" + file.string() + "' -q --no-plot --out '" + out.string() + "'");
  ASSERT_EQ(r.exit_code, 0) << r.err;
  EXPECT_EQ(case_rows(out / "comparison.csv"), (std::vector<std::string>{"soft", "off"}));
  EXPECT_FALSE(fs::exists(out / "compensated"));  // the built-ins are not run
  // each case ran its own keys: the observer's estimate is zero only with it off
  EXPECT_NE(testing::slurp(out / "soft/scenario.ini").find("k = 1\n"), std::string::npos);
  EXPECT_NE(testing::slurp(out / "off/scenario.ini").find("enabled = false\n"), std::string::npos);
}

TEST_F(Compare, CasesPicksAmongTheFilesCasesAndNamesThemWhenUnknown) {
  const fs::path file = write("two.ini", kScenario);
  const fs::path out = dir_ / "cmp";
  const auto picked = sliderlab("compare '" + file.string() + "' -q --no-plot --cases off --out '" +
                                out.string() + "'");
  ASSERT_EQ(picked.exit_code, 0) << picked.err;
  EXPECT_EQ(case_rows(out / "comparison.csv"), (std::vector<std::string>{"off"}));
  const auto unknown =
      sliderlab("compare '" + file.string() + "' -q --no-plot --cases compensated --out '" +
                (dir_ / "x").string() + "'");
  EXPECT_EQ(unknown.exit_code, 2);
  EXPECT_EQ(unknown.err,
            "sliderlab compare: command line: --cases: unknown case 'compensated' (soft, off)\n");
  EXPECT_FALSE(fs::exists(dir_ / "x"));
}

TEST_F(Compare, ACaseKeyTheCommandLineSetsOtherwiseIsAnError) {
  const fs::path file = write("two.ini", kScenario);
  const auto r =
      sliderlab("compare '" + file.string() + "' -q --no-plot --observer.enabled=true --out '" +
                (dir_ / "x").string() + "'");
  EXPECT_EQ(r.exit_code, 2);
  EXPECT_EQ(r.err, "sliderlab compare: command line: observer.enabled: " + file.string() +
                       ": case 'off' sets it to false; drop the key or pick cases with --cases\n");
}

}  // namespace
}  // namespace sliderlab
