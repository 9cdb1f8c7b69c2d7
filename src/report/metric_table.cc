#include "report/metric_table.h"

#include <cmath>
#include <cstdio>
#include <nlohmann/json.hpp>
#include <optional>
#include <utility>

#include "util/decimal.h"
#include "util/markdown_cell.h"

namespace sliderlab::report {
namespace {

MetricValue value_of(double x) {
  return x;
}
MetricValue value_of(bool x) {
  return x;
}
MetricValue value_of(const std::optional<double>& x) {
  return x ? MetricValue(*x) : MetricValue();
}
MetricValue value_of(const std::optional<bool>& x) {
  return x ? MetricValue(*x) : MetricValue();
}

// the value of one Metrics field
template <auto field>
MetricValue get(const Metrics& m) {
  return value_of(m.*field);
}

// a text field, there only when its condition holds
template <auto field, bool (*when)(const Metrics&)>
MetricValue text_when(const Metrics& m) {
  return when(m) ? MetricValue(m.*field) : MetricValue();
}
bool diverged(const Metrics& m) {
  return m.diverged;
}
bool not_settled(const Metrics& m) {
  return m.settled && !*m.settled;
}
bool stalled(const Metrics& m) {
  return m.stalled;
}
MetricValue tracked(const Metrics& m) {
  return std::string(util::enum_name(m.tracked));
}

using K = MetricKind;
constexpr unsigned kEvery = kJson | kColumns;
constexpr unsigned kShown = kJson | kColumns | kTable;

}  // namespace

const std::vector<MetricSpec>& metric_table() {
  static const std::vector<MetricSpec> table = {
      {"tracked", "", "the signal the error is taken on: position (e = r_p - p) or velocity", "",
       K::text, kJson, &tracked},
      {"iae", "e s", "integral of |e| over the run", "IAE", K::number,
       kShown | kReport | kSummaryTracking, &get<&Metrics::iae>},
      {"ise", "e^2 s", "integral of e^2 over the run", "ISE", K::number,
       kShown | kReport | kSummaryTracking, &get<&Metrics::ise>},
      {"settling_time_2pct", "s",
       "end of the last excursion outside 2 % of the final reference, for a settled run "
       "(a step reference only)",
       "settling 2 % (s)", K::optional_number, kShown | kReport | kSummaryTracking,
       &get<&Metrics::settling_time_2pct>, "not settled"},
      {"overshoot_pct", "%",
       "largest excursion past the final reference, % of it (a step reference only)",
       "overshoot (%)", K::optional_number, kShown | kReport | kSummaryTracking,
       &get<&Metrics::overshoot_pct>},
      {"steady_state_error", "e", "mean |e| over the last 10 % of the run", "steady-state error",
       K::number, kShown | kReport | kSummarySteady, &get<&Metrics::steady_state_error>},
      {"max_tail_error", "e", "largest |e| over the last 10 % of the run", "max tail error",
       K::number, kShown | kReport | kSummarySteady, &get<&Metrics::max_tail_error>},
      {"steady_state_error_delayed", "e",
       "mean |r(t - Td) - y(t)| over the last 10 %: the error against the reference delayed "
       "by the transport delay, what a delay-free design can null",
       "", K::number, kEvery, &get<&Metrics::steady_state_error_delayed>},
      {"final_error", "e", "e at the last row", "", K::number, kEvery, &get<&Metrics::final_error>},
      {"duration", "s", "the simulated time the rows cover (rows times dt)", "", K::number, kJson,
       &get<&Metrics::duration>},
      {"settled", "",
       "inside the 2 % band from some row to the end and a quiet tail (a step reference only)", "",
       K::optional_flag, kEvery, &get<&Metrics::settled>},
      {"not_settled", "", "why the run is not settled", "not settled", K::text,
       kJson | kSummaryVerdict, &text_when<&Metrics::not_settled, &not_settled>},
      {"tail_error_pp", "e", "peak-to-peak of e over the last 10 %", "tail e p-p", K::number,
       kShown | kSummaryTail, &get<&Metrics::tail_error_pp>},
      {"tail_velocity_pp", "m/s", "peak-to-peak of v over the last 10 %", "", K::number,
       kEvery | kSummaryTail, &get<&Metrics::tail_velocity_pp>},
      {"tail_u_pp", "N", "peak-to-peak of the command u over the last 10 %", "", K::number,
       kEvery | kSummaryTail, &get<&Metrics::tail_u_pp>},
      {"tail_f_hat_pp", "N", "peak-to-peak of the friction estimate F_hat over the last 10 %",
       "tail F_hat p-p (N)", K::number, kShown | kSummaryTail, &get<&Metrics::tail_f_hat_pp>},
      {"tail_error_frequency_hz", "Hz",
       "dominant frequency of e over the last 10 % (Hann-windowed DFT peak, refined), none "
       "for an exactly constant tail",
       "tail e (Hz)", K::optional_number, kShown | kSummaryTail,
       &get<&Metrics::tail_error_frequency_hz>},
      {"u_rms", "N", "root mean square of the command u over the run", "u RMS (N)", K::number,
       kShown | kReport | kSummaryEffort, &get<&Metrics::u_rms>},
      {"u_peak", "N", "largest |u| over the run", "", K::number, kEvery | kSummaryEffort,
       &get<&Metrics::u_peak>},
      {"u_total_variation", "N", "sum of |u_k - u_{k-1}| over the run", "", K::number,
       kEvery | kSummaryEffort, &get<&Metrics::u_total_variation>},
      {"peak_velocity", "m/s", "largest |v| over the run", "", K::number, kEvery,
       &get<&Metrics::peak_velocity>},
      {"peak_friction_estimate", "N",
       "largest |F_hat| over the run: an observer that ran away shows here", "", K::number, kEvery,
       &get<&Metrics::peak_friction_estimate>},
      {"breakaway_force", "N", "the largest break-away force of the rig's friction in the run", "",
       K::number, kEvery, &get<&Metrics::breakaway_force>},
      {"peak_applied_force", "N",
       "the largest force on the body apart from friction, |u_delayed + F_comp + d|", "", K::number,
       kEvery, &get<&Metrics::peak_applied_force>},
      {"stalled", "",
       "the rig has friction and the force on the body apart from it never exceeds break-away",
       "stalled", K::flag, kShown, &get<&Metrics::stalled>},
      {"stall", "", "by how little the body stalled", "STALLED", K::text, kJson | kSummaryVerdict,
       &text_when<&Metrics::stall, &stalled>},
      {"diverged", "", "the run left its bounds and stopped early", "diverged", K::flag,
       kShown | kReport, &get<&Metrics::diverged>},
      {"divergence", "", "which signal left its bounds, when and how", "DIVERGED", K::text,
       kJson | kSummaryVerdict, &text_when<&Metrics::divergence, &diverged>},
  };
  return table;
}

std::vector<std::string> metric_names(MetricOutput output) {
  std::vector<std::string> names;
  for (const MetricSpec& spec : metric_table())
    if (spec.outputs & output) names.emplace_back(spec.name);
  return names;
}

const MetricSpec* find_metric(const std::string& name) {
  for (const MetricSpec& spec : metric_table())
    if (name == spec.name) return &spec;
  return nullptr;
}

std::string metric_unit(const MetricSpec& spec, sim::TrackedSignal tracked) {
  const bool position = tracked == sim::TrackedSignal::position;
  std::string unit = spec.unit;
  if (unit.rfind("e^2", 0) == 0) return (position ? "m^2" : "(m/s)^2") + unit.substr(3);
  if (unit == "e" || unit.rfind("e ", 0) == 0) return (position ? "m" : "m/s") + unit.substr(1);
  return unit;
}

std::string csv_cell(const MetricValue& value) {
  if (const double* x = std::get_if<double>(&value)) return util::shortest_decimal(*x);
  if (const bool* b = std::get_if<bool>(&value)) return *b ? "true" : "false";
  if (const std::string* s = std::get_if<std::string>(&value)) return *s;
  return "";
}

std::string table_cell(const MetricSpec& spec, const Metrics& m) {
  const MetricValue value = spec.value(m);
  if (const double* x = std::get_if<double>(&value)) {
    char buffer[32];
    std::snprintf(buffer, sizeof buffer, "%.4g", *x);
    return buffer;
  }
  if (const bool* b = std::get_if<bool>(&value)) return *b ? "yes" : "no";
  if (const std::string* s = std::get_if<std::string>(&value)) return *s;
  return spec.unjudged_cell && m.settled ? spec.unjudged_cell : "-";
}

double claim_value(const MetricValue& value) {
  if (const double* x = std::get_if<double>(&value)) return *x;
  if (const bool* b = std::get_if<bool>(&value)) return *b ? 1.0 : 0.0;
  return NAN;
}

std::string metrics_json(const Metrics& m) {
  using json = nlohmann::ordered_json;
  json j;
  for (const MetricSpec& spec : metric_table()) {
    if (!(spec.outputs & kJson)) continue;
    const MetricValue value = spec.value(m);
    if (const double* x = std::get_if<double>(&value))
      j[spec.name] = *x;
    else if (const bool* b = std::get_if<bool>(&value))
      j[spec.name] = *b;
    else if (const std::string* s = std::get_if<std::string>(&value))
      j[spec.name] = *s;
    else if (spec.kind != MetricKind::text)
      j[spec.name] = nullptr;  // a number or flag that has none; text is left out
  }
  return j.dump(2) + "\n";
}

namespace {

// a value on a summary line: "-" never, a metric with none is left out (but for the
// settling time of a run judged unsettled)
std::optional<std::string> summary_value(const MetricSpec& spec, const Metrics& m) {
  const MetricValue value = spec.value(m);
  if (std::holds_alternative<std::monostate>(value) && !(spec.unjudged_cell && m.settled))
    return std::nullopt;
  std::string cell = table_cell(spec, m);
  const std::string unit = metric_unit(spec, m.tracked);
  if (std::holds_alternative<double>(value) && !unit.empty()) cell += " " + unit;
  return cell;
}

}  // namespace

std::string run_summary(const Metrics& m) {
  static constexpr std::pair<MetricOutput, const char*> kLines[] = {
      {kSummaryTracking, "tracking"},
      {kSummarySteady, "steady state"},
      {kSummaryTail, "tail"},
      {kSummaryEffort, "effort"}};
  std::string out;
  for (const auto& [line, title] : kLines) {
    std::string text;
    for (const MetricSpec& spec : metric_table()) {
      if (!(spec.outputs & line)) continue;
      if (const auto value = summary_value(spec, m))
        text += (text.empty() ? "" : ", ") + std::string(spec.name) + " " + *value;
    }
    if (!text.empty()) out += "  " + std::string(title) + ": " + text + "\n";
  }
  for (const MetricSpec& spec : metric_table()) {
    if (!(spec.outputs & kSummaryVerdict)) continue;
    const MetricValue value = spec.value(m);
    if (const std::string* text = std::get_if<std::string>(&value))
      out += "  " + std::string(spec.heading) + ": " + *text + "\n";
  }
  return out;
}

namespace {

const char* kind_name(MetricKind kind) {
  switch (kind) {
    case MetricKind::number:
      return "number";
    case MetricKind::optional_number:
      return "number or none";
    case MetricKind::flag:
      return "flag";
    case MetricKind::optional_flag:
      return "flag or none";
    case MetricKind::text:
      return "text";
  }
  return "";
}

std::string outputs_text(unsigned outputs) {
  std::string text;
  const auto add = [&](unsigned bit, const char* name) {
    if (outputs & bit) text += (text.empty() ? "" : ", ") + std::string(name);
  };
  add(kJson, "metrics.json");
  add(kColumns, "CSV columns");
  add(kTable, "tables");
  add(kReport, "report");
  add(kSummaryTracking | kSummarySteady | kSummaryTail | kSummaryEffort | kSummaryVerdict,
      "run summary");
  return text;
}

}  // namespace

std::string metric_reference_text() {
  std::string out;
  char line[512];
  std::snprintf(line, sizeof line, "%-28s %-8s %-15s %s\n", "metric", "unit", "kind", "meaning");
  out += line;
  for (const MetricSpec& spec : metric_table()) {
    std::snprintf(line, sizeof line, "%-28s %-8s %-15s %s\n", spec.name,
                  *spec.unit ? spec.unit : "-", kind_name(spec.kind), spec.meaning);
    out += line;
  }
  out +=
      "\nunit e: the tracked error's, m in position mode and m/s in velocity mode.\n"
      "CSV columns (comparison.csv, sweep.csv; --rank and claims read them): ";
  const std::vector<std::string> columns = metric_names(kColumns);
  for (size_t i = 0; i < columns.size(); ++i) out += (i ? "," : "") + columns[i];
  return out + "\n";
}

std::string metric_reference_markdown() {
  std::string out =
      "# Metrics\n\n"
      "Generated by `sliderlab metrics --markdown` from the metric table\n"
      "(`src/report/metric_table.cc`) that writes `metrics.json`, the metric columns of\n"
      "`comparison.csv` and `sweep.csv`, the comparison and report tables; a test keeps\n"
      "this file equal to it. The error e is `r_p - p` in position mode and `r_v - v` in\n"
      "velocity mode, so a unit `e` is m or m/s. How each is computed: "
      "[`src/report/metrics.h`](../../src/report/metrics.h).\n\n"
      "| metric | unit | kind | shown in | meaning |\n|---|---|---|---|---|\n";
  for (const MetricSpec& spec : metric_table())
    out += "| `" + std::string(spec.name) + "` | " + (*spec.unit ? spec.unit : "-") + " | " +
           kind_name(spec.kind) + " | " + outputs_text(spec.outputs) + " | " +
           util::markdown_cell(spec.meaning) + " |\n";
  return out;
}

}  // namespace sliderlab::report
