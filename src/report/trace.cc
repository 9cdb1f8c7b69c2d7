#include "report/trace.h"

#include <charconv>
#include <cmath>
#include <fstream>
#include <sstream>
#include <stdexcept>
#include <string>

#include "util/atomic_file.h"
#include "util/decimal.h"

namespace sliderlab::report {
namespace {

std::array<double TraceRow::*, kTraceColumns.size()> row_fields() {
  return {&TraceRow::t,     &TraceRow::r_p,   &TraceRow::r_v,   &TraceRow::v_ref,
          &TraceRow::p,     &TraceRow::v,     &TraceRow::u,     &TraceRow::u_delayed,
          &TraceRow::F,     &TraceRow::F_hat, &TraceRow::a_hat, &TraceRow::d,
          &TraceRow::F_comp};
}

std::vector<std::string_view> split(std::string_view line) {
  std::vector<std::string_view> cells;
  size_t start = 0;
  while (true) {
    const size_t comma = line.find(',', start);
    cells.push_back(line.substr(start, comma - start));
    if (comma == std::string_view::npos) break;
    start = comma + 1;
  }
  return cells;
}

}  // namespace

void write_trace_csv(const Trace& trace, const std::filesystem::path& path) {
  util::AtomicFile file(path);
  std::string text;
  for (size_t i = 0; i < kTraceColumns.size(); ++i) {
    if (i) text += ',';
    text += kTraceColumns[i];
  }
  text += '\n';
  const auto fields = row_fields();
  for (const TraceRow& row : trace.rows) {
    for (size_t i = 0; i < fields.size(); ++i) {
      if (i) text += ',';
      util::append_shortest_decimal(text, row.*fields[i]);
    }
    text += '\n';
  }
  file.stream() << text;
  file.commit();
}

Trace read_trace_csv(const std::filesystem::path& path) {
  std::ifstream in(path, std::ios::binary);
  if (!in) throw std::runtime_error(path.string() + ": cannot open trace");
  const auto fail = [&](size_t line, const std::string& what) {
    return std::runtime_error(path.string() + ":" + std::to_string(line) + ": " + what);
  };
  std::string line;
  if (!std::getline(in, line)) throw fail(1, "empty file, expected a header row");
  if (!line.empty() && line.back() == '\r') line.pop_back();
  const auto header = split(line);
  const auto fields = row_fields();
  for (size_t j = 0; j < header.size(); ++j)
    for (size_t k = 0; k < j; ++k)
      if (header[j] == header[k])
        throw fail(1, "column '" + std::string(header[j]).substr(0, 40) + "' appears twice");
  // every column: a trace without one would replay as if that signal were zero
  std::array<int, kTraceColumns.size()> column_of{};
  for (size_t i = 0; i < kTraceColumns.size(); ++i) {
    column_of[i] = -1;
    for (size_t j = 0; j < header.size(); ++j)
      if (header[j] == kTraceColumns[i]) column_of[i] = static_cast<int>(j);
    if (column_of[i] < 0) throw fail(1, "missing column '" + std::string(kTraceColumns[i]) + "'");
  }
  Trace trace;
  size_t line_number = 1;
  while (std::getline(in, line)) {
    ++line_number;
    if (!line.empty() && line.back() == '\r') line.pop_back();
    if (line.empty()) continue;
    const auto cells = split(line);
    if (cells.size() != header.size())
      throw fail(line_number, "expected " + std::to_string(header.size()) + " cells, found " +
                                  std::to_string(cells.size()));
    TraceRow row;
    for (size_t i = 0; i < fields.size(); ++i) {
      if (column_of[i] < 0) continue;
      const std::string_view cell = cells[static_cast<size_t>(column_of[i])];
      double value = 0;
      const auto result = std::from_chars(cell.data(), cell.data() + cell.size(), value);
      if (result.ec != std::errc() || result.ptr != cell.data() + cell.size() ||
          !std::isfinite(value))
        throw fail(line_number, "column '" + std::string(kTraceColumns[i]) +
                                    "': not a finite number: '" + std::string(cell) + "'");
      row.*fields[i] = value;
    }
    if (!trace.rows.empty() && row.t <= trace.rows.back().t)
      throw fail(line_number, "time does not increase");
    trace.rows.push_back(row);
  }
  if (trace.rows.empty()) throw fail(line_number, "no data rows");
  return trace;
}

}  // namespace sliderlab::report
