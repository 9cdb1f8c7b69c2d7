// The metric table: every metric of a run (metrics.h) once, with its unit, meaning and the
// outputs that show it. It drives metrics.json, the metric columns of comparison.csv and
// sweep.csv (and so `--rank` and claim names), the comparison and report tables, and
// `sliderlab metrics` with its reference page docs/reference/metrics.md.
//
// Adding a metric is its computation (a Metrics field, filled by MetricsAccumulator) and
// one row here.
#pragma once

#include <string>
#include <variant>
#include <vector>

#include "report/metrics.h"

namespace sliderlab::report {

// What a metric's value is, and how outputs write it.
enum class MetricKind {
  number,           // always there: a shortest round-trip decimal
  optional_number,  // a number or none (JSON null, an empty CSV cell, "-" in a table)
  flag,             // true / false ("yes" / "no" in a table)
  optional_flag,    // a flag or none
  text,             // words: in metrics.json only, and only when there is something to say
};

// The outputs a metric appears in (a bit set).
enum MetricOutput : unsigned {
  kJson = 1u << 0,     // metrics.json (every metric)
  kColumns = 1u << 1,  // the metric columns of comparison.csv and sweep.csv; --rank; claims
  kTable = 1u << 2,    // comparison.md and sweep.md
  kReport = 1u << 3,   // the report's per-experiment table
  // the run summary `run` and `compare` print: a line each, "title: name value unit, ..."
  kSummaryTracking = 1u << 4,  // "tracking"
  kSummarySteady = 1u << 5,    // "steady state"
  kSummaryTail = 1u << 6,      // "tail"
  kSummaryEffort = 1u << 7,    // "effort"
  kSummaryVerdict = 1u << 8,   // a text metric, when there, on a line of its own after its
                               // heading ("DIVERGED: ...")
};

// A metric's value in one run: none, a number, a flag or text.
using MetricValue = std::variant<std::monostate, double, bool, std::string>;

struct MetricSpec {
  const char* name = "";     // as in metrics.json and CSV headers
  const char* unit = "";     // SI; "e" stands for the tracked error's unit (m, or m/s in
                             // velocity mode); "" for flags, text and counts
  const char* meaning = "";  // one line
  const char* heading = "";  // the column heading of comparison.md, or the label of a
                             // summary verdict line ("" when neither)
  MetricKind kind = MetricKind::number;
  unsigned outputs = 0;
  MetricValue (*value)(const Metrics&) = nullptr;
  // a table's cell when the value is none but the run was judged for settling: the
  // settling time of a run that never settled reads "not settled", not "-"
  const char* unjudged_cell = nullptr;
};

// Every metric, in the order every output lists them.
const std::vector<MetricSpec>& metric_table();

// The names of the metrics an output shows, in table order.
std::vector<std::string> metric_names(MetricOutput output);

// The row named name, or nullptr.
const MetricSpec* find_metric(const std::string& name);

// The unit with "e" replaced by the tracked error's unit ("m s" for IAE in position mode).
std::string metric_unit(const MetricSpec& spec, sim::TrackedSignal tracked);

// A CSV cell: shortest round-trip decimal, true/false, or "" for none.
std::string csv_cell(const MetricValue& value);
// A table cell: four significant digits, yes/no, "-" for none (or the spec's unjudged
// cell when the run was judged for settling).
std::string table_cell(const MetricSpec& spec, const Metrics& m);
// A number for claims: the value, 1/0 for a flag, NaN for none.
double claim_value(const MetricValue& value);

// The run summary's metric lines (kSummary*), each indented two spaces, '\n' ended.
std::string run_summary(const Metrics& metrics);

// metrics.json: one object, every metric the table writes there, in table order.
std::string metrics_json(const Metrics& metrics);

// `sliderlab metrics` and docs/reference/metrics.md.
std::string metric_reference_text();
std::string metric_reference_markdown();

}  // namespace sliderlab::report
