#include "sweep/sweep_table.h"

#include <algorithm>
#include <cstdio>
#include <cstdlib>

#include "report/metric_table.h"
#include "sweep/sweep_error.h"

namespace sliderlab::sweep {
namespace {

// a number cell at four significant digits, anything else as it is
std::string readable(const std::string& cell) {
  char* end = nullptr;
  const double x = std::strtod(cell.c_str(), &end);
  if (cell.empty() || *end != '\0') return cell.empty() ? "-" : cell;
  char buffer[32];
  std::snprintf(buffer, sizeof buffer, "%.4g", x);
  return buffer;
}

}  // namespace

const std::vector<std::string>& metric_columns() {
  static const std::vector<std::string> columns = report::metric_names(report::kColumns);
  return columns;
}

std::string header_line(const std::vector<std::string>& keys,
                        const std::vector<std::string>& extra_columns) {
  std::string line = "point";
  for (const std::string& key : keys) line += "," + key;
  for (const std::string& column : metric_columns()) line += "," + column;
  for (const std::string& column : extra_columns) line += "," + column;
  return line + "\n";
}

std::string row_line(size_t point, const std::vector<std::string>& values, const report::Metrics& m,
                     const std::vector<std::string>& extra_cells) {
  std::string line = std::to_string(point);
  for (const std::string& value : values) line += "," + value;
  for (const report::MetricSpec& spec : report::metric_table())
    if (spec.outputs & report::kColumns) line += "," + report::csv_cell(spec.value(m));
  for (const std::string& cell : extra_cells) line += "," + cell;
  return line + "\n";
}

std::vector<std::string> split_cells(const std::string& line) {
  std::vector<std::string> cells;
  size_t start = 0;
  while (true) {
    const size_t at = line.find(',', start);
    cells.push_back(line.substr(start, at - start));
    if (at == std::string::npos) return cells;
    start = at + 1;
  }
}

CsvReader::CsvReader(const std::filesystem::path& csv) : in_(csv, std::ios::binary) {
  if (!in_ || !std::getline(in_, line_)) throw std::runtime_error(csv.string() + ": cannot read");
  header_ = split_cells(line_);
}

size_t CsvReader::column(const std::string& name) const {
  for (size_t i = 0; i < header_.size(); ++i)
    if (header_[i] == name) return i;
  throw SweepInputError("no column '" + name + "' in the sweep's CSV");
}

bool CsvReader::next(std::vector<std::string>& cells) {
  if (!std::getline(in_, line_) || in_.eof()) return false;
  cells = split_cells(line_);
  return true;
}

size_t label_columns(const std::vector<std::string>& header) {
  // keys are section.key words, so the first metric's name marks the end of the labels
  const auto first_metric = std::find(header.begin(), header.end(), metric_columns().front());
  if (first_metric != header.end()) return static_cast<size_t>(first_metric - header.begin());
  return header.size() - std::min(header.size(), metric_columns().size());
}

std::string markdown_head(const std::string& title, const std::vector<std::string>& header) {
  std::string out = "# " + title + "\n\n|";
  std::string rule = "|";
  for (const std::string& column : header) {
    out += " " + column + " |";
    rule += "---|";
  }
  return out + "\n" + rule + "\n";
}

std::string markdown_row(const std::vector<std::string>& header,
                         const std::vector<std::string>& cells) {
  const size_t labels = label_columns(header);
  std::string out = "|";
  for (size_t i = 0; i < cells.size(); ++i)
    out += " " + (i < labels ? cells[i] : readable(cells[i])) + " |";
  return out + "\n";
}

}  // namespace sliderlab::sweep
