#include "report/trace.h"

#include <bit>
#include <charconv>
#include <cmath>
#include <cstring>
#include <fstream>
#include <sstream>
#include <stdexcept>
#include <string>

#include "util/atomic_file.h"

namespace sliderlab::report {
namespace {

std::array<double sim::TraceRow::*, sim::kTraceColumns.size()> row_fields() {
  return {&sim::TraceRow::t,     &sim::TraceRow::r_p,       &sim::TraceRow::r_v,
          &sim::TraceRow::v_ref, &sim::TraceRow::p,         &sim::TraceRow::v,
          &sim::TraceRow::u,     &sim::TraceRow::u_delayed, &sim::TraceRow::F,
          &sim::TraceRow::F_hat, &sim::TraceRow::a_hat,     &sim::TraceRow::d,
          &sim::TraceRow::F_comp};
}

std::array<double sim::TraceRow::*, sim::kTraceExtraColumns.size()> extra_fields() {
  return {&sim::TraceRow::limiter_in, &sim::TraceRow::limiter_out, &sim::TraceRow::p_meas,
          &sim::TraceRow::v_meas,     &sim::TraceRow::p_motor,     &sim::TraceRow::p_load,
          &sim::TraceRow::F_motor,    &sim::TraceRow::F_load,      &sim::TraceRow::x_anchor};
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

std::string trace_header(sim::TraceExtras extras) {
  std::string header;
  for (size_t i = 0; i < sim::kTraceColumns.size(); ++i) {
    if (i) header += ',';
    header += sim::kTraceColumns[i];
  }
  for (size_t i = 0; i < sim::kTraceExtraColumns.size(); ++i)
    if (extras & sim::kTraceExtraGroup[i]) (header += ',') += sim::kTraceExtraColumns[i];
  header += '\n';
  return header;
}

TraceWriter::TraceWriter(const std::filesystem::path& path, long every, sim::TraceExtras extras)
    : file_(path), every_(every), chunk_(kTraceChunkBytes + kTraceRowMaxBytes), formatter_(extras) {
  if (every < 1)
    throw std::invalid_argument(path.string() + ": a trace keeps every N-th row for N >= 1");
  file_.stream() << trace_header(extras);
}

void TraceWriter::add(const sim::TraceRow& row, double) {
  last_held_ = rows_ % every_ != 0;
  if (last_held_)
    last_ = row;
  else
    append_row(row);
  ++rows_;
}

// rows go out in chunks of a buffer that is reused, not one string the size of the file
// (growing it costs more in copies and page faults than the formatting)
void TraceWriter::append_row(const sim::TraceRow& row) {
  used_ = static_cast<size_t>(formatter_.append(chunk_.data() + used_, row) - chunk_.data());
  if (used_ >= kTraceChunkBytes) flush_chunk();
}

void TraceWriter::flush_chunk() {
  file_.stream().write(chunk_.data(), static_cast<std::streamsize>(used_));
  used_ = 0;
}

void TraceWriter::commit() {
  if (last_held_) append_row(last_);
  last_held_ = false;
  flush_chunk();
  file_.commit();
}

void write_trace_csv(const sim::Trace& trace, const std::filesystem::path& path) {
  TraceWriter writer(path, 1, trace.extras);
  for (const sim::TraceRow& row : trace.rows) writer.add(row, 0.0);
  writer.commit();
}

char* TraceRowFormatter::append_cell(char* out, double value, Cell& last) {
  const std::uint64_t bits = std::bit_cast<std::uint64_t>(value);
  if (last.size != 0 && last.bits == bits) {
    // the same bits as the row above: the same shortest digits
    std::memcpy(out, last.text.data(), last.size);
    return out + last.size;
  }
  char* const end = std::to_chars(out, out + kCellMaxBytes, value).ptr;
  last.bits = bits;
  last.size = static_cast<std::uint8_t>(end - out);
  std::memcpy(last.text.data(), out, last.size);
  return end;
}

char* TraceRowFormatter::append(char* out, const sim::TraceRow& row) {
  const auto fields = row_fields();
  for (size_t i = 0; i < fields.size(); ++i) {
    if (i) *out++ = ',';
    out = append_cell(out, row.*fields[i], last_[i]);
  }
  if (extras_) {
    const auto extra = extra_fields();
    for (size_t i = 0; i < extra.size(); ++i) {
      if (!(extras_ & sim::kTraceExtraGroup[i])) continue;
      *out++ = ',';
      out = append_cell(out, row.*extra[i], last_[fields.size() + i]);
    }
  }
  *out++ = '\n';
  return out;
}

sim::Trace read_trace_csv(const std::filesystem::path& path) {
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
  const auto find = [&](std::string_view name) {
    for (size_t j = 0; j < header.size(); ++j)
      if (header[j] == name) return static_cast<int>(j);
    return -1;
  };
  // every base column: a trace without one would replay as if that signal were zero
  struct Column {
    std::string_view name;
    double sim::TraceRow::*field;
    int cell;
  };
  std::vector<Column> columns;
  for (size_t i = 0; i < sim::kTraceColumns.size(); ++i) {
    columns.push_back({sim::kTraceColumns[i], fields[i], find(sim::kTraceColumns[i])});
    if (columns.back().cell < 0)
      throw fail(1, "missing column '" + std::string(sim::kTraceColumns[i]) + "'");
  }
  sim::Trace trace;
  // an optional group only whole
  const auto extra = extra_fields();
  for (const sim::TraceExtras group : sim::kTraceGroups) {
    bool whole = true;
    for (size_t i = 0; i < extra.size(); ++i)
      if (sim::kTraceExtraGroup[i] == group) whole = whole && find(sim::kTraceExtraColumns[i]) >= 0;
    if (!whole) continue;
    trace.extras |= group;
    for (size_t i = 0; i < extra.size(); ++i)
      if (sim::kTraceExtraGroup[i] == group)
        columns.push_back({sim::kTraceExtraColumns[i], extra[i], find(sim::kTraceExtraColumns[i])});
  }
  size_t line_number = 1;
  while (std::getline(in, line)) {
    ++line_number;
    if (!line.empty() && line.back() == '\r') line.pop_back();
    if (line.empty()) continue;
    const auto cells = split(line);
    if (cells.size() != header.size())
      throw fail(line_number, "expected " + std::to_string(header.size()) + " cells, found " +
                                  std::to_string(cells.size()));
    sim::TraceRow row;
    for (const Column& column : columns) {
      const std::string_view cell = cells[static_cast<size_t>(column.cell)];
      double value = 0;
      const auto result = std::from_chars(cell.data(), cell.data() + cell.size(), value);
      if (result.ec != std::errc() || result.ptr != cell.data() + cell.size() ||
          !std::isfinite(value))
        throw fail(line_number, "column '" + std::string(column.name) +
                                    "': not a finite number: '" + std::string(cell) + "'");
      row.*column.field = value;
    }
    if (!trace.rows.empty() && row.t <= trace.rows.back().t)
      throw fail(line_number, "time does not increase");
    trace.rows.push_back(row);
  }
  if (trace.rows.empty()) throw fail(line_number, "no data rows");
  return trace;
}

}  // namespace sliderlab::report
