// The metric table writes every output: metrics.json holds each field of Metrics at its
// own value, the CSV columns read back to the same bits, and the names, units and table
// headings follow the rules the outputs rely on.
#include "report/metric_table.h"

#include <gtest/gtest.h>

#include <cmath>
#include <cstdlib>
#include <nlohmann/json.hpp>
#include <set>
#include <string>
#include <vector>

#include "report/comparison.h"

namespace sliderlab::report {
namespace {

// a run whose every number differs from every other, so a field written under another
// metric's name shows
Metrics distinct_metrics() {
  Metrics m;
  m.tracked = sim::TrackedSignal::velocity;
  m.iae = 1.25;
  m.ise = 2.5;
  m.settling_time_2pct = 3.125;
  m.overshoot_pct = 4.0625;
  m.steady_state_error = 0.1;
  m.max_tail_error = 0.2;
  m.steady_state_error_delayed = 0.3;
  m.final_error = -0.4;
  m.duration = 20;
  m.settled = true;
  m.tail_error_pp = 0.5;
  m.tail_velocity_pp = 0.6;
  m.tail_u_pp = 0.7;
  m.tail_f_hat_pp = 0.8;
  m.tail_error_frequency_hz = 0.9;
  m.u_rms = 1.1;
  m.u_peak = 1.2;
  m.u_total_variation = 1.3;
  m.peak_velocity = 1.4;
  m.peak_friction_estimate = 1.5;
  m.breakaway_force = 6;
  m.peak_applied_force = 7;
  m.stalled = false;
  m.diverged = false;
  return m;
}

TEST(MetricTable, NamesAreUniqueAndTheColumnsEndWithDiverged) {
  std::set<std::string> seen;
  for (const MetricSpec& spec : metric_table()) {
    EXPECT_TRUE(seen.insert(spec.name).second) << spec.name;
    EXPECT_TRUE(spec.outputs & kJson) << spec.name << ": metrics.json holds every metric";
    EXPECT_EQ(find_metric(spec.name), &spec);
    // a table column or a summary verdict has a heading; text is for metrics.json and the
    // summary's verdict lines only, and only text has a verdict line
    EXPECT_EQ(std::string(spec.heading).empty(), !(spec.outputs & (kTable | kSummaryVerdict)))
        << spec.name;
    if (spec.kind == MetricKind::text) {
      EXPECT_EQ(spec.outputs & ~unsigned(kSummaryVerdict), unsigned(kJson)) << spec.name;
    } else {
      EXPECT_FALSE(spec.outputs & kSummaryVerdict) << spec.name;
    }
    if (spec.outputs & kReport) {
      EXPECT_TRUE(spec.outputs & kColumns) << spec.name;
    }
  }
  EXPECT_EQ(find_metric("no_such_metric"), nullptr);
  // sweep.csv's reader finds the labels' end at the first metric, and diverged is last
  const std::vector<std::string> columns = metric_names(kColumns);
  ASSERT_FALSE(columns.empty());
  EXPECT_EQ(columns.front(), "iae");
  EXPECT_EQ(columns.back(), "diverged");
}

TEST(MetricTable, JsonHoldsEveryFieldAtItsOwnValue) {
  const Metrics m = distinct_metrics();
  const auto j = nlohmann::ordered_json::parse(metrics_json(m));
  EXPECT_EQ(j["tracked"], "velocity");
  EXPECT_EQ(j["iae"], 1.25);
  EXPECT_EQ(j["ise"], 2.5);
  EXPECT_EQ(j["settling_time_2pct"], 3.125);
  EXPECT_EQ(j["overshoot_pct"], 4.0625);
  EXPECT_EQ(j["steady_state_error"], 0.1);
  EXPECT_EQ(j["max_tail_error"], 0.2);
  EXPECT_EQ(j["steady_state_error_delayed"], 0.3);
  EXPECT_EQ(j["final_error"], -0.4);
  EXPECT_EQ(j["duration"], 20.0);
  EXPECT_EQ(j["settled"], true);
  EXPECT_EQ(j["tail_error_pp"], 0.5);
  EXPECT_EQ(j["tail_velocity_pp"], 0.6);
  EXPECT_EQ(j["tail_u_pp"], 0.7);
  EXPECT_EQ(j["tail_f_hat_pp"], 0.8);
  EXPECT_EQ(j["tail_error_frequency_hz"], 0.9);
  EXPECT_EQ(j["u_rms"], 1.1);
  EXPECT_EQ(j["u_peak"], 1.2);
  EXPECT_EQ(j["u_total_variation"], 1.3);
  EXPECT_EQ(j["peak_velocity"], 1.4);
  EXPECT_EQ(j["peak_friction_estimate"], 1.5);
  EXPECT_EQ(j["breakaway_force"], 6.0);
  EXPECT_EQ(j["peak_applied_force"], 7.0);
  EXPECT_EQ(j["stalled"], false);
  EXPECT_EQ(j["diverged"], false);
  // text only when there is something to say
  EXPECT_FALSE(j.contains("divergence"));
  EXPECT_FALSE(j.contains("not_settled"));
  EXPECT_FALSE(j.contains("stall"));
  // every metric the table gives for JSON is there, in table order
  std::vector<std::string> keys;
  for (const auto& item : j.items()) keys.push_back(item.key());
  std::vector<std::string> expected;
  for (const MetricSpec& spec : metric_table())
    if (spec.kind != MetricKind::text || spec.value(m).index() != 0)
      expected.emplace_back(spec.name);
  EXPECT_EQ(keys, expected);
}

TEST(MetricTable, NoneIsNullInJsonEmptyInCsvAndNaNForClaims) {
  Metrics m = distinct_metrics();
  m.settling_time_2pct.reset();
  m.settled = false;
  m.not_settled = "ends outside the 2 % band";
  m.diverged = true;
  m.divergence = "p left its bounds at t = 3 s";
  const auto j = nlohmann::ordered_json::parse(metrics_json(m));
  EXPECT_TRUE(j["settling_time_2pct"].is_null());
  EXPECT_EQ(j["not_settled"], "ends outside the 2 % band");
  EXPECT_EQ(j["divergence"], "p left its bounds at t = 3 s");
  const MetricSpec& settling = *find_metric("settling_time_2pct");
  EXPECT_EQ(csv_cell(settling.value(m)), "");
  EXPECT_TRUE(std::isnan(claim_value(settling.value(m))));
  EXPECT_EQ(claim_value(find_metric("diverged")->value(m)), 1.0);
  EXPECT_EQ(claim_value(find_metric("stalled")->value(m)), 0.0);
  // a judged run that never settled says so in a table; an unjudged one has "-"
  EXPECT_EQ(table_cell(settling, m), "not settled");
  m.settled.reset();
  EXPECT_EQ(table_cell(settling, m), "-");
}

TEST(MetricTable, CsvColumnsReadBackToTheSameBits) {
  Metrics m = distinct_metrics();
  m.iae = 1.0 / 3.0;
  m.u_rms = 5e-324;
  const std::string csv = comparison_csv({"case"}, {{{"a"}, m}});
  const std::string row = csv.substr(csv.find('\n') + 1);
  std::vector<std::string> cells;
  size_t start = 0;
  for (size_t at; (at = row.find_first_of(",\n", start)) != std::string::npos; start = at + 1)
    cells.push_back(row.substr(start, at - start));
  const std::vector<std::string> columns = metric_names(kColumns);
  ASSERT_EQ(cells.size(), columns.size() + 1);
  for (size_t i = 0; i < columns.size(); ++i) {
    const MetricValue value = find_metric(columns[i])->value(m);
    if (const double* x = std::get_if<double>(&value)) {
      EXPECT_EQ(std::strtod(cells[i + 1].c_str(), nullptr), *x) << columns[i];
    }
  }
  EXPECT_EQ(cells[1], "0.3333333333333333");
}

TEST(MetricTable, UnitsFollowTheTrackedSignal) {
  EXPECT_EQ(metric_unit(*find_metric("iae"), sim::TrackedSignal::position), "m s");
  EXPECT_EQ(metric_unit(*find_metric("iae"), sim::TrackedSignal::velocity), "m/s s");
  EXPECT_EQ(metric_unit(*find_metric("ise"), sim::TrackedSignal::position), "m^2 s");
  EXPECT_EQ(metric_unit(*find_metric("ise"), sim::TrackedSignal::velocity), "(m/s)^2 s");
  EXPECT_EQ(metric_unit(*find_metric("steady_state_error"), sim::TrackedSignal::velocity), "m/s");
  EXPECT_EQ(metric_unit(*find_metric("u_rms"), sim::TrackedSignal::velocity), "N");
}

TEST(MetricTable, TheReferenceListsEveryMetric) {
  const std::string text = metric_reference_text();
  const std::string markdown = metric_reference_markdown();
  for (const MetricSpec& spec : metric_table()) {
    EXPECT_NE(text.find(std::string(spec.name) + " "), std::string::npos) << spec.name;
    EXPECT_NE(markdown.find("| `" + std::string(spec.name) + "` |"), std::string::npos)
        << spec.name;
  }
  // every row of the Markdown table has the header's five cells: no '|' left unescaped
  const auto cells = [](const std::string& line) {
    int bars = 0;
    for (size_t i = 0; i < line.size(); ++i)
      if (line[i] == '|' && (i == 0 || line[i - 1] != '\\')) ++bars;
    return bars - 1;
  };
  size_t start = 0;
  int rows = 0;
  for (size_t end; (end = markdown.find('\n', start)) != std::string::npos; start = end + 1) {
    const std::string line = markdown.substr(start, end - start);
    if (line.rfind("| ", 0) != 0 && line.rfind("|-", 0) != 0) continue;
    EXPECT_EQ(cells(line), 5) << line;
    ++rows;
  }
  EXPECT_EQ(rows, static_cast<int>(metric_table().size()) + 2);
}

TEST(MetricTable, TheRunSummaryShowsItsMetricsInTheirUnits) {
  const std::string summary = run_summary(distinct_metrics());
  // velocity mode: the error is in m/s; each value at four digits, after its name
  EXPECT_NE(summary.find("  tracking: iae 1.25 m/s s, ise 2.5 (m/s)^2 s, settling_time_2pct "
                         "3.125 s, overshoot_pct 4.062 %\n"),
            std::string::npos)
      << summary;
  EXPECT_NE(summary.find("  effort: u_rms 1.1 N, u_peak 1.2 N, u_total_variation 1.3 N\n"),
            std::string::npos)
      << summary;
  // every summary metric of a run with every value is on some line, nothing else is
  for (const MetricSpec& spec : metric_table()) {
    const bool listed =
        (spec.outputs & (kSummaryTracking | kSummarySteady | kSummaryTail | kSummaryEffort)) != 0;
    EXPECT_EQ(summary.find(" " + std::string(spec.name) + " ") != std::string::npos, listed)
        << spec.name;
  }
  EXPECT_EQ(summary.find("DIVERGED"), std::string::npos);
}

TEST(MetricTable, TheRunSummarySaysWhyAndLeavesOutWhatIsNone) {
  Metrics m = distinct_metrics();
  m.settled = false;
  m.not_settled = "the tail swings";
  m.settling_time_2pct.reset();
  m.tail_error_frequency_hz.reset();
  m.diverged = true;
  m.divergence = "|p| exceeded 10 m";
  const std::string summary = run_summary(m);
  EXPECT_NE(summary.find("settling_time_2pct not settled, "), std::string::npos) << summary;
  EXPECT_EQ(summary.find("tail_error_frequency_hz"), std::string::npos) << summary;
  EXPECT_NE(summary.find("\n  not settled: the tail swings\n"), std::string::npos) << summary;
  EXPECT_NE(summary.find("\n  DIVERGED: |p| exceeded 10 m\n"), std::string::npos) << summary;
  EXPECT_EQ(summary.find("STALLED"), std::string::npos) << summary;
}

}  // namespace
}  // namespace sliderlab::report
