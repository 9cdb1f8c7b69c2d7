#include "report/comparison.h"

#include <cstdio>
#include <cstdlib>

#include "report/metric_table.h"

namespace sliderlab::report {
namespace {

// an extra column's number cell at four significant digits, "-" for none
std::string readable(const std::string& cell) {
  if (cell.empty()) return "-";
  char buffer[32];
  std::snprintf(buffer, sizeof buffer, "%.4g", std::strtod(cell.c_str(), nullptr));
  return buffer;
}

}  // namespace

std::string comparison_csv(const std::vector<std::string>& label_columns,
                           const std::vector<CaseMetrics>& cases,
                           const std::vector<std::string>& extra_columns) {
  std::string out;
  for (const std::string& column : label_columns) out += column + ",";
  bool first = true;
  for (const MetricSpec& spec : metric_table())
    if (spec.outputs & kColumns) {
      out += (first ? "" : ",") + std::string(spec.name);
      first = false;
    }
  for (const std::string& column : extra_columns) out += "," + column;
  out += "\n";
  for (const auto& c : cases) {
    for (const std::string& label : c.labels) out += label + ",";
    first = true;
    for (const MetricSpec& spec : metric_table())
      if (spec.outputs & kColumns) {
        out += (first ? "" : ",") + csv_cell(spec.value(c.metrics));
        first = false;
      }
    for (const std::string& cell : c.extra) out += "," + cell;
    out += "\n";
  }
  return out;
}

std::string comparison_markdown(const std::string& title,
                                const std::vector<std::string>& label_columns,
                                const std::vector<CaseMetrics>& cases,
                                const std::vector<std::string>& extra_columns) {
  std::string out = "# " + title + "\n\n|";
  std::string rule = "|";
  for (const std::string& column : label_columns) {
    out += " " + column + " |";
    rule += "---|";
  }
  for (const MetricSpec& spec : metric_table())
    if (spec.outputs & kTable) {
      out += " " + std::string(spec.heading) + " |";
      const bool flag = spec.kind == MetricKind::flag || spec.kind == MetricKind::optional_flag;
      rule += flag ? "---|" : "---:|";
    }
  for (const std::string& column : extra_columns) {
    out += " " + column + " |";
    rule += "---:|";
  }
  out += "\n" + rule + "\n";
  for (const auto& c : cases) {
    out += "|";
    for (const std::string& label : c.labels) out += " " + label + " |";
    for (const MetricSpec& spec : metric_table())
      if (spec.outputs & kTable) out += " " + table_cell(spec, c.metrics) + " |";
    for (const std::string& cell : c.extra) out += " " + readable(cell) + " |";
    out += "\n";
  }
  return out;
}

}  // namespace sliderlab::report
