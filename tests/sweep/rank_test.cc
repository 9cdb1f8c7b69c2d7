// Ranking: lowest first, ties in point order, diverged points and empty values left out,
// only the best kept, and only the number metrics accepted.
#include "sweep/rank.h"

#include <gtest/gtest.h>

#include "sweep/sweep_error.h"
#include "sweep/sweep_table.h"

namespace sliderlab::sweep {
namespace {

// the ranking of five rows: point p at k = 10 p
std::string ranked(const std::string& metric, size_t top) {
  const std::string header = header_line({"k"});
  Ranking ranking(split_cells(header.substr(0, header.size() - 1)), metric, top);
  const double iae[] = {3.5, 1.25, 2, 1.25, 0.5};
  for (size_t p = 0; p < 5; ++p) {
    report::Metrics m;
    m.iae = iae[p];
    m.diverged = p == 4;  // the lowest IAE, but diverged
    if (p != 2) m.settling_time_2pct = 10.0 - double(p);
    const std::string row = row_line(p, {std::to_string(p * 10)}, m);
    ranking.add(split_cells(row.substr(0, row.size() - 1)));
  }
  return ranking.text();
}

TEST(Rank, LowestFirstTiesInPointOrderDivergedLeftOut) {
  const std::string text = ranked("iae", 3);
  EXPECT_EQ(text,
            "best 3 of 5 points by iae (lowest first; 1 diverged or without a value left out):\n"
            "  1. point 1: k=10  iae = 1.25\n"
            "  2. point 3: k=30  iae = 1.25\n"
            "  3. point 2: k=20  iae = 2\n");
}

TEST(Rank, APointWithoutTheMetricIsLeftOut) {
  const std::string text = ranked("settling_time_2pct", 10);
  EXPECT_EQ(text.rfind("best 3 of 5 points", 0), 0u) << text;
  EXPECT_NE(text.find("1. point 3: k=30  settling_time_2pct = 7"), std::string::npos) << text;
  EXPECT_EQ(text.find("point 2:"), std::string::npos) << text;
}

TEST(Rank, OnlyNumberMetricsRank) {
  EXPECT_NO_THROW(check_rank_metric("u_rms"));
  for (const std::string name : {"diverged", "settled", "point", "k", "IAE", ""})
    EXPECT_THROW(check_rank_metric(name), SweepInputError) << name;
}

}  // namespace
}  // namespace sliderlab::sweep
