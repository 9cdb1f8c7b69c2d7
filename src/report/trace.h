// Time series of one run: one row per controller tick, SI units.
//
// Row k holds the state measured at t_k and the forces that act over [t_k, t_k + dt),
// for k = 0 .. duration/dt - 1.
// The CSV form has a header row with the column names below, in this order.
#pragma once

#include <array>
#include <filesystem>
#include <string_view>
#include <vector>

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
  double F = 0;          // friction force acting on the body (opposes motion), N
  double F_hat = 0;      // observer's friction estimate at t, N
  double a_hat = 0;      // observer's Coulomb level estimate, N
  double d = 0;          // external disturbance force, N
  double F_comp = 0;     // compensation acting on the body at t, N
};

inline constexpr std::array<std::string_view, 13> kTraceColumns = {
    "t", "r_p", "r_v", "v_ref", "p", "v", "u", "u_delayed", "F", "F_hat", "a_hat", "d", "F_comp"};

struct Trace {
  std::vector<TraceRow> rows;
};

// Shortest round-trip decimal form, so a trace re-read gives the same doubles.
void write_trace_csv(const Trace& trace, const std::filesystem::path& path);
// Throws std::runtime_error("PATH:LINE: what") on a missing file, a missing column,
// a non-numeric or non-finite cell, or times that do not increase.
Trace read_trace_csv(const std::filesystem::path& path);

}  // namespace sliderlab::report
