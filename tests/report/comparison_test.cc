// The comparison tables carry the tail, effort and stall columns of metrics.h.
#include "report/comparison.h"

#include <gtest/gtest.h>

#include <algorithm>
#include <sstream>
#include <string>
#include <vector>

namespace sliderlab::report {
namespace {

std::vector<std::string> lines(const std::string& text) {
  std::vector<std::string> out;
  std::istringstream in(text);
  for (std::string line; std::getline(in, line);) out.push_back(line);
  return out;
}

std::vector<std::string> fields(const std::string& line) {
  std::vector<std::string> out;
  std::istringstream in(line);
  for (std::string cell; std::getline(in, cell, ',');) out.push_back(cell);
  if (!line.empty() && line.back() == ',') out.emplace_back();
  return out;
}

CaseMetrics stalled_case() {
  Metrics m;
  m.settled = false;
  m.tail_error_pp = 0.25;
  m.tail_error_frequency_hz = 26.5;
  m.tail_u_pp = 2.5;
  m.tail_f_hat_pp = 12.0;
  m.u_rms = 1.5;
  m.u_peak = 3.0;
  m.u_total_variation = 40.0;
  m.stalled = true;
  return {{"compensated"}, m};
}

TEST(Comparison, CsvHasTheNewColumnsAndEveryRowItsCells) {
  const std::vector<std::string> csv = lines(comparison_csv({"case"}, {stalled_case()}));
  ASSERT_EQ(csv.size(), 2u);
  const std::vector<std::string> header = fields(csv[0]);
  const std::vector<std::string> row = fields(csv[1]);
  ASSERT_EQ(header.size(), row.size());
  const auto cell = [&](const std::string& column) {
    const auto it = std::find(header.begin(), header.end(), column);
    return it == header.end() ? std::string("<missing>") : row[size_t(it - header.begin())];
  };
  EXPECT_EQ(cell("iae"), "0");  // the old columns stay
  EXPECT_EQ(cell("settled"), "false");
  EXPECT_EQ(cell("tail_error_pp"), "0.25");
  EXPECT_EQ(cell("tail_error_frequency_hz"), "26.5");
  EXPECT_EQ(cell("tail_u_pp"), "2.5");
  EXPECT_EQ(cell("tail_f_hat_pp"), "12");
  EXPECT_EQ(cell("u_rms"), "1.5");
  EXPECT_EQ(cell("u_peak"), "3");
  EXPECT_EQ(cell("u_total_variation"), "40");
  EXPECT_EQ(cell("stalled"), "true");
}

TEST(Comparison, MarkdownRowsHaveAsManyCellsAsTheHeader) {
  const std::vector<std::string> md =
      lines(comparison_markdown("t", {"case"}, {stalled_case(), stalled_case()}));
  ASSERT_EQ(md.size(), 6u);  // title, blank, header, rule, two rows
  const auto bars = [](const std::string& s) { return std::count(s.begin(), s.end(), '|'); };
  for (size_t i = 3; i < md.size(); ++i) EXPECT_EQ(bars(md[i]), bars(md[2])) << md[i];
  EXPECT_NE(md[2].find("stalled"), std::string::npos);
  EXPECT_NE(md[4].find("| 26.5 |"), std::string::npos) << md[4];
  EXPECT_NE(md[4].find("| yes |"), std::string::npos) << md[4];
}

}  // namespace
}  // namespace sliderlab::report
