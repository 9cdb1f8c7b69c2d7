// A sweep's rows: one point's metrics as one CSV line, and the CSV read back as cells.
//
//   point index + key values + Metrics → "point,KEY...,METRIC...,diverged" line
//   sweep.csv text → header + rows of cells → Markdown table
//
// Every number metric is kept (shortest round-trip decimals; empty where the metric has
// no value, e.g. no settling time without a step), then diverged last. A row is built
// whole before it is written, so a file holds only whole rows and, at worst, one torn
// last line.
#pragma once

#include <cstddef>
#include <string>
#include <vector>

#include "report/metrics.h"

namespace sliderlab::sweep {

// the metric columns, in CSV order, diverged last
const std::vector<std::string>& metric_columns();

// "point,KEY...,METRIC...,diverged\n"
std::string header_line(const std::vector<std::string>& keys);
// one point's line, ending in '\n'
std::string row_line(std::size_t point, const std::vector<std::string>& values,
                     const report::Metrics& metrics);

struct Table {
  std::vector<std::string> header;
  std::vector<std::vector<std::string>> rows;
  // the column's position; throws SweepInputError naming it when absent
  std::size_t column(const std::string& name) const;
};

// Splits CSV text of whole lines (no quoting: keys and values hold no commas).
Table parse_table(const std::string& csv);

// The Markdown table of the rows under a "# title" line.
std::string markdown_table(const std::string& title, const Table& table);

}  // namespace sliderlab::sweep
