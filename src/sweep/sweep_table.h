// A sweep's rows: one point's metrics as one CSV line, and the CSV read back as cells.
//
//   point index + key values + Metrics → "point,KEY...,METRIC...,diverged" line
//   sweep.csv → header, then rows of cells one at a time → Markdown lines
//
// Every number metric is kept (shortest round-trip decimals; empty where the metric has
// no value, e.g. no settling time without a step), then diverged last. A row is built
// whole before it is written, so a file holds only whole rows and, at worst, one torn
// last line.
#pragma once

#include <cstddef>
#include <filesystem>
#include <fstream>
#include <string>
#include <vector>

#include "report/metrics.h"

namespace sliderlab::sweep {

// the metric columns, in CSV order, diverged last
const std::vector<std::string>& metric_columns();

// "point,KEY...,METRIC...,diverged[,EXTRA...]\n": extra columns (a benchmark's
// quantities, sim/benchmark_quantities.h) follow diverged
std::string header_line(const std::vector<std::string>& keys,
                        const std::vector<std::string>& extra_columns = {});
// one point's line, ending in '\n'
std::string row_line(std::size_t point, const std::vector<std::string>& values,
                     const report::Metrics& metrics,
                     const std::vector<std::string>& extra_cells = {});

// "a,b,,c" → {"a", "b", "", "c"} (no quoting: keys and values hold no commas)
std::vector<std::string> split_cells(const std::string& line);

// A sweep CSV read one row at a time, so a long one is never held whole.
class CsvReader {
 public:
  // Throws std::runtime_error naming the file when it cannot be read.
  explicit CsvReader(const std::filesystem::path& csv);
  const std::vector<std::string>& header() const { return header_; }
  // the column's position; throws SweepInputError naming it when absent
  std::size_t column(const std::string& name) const;
  // the next whole row's cells; false at the end
  bool next(std::vector<std::string>& cells);

 private:
  std::ifstream in_;
  std::vector<std::string> header_;
  std::string line_;
};

// The point and key columns of a header: those before the metrics (iae first).
std::size_t label_columns(const std::vector<std::string>& header);

// The Markdown table: "# title", the header and rule lines, then one line per row (the
// point and key values as written, the metrics at four significant digits).
std::string markdown_head(const std::string& title, const std::vector<std::string>& header);
std::string markdown_row(const std::vector<std::string>& header,
                         const std::vector<std::string>& cells);

}  // namespace sliderlab::sweep
