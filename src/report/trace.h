// trace.csv: the rows of one run (sim/trace.h) as CSV, a header row with the column names
// of sim::kTraceColumns and the run's optional groups, in that order.
//
//   simulation → TraceSink::add(row, break-away) per tick → TraceWriter (trace.csv, every
//   N-th row), metrics, plot columns: no sink holds the whole run, so memory does not
//   grow with its length.
#pragma once

#include <array>
#include <cstddef>
#include <cstdint>
#include <filesystem>
#include <string>
#include <string_view>
#include <vector>

#include "sim/trace.h"
#include "util/atomic_file.h"

namespace sliderlab::report {

// The CSV header line, with its '\n' (rows: TraceRowFormatter below).
std::string trace_header(sim::TraceExtras extras = 0);

// The longest shortest form of a double ("-2.2250738585072014e-308" is 24) and of a row.
inline constexpr std::size_t kCellMaxBytes = 32;
inline constexpr std::size_t kTraceRowMaxBytes =
    (sim::kTraceColumns.size() + sim::kTraceExtraColumns.size()) * (kCellMaxBytes + 1);
inline constexpr std::size_t kTraceChunkBytes =
    std::size_t{64} * 1024;  // written to the file at a time

// Rows of the CSV form, one at a time, into a caller's buffer: the cells of
// util::shortest_decimal (std::to_chars), comma-separated, and a newline. A cell whose
// bits equal the row above's copies that row's text instead of formatting again (a
// constant reference, a zero disturbance, a body at rest): the same bytes, fewer
// conversions. For a writer that streams a trace as it runs as well as for the file.
class TraceRowFormatter {
 public:
  explicit TraceRowFormatter(sim::TraceExtras extras = 0) : extras_(extras) {}
  // writes at most kTraceRowMaxBytes at out; returns the end of what it wrote
  char* append(char* out, const sim::TraceRow& row);

 private:
  struct Cell {
    std::uint64_t bits = 0;
    std::uint8_t size = 0;  // 0: nothing cached yet
    std::array<char, kCellMaxBytes> text{};
  };
  char* append_cell(char* out, double value, Cell& last);
  sim::TraceExtras extras_;
  std::array<Cell, sim::kTraceColumns.size() + sim::kTraceExtraColumns.size()> last_{};
};

// Streams trace.csv to a temporary beside path as rows arrive; commit() renames it into
// place. Without commit() (an error, an interrupt) the temporary is removed: a partial
// trace never sits under the final name. every > 1 keeps rows 0, N, 2N, ... and the last
// row, so the file still spans the run.
class TraceWriter : public sim::TraceSink {
 public:
  explicit TraceWriter(const std::filesystem::path& path, long every = 1,
                       sim::TraceExtras extras = 0);
  void add(const sim::TraceRow& row, double breakaway) override;
  // writes the held last row, flushes and renames; throws std::runtime_error on failure
  void commit();

 private:
  void append_row(const sim::TraceRow& row);
  void flush_chunk();
  util::AtomicFile file_;
  long every_;
  long rows_ = 0;
  std::vector<char> chunk_;  // formatted rows not yet handed to the stream
  std::size_t used_ = 0;     // bytes of chunk_ in use
  TraceRowFormatter formatter_;
  sim::TraceRow last_{};  // the latest row not written (every > 1)
  bool last_held_ = false;
};

void write_trace_csv(const sim::Trace& trace, const std::filesystem::path& path);

// The base columns must all be there; an optional group is read when all its columns are.
// Throws std::runtime_error("PATH:LINE: what") on a missing file, a missing column,
// a non-numeric or non-finite cell, or times that do not increase.
sim::Trace read_trace_csv(const std::filesystem::path& path);

}  // namespace sliderlab::report
