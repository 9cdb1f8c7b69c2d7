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

std::string trace_header() {
  std::string header;
  for (size_t i = 0; i < kTraceColumns.size(); ++i) {
    if (i) header += ',';
    header += kTraceColumns[i];
  }
  header += '\n';
  return header;
}

TraceWriter::TraceWriter(const std::filesystem::path& path, long every)
    : file_(path), every_(every), chunk_(kTraceChunkBytes + kTraceRowMaxBytes) {
  if (every < 1)
    throw std::invalid_argument(path.string() + ": a trace keeps every N-th row for N >= 1");
  file_.stream() << trace_header();
}

void TraceWriter::add(const TraceRow& row, double) {
  last_held_ = rows_ % every_ != 0;
  if (last_held_)
    last_ = row;
  else
    append_row(row);
  ++rows_;
}

// rows go out in chunks of a buffer that is reused, not one string the size of the file
// (growing it costs more in copies and page faults than the formatting)
void TraceWriter::append_row(const TraceRow& row) {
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

void write_trace_csv(const Trace& trace, const std::filesystem::path& path) {
  TraceWriter writer(path);
  for (const TraceRow& row : trace.rows) writer.add(row, 0.0);
  writer.commit();
}

char* TraceRowFormatter::append(char* out, const TraceRow& row) {
  const auto fields = row_fields();
  for (size_t i = 0; i < fields.size(); ++i) {
    if (i) *out++ = ',';
    const double value = row.*fields[i];
    const std::uint64_t bits = std::bit_cast<std::uint64_t>(value);
    Cell& last = last_[i];
    if (last.size != 0 && last.bits == bits) {
      // the same bits as the row above: the same shortest digits
      std::memcpy(out, last.text.data(), last.size);
      out += last.size;
      continue;
    }
    char* const end = std::to_chars(out, out + kCellMaxBytes, value).ptr;
    last.bits = bits;
    last.size = static_cast<std::uint8_t>(end - out);
    std::memcpy(last.text.data(), out, last.size);
    out = end;
  }
  *out++ = '\n';
  return out;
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
