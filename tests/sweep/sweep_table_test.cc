// A point's row carries every metric as a round-trip decimal, empty where there is no
// value, under a header of the same width; the table reads back cell for cell.
#include "sweep/sweep_table.h"

#include <gtest/gtest.h>

#include <algorithm>
#include <cstdlib>

namespace sliderlab::sweep {
namespace {

report::Metrics example() {
  report::Metrics m;
  m.iae = 0.1;
  m.ise = 1.0 / 3;
  m.settling_time_2pct = 8.077;
  m.overshoot_pct = 0;
  m.settled = true;
  m.diverged = false;
  m.u_peak = 15;
  return m;
}

TEST(SweepTable, RowMatchesTheHeaderCellForCell) {
  const std::string header = header_line({"observer.k", "observer.mu"});
  EXPECT_EQ(header.rfind("point,observer.k,observer.mu,iae,ise,settling_time_2pct,", 0), 0u);
  EXPECT_EQ(header.substr(header.size() - 17), "stalled,diverged\n");
  const std::string row = row_line(12, {"5", "1.2"}, example());
  EXPECT_EQ(std::count(row.begin(), row.end(), ','), std::count(header.begin(), header.end(), ','));
  EXPECT_EQ(row.rfind("12,5,1.2,0.1,0.3333333333333333,8.077,0,", 0), 0u) << row;
  const Table table = parse_table(header + row);
  ASSERT_EQ(table.rows.size(), 1u);
  EXPECT_EQ(table.rows[0][table.column("settled")], "true");
  EXPECT_EQ(table.rows[0][table.column("diverged")], "false");
  EXPECT_EQ(std::strtod(table.rows[0][table.column("ise")].c_str(), nullptr), 1.0 / 3);
}

TEST(SweepTable, AMetricWithoutAValueIsAnEmptyCell) {
  report::Metrics m = example();
  m.settling_time_2pct.reset();
  m.settled.reset();
  const Table table = parse_table(header_line({"k"}) + row_line(0, {"1"}, m));
  EXPECT_EQ(table.rows[0][table.column("settling_time_2pct")], "");
  EXPECT_EQ(table.rows[0][table.column("settled")], "");
  EXPECT_EQ(table.rows[0][table.column("tail_error_frequency_hz")], "");
}

TEST(SweepTable, MarkdownShowsKeysAsWrittenAndMetricsAtFourDigits) {
  const Table table = parse_table(header_line({"k"}) + row_line(3, {"0.123456789"}, example()));
  const std::string md = markdown_table("4_1_step", table);
  EXPECT_EQ(md.rfind("# 4_1_step\n\n| point | k | iae |", 0), 0u) << md;
  EXPECT_NE(md.find("| 3 | 0.123456789 | 0.1 | 0.3333 | 8.077 |"), std::string::npos) << md;
}

}  // namespace
}  // namespace sliderlab::sweep
