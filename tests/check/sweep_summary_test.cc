// A swept metric reduced to the scalars a claim reads, against values worked out by hand
// on small grids: a rising line, a line that turns twice, a 2 x 3 grid read along both of
// its axes, and points without a value.
#include "check/sweep_summary.h"

#include <gtest/gtest.h>

#include <cmath>

namespace sliderlab {
namespace {

TEST(SweepSummary, OneRisingLineIsIncreasingAndMonotone) {
  const auto s = check::sweep_stats({4}, {1, 2, 2, 5});
  EXPECT_EQ(s.at("min"), 1);
  EXPECT_EQ(s.at("max"), 5);
  EXPECT_DOUBLE_EQ(s.at("mean"), 2.5);
  EXPECT_EQ(s.at("count"), 4);
  EXPECT_EQ(s.at("increasing"), 1);  // the tie neither rises nor falls
  EXPECT_EQ(s.at("decreasing"), 0);
  EXPECT_EQ(s.at("reversals"), 0);
  EXPECT_EQ(s.at("monotone"), 1);
}

TEST(SweepSummary, ALineThatFallsRisesAndFallsTurnsTwice) {
  const auto s = check::sweep_stats({5}, {9, 4, 4, 7, 3});
  EXPECT_EQ(s.at("reversals"), 2);  // down, (tie), up, down
  EXPECT_EQ(s.at("monotone"), 0);
  EXPECT_EQ(s.at("increasing"), 0);
  EXPECT_EQ(s.at("decreasing"), 0);
}

TEST(SweepSummary, AGridIsReadAlongEveryLineOfBothAxes) {
  // first axis slowest: rows a = 0, 1; columns b = 0, 1, 2
  //   a = 0: 1 3 2   (turns once along b)
  //   a = 1: 4 5 6   (rises along b)
  // along a: 1→4, 3→5, 2→6 all rise
  const auto s = check::sweep_stats({2, 3}, {1, 3, 2, 4, 5, 6});
  EXPECT_EQ(s.at("reversals"), 1);
  EXPECT_EQ(s.at("increasing"), 0);  // 3 → 2 falls
  EXPECT_EQ(s.at("monotone"), 0);
  // the same numbers with the turn removed: every line of both axes rises
  const auto r = check::sweep_stats({2, 3}, {1, 2, 3, 4, 5, 6});
  EXPECT_EQ(r.at("reversals"), 0);
  EXPECT_EQ(r.at("increasing"), 1);
  // each line monotone in its own direction: monotone, neither increasing nor decreasing
  const auto m = check::sweep_stats({2, 2}, {1, 2, 4, 3});
  EXPECT_EQ(m.at("monotone"), 1);
  EXPECT_EQ(m.at("increasing"), 0);
  EXPECT_EQ(m.at("decreasing"), 0);
}

TEST(SweepSummary, AMissingValueIsLeftOutOfTheAveragesAndRanksAboveEveryValue) {
  // a settling time that never comes: 10.3 s, never, 6.0 s falls, rises, falls
  const auto s = check::sweep_stats({3}, {10.3, NAN, 6.0});
  EXPECT_EQ(s.at("min"), 6.0);
  EXPECT_EQ(s.at("max"), 10.3);
  EXPECT_DOUBLE_EQ(s.at("mean"), 8.15);
  EXPECT_EQ(s.at("count"), 2);
  EXPECT_EQ(s.at("reversals"), 1);
  // never settling at the end of a line only rises
  EXPECT_EQ(check::sweep_stats({3}, {8, 6, NAN}).at("reversals"), 1);
  EXPECT_EQ(check::sweep_stats({3}, {6, NAN, NAN}).at("reversals"), 0);
  const auto none = check::sweep_stats({2}, {NAN, NAN});
  EXPECT_EQ(none.at("count"), 0);
  EXPECT_TRUE(std::isnan(none.at("min")));
  EXPECT_EQ(none.at("monotone"), 1);
}

TEST(SweepSummary, EveryStatisticIsNamedAndAWrongCountRefused) {
  const auto s = check::sweep_stats({1}, {2});
  EXPECT_EQ(s.size(), check::sweep_stat_names().size());
  for (const std::string& name : check::sweep_stat_names()) EXPECT_EQ(s.count(name), 1u) << name;
  EXPECT_THROW(check::sweep_stats({2, 2}, {1, 2, 3}), std::invalid_argument);
  EXPECT_THROW(check::sweep_stats({}, {}), std::invalid_argument);
}

}  // namespace
}  // namespace sliderlab
