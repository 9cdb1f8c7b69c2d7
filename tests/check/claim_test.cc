// Claim expressions over CASE.METRIC names: their verdicts and margins against values
// computed by hand, and every unknown name refused by name.
#include "check/claim.h"

#include <gtest/gtest.h>

#include <cmath>

namespace sliderlab {
namespace {

using Cases = std::map<std::string, std::map<std::string, double>>;

// two cases with the metrics a claim reads, the rest of the set at zero
Cases two_cases() {
  std::map<std::string, double> base;
  for (const std::string& m : check::claim_metrics()) base[m] = 0;
  Cases cases = {{"uncompensated", base}, {"compensated", base}};
  cases["uncompensated"]["iae"] = 18.0;
  cases["uncompensated"]["steady_state_error"] = 0.9;
  cases["compensated"]["iae"] = 5.0;
  cases["compensated"]["steady_state_error"] = 0.004;
  cases["compensated"]["settling_time_2pct"] = NAN;  // never settled
  cases["compensated"]["diverged"] = 1;
  return cases;
}

TEST(Claim, AComparisonHoldsOrFailsWithItsMarginBMinusAOrAMinusB) {
  const Cases cases = two_cases();
  // 5 <= 0.5 * 18 = 9: holds by 4
  check::ClaimValue v = check::evaluate_claim("compensated.iae <= 0.5 * uncompensated.iae", cases);
  EXPECT_TRUE(v.holds);
  ASSERT_TRUE(v.margin);
  EXPECT_DOUBLE_EQ(*v.margin, 4.0);
  // 5 < 0.2 * 18 = 3.6: fails by 1.4
  v = check::evaluate_claim("compensated.iae < 0.2*uncompensated.iae", cases);
  EXPECT_FALSE(v.holds);
  EXPECT_NEAR(*v.margin, -1.4, 1e-12);
  // a > b: a - b; 0.9 > 0.1 holds by 0.8
  v = check::evaluate_claim("uncompensated.steady_state_error > 0.1", cases);
  EXPECT_TRUE(v.holds);
  EXPECT_NEAR(*v.margin, 0.8, 1e-12);
  // parentheses hold no top-level operator: (a) >= (b) still has a margin
  v = check::evaluate_claim("(uncompensated.iae) >= (3 * compensated.iae)", cases);
  EXPECT_TRUE(v.holds);
  EXPECT_DOUBLE_EQ(*v.margin, 3.0);
}

TEST(Claim, FlagsAndConjunctionsHaveNoMargin) {
  const Cases cases = two_cases();
  check::ClaimValue v = check::evaluate_claim("compensated.diverged", cases);
  EXPECT_TRUE(v.holds);
  EXPECT_FALSE(v.margin);
  v = check::evaluate_claim("!compensated.diverged", cases);
  EXPECT_FALSE(v.holds);
  v = check::evaluate_claim("compensated.iae < 6 && uncompensated.iae > 17", cases);
  EXPECT_TRUE(v.holds);
  EXPECT_FALSE(v.margin);
  // a chain of comparisons has no single margin either
  v = check::evaluate_claim("0 < compensated.iae < 7", cases);
  EXPECT_FALSE(v.margin);
  // a function's commas are inside its parentheses: min(5, 2) < 3 holds by 1
  v = check::evaluate_claim("min(compensated.iae, 2) < 3", cases);
  EXPECT_TRUE(v.holds);
  EXPECT_DOUBLE_EQ(*v.margin, 1.0);
}

TEST(Claim, AMetricWithoutAValueMakesAComparisonFailWithoutAMargin) {
  const check::ClaimValue v =
      check::evaluate_claim("compensated.settling_time_2pct < 20", two_cases());
  EXPECT_FALSE(v.holds);
  EXPECT_FALSE(v.margin);
}

TEST(Claim, NamesAreListedInFirstUseOrderAndUnknownOnesNamed) {
  EXPECT_EQ(check::claim_names("b.iae < 0.5 * a.iae + b.iae"),
            (std::vector<std::string>{"b.iae", "a.iae"}));
  const std::vector<std::string> cases = {"a", "b"};
  EXPECT_EQ(check::unknown_name({"a.iae", "c.iae"}, cases),
            "unknown case 'c' in 'c.iae' (cases: a, b)");
  EXPECT_EQ(check::unknown_name({"a.iea"}, cases), "unknown metric 'iea' in 'a.iea'");
  EXPECT_EQ(check::unknown_name({"iae"}, cases), "'iae' is not CASE.METRIC");
  EXPECT_FALSE(check::unknown_name({"a.iae", "b.diverged"}, cases));
  EXPECT_THROW(check::evaluate_claim("nobody.iae < 1", two_cases()), std::invalid_argument);
  EXPECT_THROW(check::claim_names("a.iae <"), std::invalid_argument);
}

TEST(Claim, MetricValuesAreTheRunsOwnNumbersAndFlags) {
  report::Metrics m;
  m.iae = 1.25;
  m.settling_time_2pct = 4.5;
  m.diverged = true;
  m.settled = false;
  const std::map<std::string, double> values = check::metric_values(m);
  EXPECT_EQ(values.size(), check::claim_metrics().size());
  EXPECT_EQ(values.at("iae"), 1.25);
  EXPECT_EQ(values.at("settling_time_2pct"), 4.5);
  EXPECT_EQ(values.at("diverged"), 1.0);
  EXPECT_EQ(values.at("settled"), 0.0);
  EXPECT_TRUE(std::isnan(values.at("overshoot_pct")));  // no value: NaN
  EXPECT_EQ(check::metric_value(m, "iae"), 1.25);
}

TEST(Claim, ImportAndSweepNamesAreCheckedAgainstTheScope) {
  check::ClaimScope scope;
  scope.cases = {"a"};
  scope.imports["step"] = {"plain", "compensated"};
  scope.sweeps = {"k_mu"};
  EXPECT_FALSE(check::unknown_name({"a.iae", "step.plain.iae", "k_mu.iae.max"}, scope));
  EXPECT_EQ(check::unknown_name({"step.plan.iae"}, scope),
            "unknown case 'plan' of import 'step' in 'step.plan.iae' (cases: plain, compensated)");
  EXPECT_EQ(check::unknown_name({"step.plain.iea"}, scope),
            "unknown metric 'iea' in 'step.plain.iea'");
  EXPECT_EQ(check::unknown_name({"k_mu.iea.max"}, scope), "unknown metric 'iea' in 'k_mu.iea.max'");
  EXPECT_EQ(check::unknown_name({"step.iae"}, scope), "'step.iae' is not IMPORT.CASE.METRIC");
  EXPECT_EQ(check::unknown_name({"k_mu.iae"}, scope), "'k_mu.iae' is not SWEEP.METRIC.STAT");
  EXPECT_EQ(check::unknown_name({"z.plain.iae"}, scope),
            "unknown import or sweep 'z' in 'z.plain.iae'");
  EXPECT_EQ(check::unknown_name({"a.b.iae"}, scope), "unknown import or sweep 'a' in 'a.b.iae'");
  // the values are read by full name; one without a value is refused
  const std::map<std::string, double> values = {{"step.plain.iae", 3}, {"k_mu.iae.max", 5}};
  const check::ClaimValue v = check::evaluate_claim("k_mu.iae.max > step.plain.iae", values);
  EXPECT_TRUE(v.holds);
  EXPECT_DOUBLE_EQ(*v.margin, 2.0);
  EXPECT_THROW(check::evaluate_claim("k_mu.iae.min > 1", values), std::invalid_argument);
}

}  // namespace
}  // namespace sliderlab
