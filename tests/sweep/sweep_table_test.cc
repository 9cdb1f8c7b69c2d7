// A point's row carries every metric as a round-trip decimal, empty where there is no
// value, under a header of the same width; cells read back as written; Markdown lines.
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
  const std::vector<std::string> columns = split_cells(header.substr(0, header.size() - 1));
  const std::vector<std::string> cells = split_cells(row.substr(0, row.size() - 1));
  ASSERT_EQ(cells.size(), columns.size());
  const auto cell = [&](const std::string& name) {
    return cells[std::find(columns.begin(), columns.end(), name) - columns.begin()];
  };
  EXPECT_EQ(cell("settled"), "true");
  EXPECT_EQ(cell("diverged"), "false");
  EXPECT_EQ(std::strtod(cell("ise").c_str(), nullptr), 1.0 / 3);
}

TEST(SweepTable, AMetricWithoutAValueIsAnEmptyCell) {
  report::Metrics m = example();
  m.settling_time_2pct.reset();
  m.settled.reset();
  const std::vector<std::string> cells = split_cells(row_line(0, {"1"}, m));
  // point, k, then iae, ise, settling_time_2pct ... settled is the 9th metric
  EXPECT_EQ(cells[2 + 2], "");
  EXPECT_EQ(cells[2 + 8], "");
  EXPECT_EQ(metric_columns()[8], "settled");
  EXPECT_EQ(cells[2 + 13], "");
  EXPECT_EQ(metric_columns()[13], "tail_error_frequency_hz");
}

TEST(SweepTable, MarkdownShowsKeysAsWrittenAndMetricsAtFourDigits) {
  const std::string header = header_line({"k"});
  const std::vector<std::string> columns = split_cells(header.substr(0, header.size() - 1));
  const std::string row = row_line(3, {"0.123456789"}, example());
  EXPECT_EQ(label_columns(columns), 2u);
  const std::string md = markdown_head("4_1_step", columns) +
                         markdown_row(columns, split_cells(row.substr(0, row.size() - 1)));
  EXPECT_EQ(md.rfind("# 4_1_step\n\n| point | k | iae |", 0), 0u) << md;
  EXPECT_NE(md.find("| 3 | 0.123456789 | 0.1 | 0.3333 | 8.077 |"), std::string::npos) << md;
}

}  // namespace
}  // namespace sliderlab::sweep
