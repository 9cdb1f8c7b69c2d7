// Time series of one run: one row per controller tick, SI units.
//
// Row k holds the state measured at t_k and the forces that act over [t_k, t_k + dt),
// for k = 0 .. duration/dt - 1.
// The CSV form has a header row with the column names below, in this order.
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

#include "util/atomic_file.h"

namespace sliderlab::report {

struct TraceRow {
  double t = 0;          // s
  double r_p = 0;        // position reference, m
  double r_v = 0;        // velocity reference (feed-forward), m/s
  double v_ref = 0;      // velocity loop's reference: r_v plus the position loop's command, m/s
  double p = 0;          // position, m
  double v = 0;          // velocity, m/s
  double u = 0;          // controller force command before the delay, N
  double u_delayed = 0;  // command as it reaches the body, N
  double F = 0;          // friction force acting on the body (opposes motion), N; on a
                         // two-mass rig on both bodies, F_motor + F_load (what F_hat
                         // estimates on the rigid model)
  double F_hat = 0;      // observer's friction estimate at t, N
  double a_hat = 0;      // observer's Coulomb level estimate, N
  double d = 0;          // external disturbance force, N
  double F_comp = 0;     // compensation acting on the body at t, N
  // optional columns (TraceExtras), zero when their feature is off
  double limiter_in = 0;   // force asked of the actuator limiter: u plus F_hat at the command, N
  double limiter_out = 0;  // force that left the limiter, N
  double p_meas = 0;       // position as the sensor gives it to controller and observer, m
  double v_meas = 0;       // velocity the controller and observer use, m/s
  double p_motor = 0;      // a two-mass rig's motor position, m
  double p_load = 0;       // a two-mass rig's load position, m
  double F_motor = 0;      // a two-mass rig's friction on the motor, N
  double F_load = 0;       // a two-mass rig's friction on the load, N
  double x_anchor = 0;     // where the anchor spring is relaxed, anchor + rest length, m
};

inline constexpr std::array<std::string_view, 13> kTraceColumns = {
    "t", "r_p", "r_v", "v_ref", "p", "v", "u", "u_delayed", "F", "F_hat", "a_hat", "d", "F_comp"};

// Optional column groups, after the base columns in this order, written only when their
// feature is on: a run without them keeps its bytes. A bit set of the groups below.
using TraceExtras = unsigned;
inline constexpr TraceExtras kTraceLimiter = 1;  // limiter_in, limiter_out
inline constexpr TraceExtras kTraceSensor = 2;   // p_meas, v_meas
inline constexpr TraceExtras kTraceLoad = 4;     // p_motor, p_load, F_motor, F_load
inline constexpr TraceExtras kTraceAnchor = 8;   // x_anchor
inline constexpr std::array<TraceExtras, 4> kTraceGroups = {kTraceLimiter, kTraceSensor, kTraceLoad,
                                                            kTraceAnchor};
inline constexpr std::array<std::string_view, 9> kTraceExtraColumns = {
    "limiter_in", "limiter_out", "p_meas", "v_meas",  "p_motor",
    "p_load",     "F_motor",     "F_load", "x_anchor"};
// the group of each extra column
inline constexpr std::array<TraceExtras, 9> kTraceExtraGroup = {
    kTraceLimiter, kTraceLimiter, kTraceSensor, kTraceSensor, kTraceLoad,
    kTraceLoad,    kTraceLoad,    kTraceLoad,   kTraceAnchor};

struct Trace {
  std::vector<TraceRow> rows;
  TraceExtras extras = 0;  // the optional groups the rows carry
};

// Receives a run's rows as they are made, each with the rig friction's break-away force
// at the row's t (N; 0 without friction).
class TraceSink {
 public:
  virtual ~TraceSink() = default;
  virtual void add(const TraceRow& row, double breakaway) = 0;
};

// Hands every row to each of several sinks, in order (null entries are skipped).
class TraceSinks : public TraceSink {
 public:
  explicit TraceSinks(std::vector<TraceSink*> sinks) : sinks_(std::move(sinks)) {}
  void add(const TraceRow& row, double breakaway) override {
    for (TraceSink* sink : sinks_)
      if (sink) sink->add(row, breakaway);
  }

 private:
  std::vector<TraceSink*> sinks_;
};

// The CSV header line, with its '\n' (rows: TraceRowFormatter below).
std::string trace_header(TraceExtras extras = 0);

// The longest shortest form of a double ("-2.2250738585072014e-308" is 24) and of a row.
inline constexpr std::size_t kCellMaxBytes = 32;
inline constexpr std::size_t kTraceRowMaxBytes =
    (kTraceColumns.size() + kTraceExtraColumns.size()) * (kCellMaxBytes + 1);
inline constexpr std::size_t kTraceChunkBytes =
    std::size_t{64} * 1024;  // written to the file at a time

// Rows of the CSV form, one at a time, into a caller's buffer: the cells of
// util::shortest_decimal (std::to_chars), comma-separated, and a newline. A cell whose
// bits equal the row above's copies that row's text instead of formatting again (a
// constant reference, a zero disturbance, a body at rest): the same bytes, fewer
// conversions. For a writer that streams a trace as it runs as well as for the file.
class TraceRowFormatter {
 public:
  explicit TraceRowFormatter(TraceExtras extras = 0) : extras_(extras) {}
  // writes at most kTraceRowMaxBytes at out; returns the end of what it wrote
  char* append(char* out, const TraceRow& row);

 private:
  struct Cell {
    std::uint64_t bits = 0;
    std::uint8_t size = 0;  // 0: nothing cached yet
    std::array<char, kCellMaxBytes> text{};
  };
  char* append_cell(char* out, double value, Cell& last);
  TraceExtras extras_;
  std::array<Cell, kTraceColumns.size() + kTraceExtraColumns.size()> last_{};
};

// Streams trace.csv to a temporary beside path as rows arrive; commit() renames it into
// place. Without commit() (an error, an interrupt) the temporary is removed: a partial
// trace never sits under the final name. every > 1 keeps rows 0, N, 2N, ... and the last
// row, so the file still spans the run.
class TraceWriter : public TraceSink {
 public:
  explicit TraceWriter(const std::filesystem::path& path, long every = 1, TraceExtras extras = 0);
  void add(const TraceRow& row, double breakaway) override;
  // writes the held last row, flushes and renames; throws std::runtime_error on failure
  void commit();

 private:
  void append_row(const TraceRow& row);
  void flush_chunk();
  util::AtomicFile file_;
  long every_;
  long rows_ = 0;
  std::vector<char> chunk_;  // formatted rows not yet handed to the stream
  std::size_t used_ = 0;     // bytes of chunk_ in use
  TraceRowFormatter formatter_;
  TraceRow last_{};  // the latest row not written (every > 1)
  bool last_held_ = false;
};

void write_trace_csv(const Trace& trace, const std::filesystem::path& path);

// The base columns must all be there; an optional group is read when all its columns are.
// Throws std::runtime_error("PATH:LINE: what") on a missing file, a missing column,
// a non-numeric or non-finite cell, or times that do not increase.
Trace read_trace_csv(const std::filesystem::path& path);

}  // namespace sliderlab::report
