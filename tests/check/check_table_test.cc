// The views of a check: margins at three significant digits, the terminal table's counts,
// the README's Markdown with its cells kept whole, and the JSON's counts.
#include "check/check_table.h"

#include <gtest/gtest.h>

#include <nlohmann/json.hpp>

namespace sliderlab {
namespace {

check::ScenarioCheck two_claims() {
  check::ScenarioCheck s;
  s.path = "scenarios/thesis/x.ini";
  s.name = "x";
  s.claims.push_back({"halves", "4.1, Fig. 4.1", "the observer halves IAE", "a.iae <= 0.5 * b.iae",
                      "", true, true, 3.8149});
  s.claims.push_back({"either", "4.5", "one or the other", "a.settled || b.settled",
                      "neither settles", true, false, std::nullopt});
  return s;
}

TEST(CheckTable, MarginsAreSignedAtThreeSignificantDigits) {
  EXPECT_EQ(check::margin_text(3.8149), "+3.81");
  EXPECT_EQ(check::margin_text(-0.012345), "-0.0123");
  EXPECT_EQ(check::margin_text(std::nullopt), "-");
}

TEST(CheckTable, TheTableMarksAClaimNotAsExpectedAndCountsTheRest) {
  const std::string table = check::claims_table({two_claims()});
  EXPECT_NE(table.find("x/halves  4.1, Fig. 4.1  holds     holds          +3.81\n"),
            std::string::npos)
      << table;
  EXPECT_NE(table.find("x/either  4.5            holds     does not hold  -       UNEXPECTED\n"),
            std::string::npos)
      << table;
  EXPECT_NE(table.find("1 of 2 claims as expected\n"), std::string::npos);
}

TEST(CheckTable, MarkdownKeepsAnOrInsideItsCell) {
  const std::string md = check::claims_markdown({two_claims()});
  EXPECT_NE(md.find("| 4.5 | `sliderlab check scenarios/thesis/x.ini` | one or the other "
                    "(`a.settled \\|\\| b.settled`) | does not hold (UNEXPECTED) |\n"),
            std::string::npos)
      << md;
  EXPECT_NE(md.find("| holds, margin +3.81 |\n"), std::string::npos) << md;
}

TEST(CheckTable, JsonCountsTheClaimsAndKeepsAMissingMarginNull) {
  const nlohmann::json doc = nlohmann::json::parse(check::claims_json({two_claims()}));
  EXPECT_EQ(doc["claims"], 2);
  EXPECT_EQ(doc["as_expected"], 1);
  EXPECT_TRUE(doc["scenarios"][0]["claims"][1]["margin"].is_null());
  EXPECT_EQ(doc["scenarios"][0]["claims"][0]["margin"], 3.8149);
}

}  // namespace
}  // namespace sliderlab
