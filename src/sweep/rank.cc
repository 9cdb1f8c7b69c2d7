#include "sweep/rank.h"

#include <algorithm>
#include <cstdio>
#include <cstdlib>

#include "sweep/sweep_error.h"

namespace sliderlab::sweep {
namespace {

bool is_number_metric(const std::string& name) {
  const std::vector<std::string>& metrics = metric_columns();
  return name != "settled" && name != "stalled" && name != "diverged" &&
         std::find(metrics.begin(), metrics.end(), name) != metrics.end();
}

}  // namespace

void check_rank_metric(const std::string& metric) {
  if (is_number_metric(metric)) return;
  std::string known;
  for (const std::string& name : metric_columns())
    if (is_number_metric(name)) known += (known.empty() ? "" : ", ") + name;
  throw SweepInputError("command line: --rank: unknown metric '" + metric + "' (" + known + ")");
}

std::string ranking(const Table& table, const std::string& metric, std::size_t top) {
  check_rank_metric(metric);
  const size_t column = table.column(metric);
  const size_t diverged = table.column("diverged");
  const size_t labels = table.header.size() - metric_columns().size();
  struct Entry {
    double value;
    size_t row;
  };
  std::vector<Entry> entries;
  for (size_t r = 0; r < table.rows.size(); ++r) {
    const std::vector<std::string>& row = table.rows[r];
    if (row.size() != table.header.size() || row[diverged] == "true" || row[column].empty())
      continue;
    entries.push_back({std::strtod(row[column].c_str(), nullptr), r});
  }
  std::stable_sort(entries.begin(), entries.end(),
                   [](const Entry& a, const Entry& b) { return a.value < b.value; });
  const size_t shown = std::min(top, entries.size());
  std::string out = "best " + std::to_string(shown) + " of " + std::to_string(table.rows.size()) +
                    " points by " + metric + " (lowest first; " +
                    std::to_string(table.rows.size() - entries.size()) +
                    " diverged or without a value left out):\n";
  for (size_t i = 0; i < shown; ++i) {
    const std::vector<std::string>& row = table.rows[entries[i].row];
    out += "  " + std::to_string(i + 1) + ". point " + row[0] + ":";
    for (size_t c = 1; c < labels; ++c) out += " " + table.header[c] + "=" + row[c];
    out += "  " + metric + " = " + row[column] + "\n";
  }
  return out;
}

}  // namespace sliderlab::sweep
