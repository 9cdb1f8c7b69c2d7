// Grids against values worked out by hand: lists as written, linear and log ranges with
// their ends exact, the product's order (first axis slowest), zip, and the point limit.
#include "sweep/grid.h"

#include <gtest/gtest.h>

#include "sweep/sweep_error.h"

namespace sliderlab::sweep {
namespace {

using Values = std::vector<std::string>;

TEST(Grid, ListKeepsTheValuesAsWritten) {
  const Axis axis = parse_axis("friction.model=thesis,coulomb,1e-3");
  EXPECT_EQ(axis.key, "friction.model");
  EXPECT_EQ(axis.values, (Values{"thesis", "coulomb", "1e-3"}));
}

TEST(Grid, LinearRangeIsEvenlySpacedWithBothEnds) {
  // 1 + 19 i / 4: 1, 5.75, 10.5, 15.25, 20
  EXPECT_EQ(parse_axis("observer.k=1:20:5").values, (Values{"1", "5.75", "10.5", "15.25", "20"}));
  // 0.1 steps read as written, not as 0.30000000000000004
  EXPECT_EQ(parse_axis("a.b=0:0.5:6").values, (Values{"0", "0.1", "0.2", "0.3", "0.4", "0.5"}));
  // descending and one value
  EXPECT_EQ(parse_axis("a.b=2:-2:3").values, (Values{"2", "0", "-2"}));
  EXPECT_EQ(parse_axis("a.b=3:3:1").values, (Values{"3"}));
}

TEST(Grid, LogRangeIsEvenlySpacedInLog10) {
  EXPECT_EQ(parse_axis("a.b=log:1:1000:4").values, (Values{"1", "10", "100", "1000"}));
  // 10^(-2 + i/2): 0.01, 0.0316227766017, 0.1 at 12 digits
  EXPECT_EQ(parse_axis("a.b=log:0.01:0.1:3").values, (Values{"0.01", "0.0316227766017", "0.1"}));
}

TEST(Grid, MalformedWordsAreRefusedNamingTheWord) {
  for (const std::string word :
       {"observer.k", "=1,2", "observer.k=", "observer.k=1,,2", "a.b=1:2", "a.b=1:2:x", "a.b=1:2:0",
        "a.b=1:2:2.5", "a.b=1:2:1", "a.b=log:0:1:3", "a.b=log:-1:1:3", "a.b=lin:1:2:3",
        "a.b=1:nan:3"}) {
    try {
      parse_axis(word);
      ADD_FAILURE() << word << " was accepted";
    } catch (const SweepInputError& e) {
      EXPECT_NE(std::string(e.what()).find("--grid: '" + word + "'"), std::string::npos)
          << e.what();
    }
  }
}

TEST(Grid, ProductRunsTheLastAxisFastest) {
  const Grid grid({parse_axis("a.x=1,2"), parse_axis("a.y=10,20,30")}, false);
  ASSERT_EQ(grid.size(), 6u);
  EXPECT_EQ(grid.keys(), (Values{"a.x", "a.y"}));
  EXPECT_EQ(grid.point(0), (Values{"1", "10"}));
  EXPECT_EQ(grid.point(2), (Values{"1", "30"}));
  EXPECT_EQ(grid.point(3), (Values{"2", "10"}));
  EXPECT_EQ(grid.point(5), (Values{"2", "30"}));
}

TEST(Grid, ZipPairsTheIthValuesAndNeedsEqualLengths) {
  const Grid grid({parse_axis("a.x=1:3:3"), parse_axis("a.y=log:1:100:3")}, true);
  ASSERT_EQ(grid.size(), 3u);
  EXPECT_EQ(grid.point(1), (Values{"2", "10"}));
  EXPECT_EQ(grid.point(2), (Values{"3", "100"}));
  EXPECT_THROW(Grid({parse_axis("a.x=1,2"), parse_axis("a.y=1,2,3")}, true), SweepInputError);
}

TEST(Grid, AKeyTwiceOrNoAxisIsRefused) {
  EXPECT_THROW(Grid({parse_axis("a.x=1"), parse_axis("a.x=2")}, false), SweepInputError);
  EXPECT_THROW(Grid({}, false), SweepInputError);
}

TEST(Grid, PointLimitNeedsForce) {
  // 400 x 300 = 120000 points, over 10^5
  const Grid grid({parse_axis("a.x=1:400:400"), parse_axis("a.y=1:300:300")}, false);
  EXPECT_EQ(grid.size(), 120000u);
  EXPECT_THROW(grid.check_limit(kPointLimit, false), SweepInputError);
  EXPECT_NO_THROW(grid.check_limit(kPointLimit, true));
  EXPECT_NO_THROW(grid.check_limit(120000, false));
  // a product past size_t saturates rather than wrapping to a small number
  std::vector<Axis> huge(8, parse_axis("a.x=1:1000:1000"));
  for (size_t i = 0; i < huge.size(); ++i) huge[i].key = "a.k" + std::to_string(i);
  EXPECT_THROW(Grid(huge, false).check_limit(kPointLimit, false), SweepInputError);
  // a range over the limit is refused before its values are made
  EXPECT_THROW(parse_axis("a.x=0:1:100001"), SweepInputError);
  EXPECT_THROW(parse_axis("a.x=0:1:1000000000000", 1000), SweepInputError);
  EXPECT_EQ(parse_axis("a.x=0:1:100001", 200000).values.size(), 100001u);
}

}  // namespace
}  // namespace sliderlab::sweep
