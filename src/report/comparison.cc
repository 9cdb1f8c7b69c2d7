#include "report/comparison.h"

#include <charconv>
#include <cstdio>
#include <cstdlib>

#include "util/decimal.h"

namespace sliderlab::report {
namespace {

using util::shortest_decimal;

std::string readable(double x) {
  char buffer[32];
  std::snprintf(buffer, sizeof buffer, "%.4g", x);
  return buffer;
}

// a number cell at four significant digits, "-" for none
std::string readable(const std::string& cell) {
  return cell.empty() ? "-" : readable(std::strtod(cell.c_str(), nullptr));
}

}  // namespace

std::string comparison_csv(const std::vector<std::string>& label_columns,
                           const std::vector<CaseMetrics>& cases,
                           const std::vector<std::string>& extra_columns) {
  std::string out;
  for (const std::string& column : label_columns) out += column + ",";
  out +=
      "iae,ise,settling_time_2pct,overshoot_pct,steady_state_error,max_tail_error,diverged,"
      "settled,tail_error_pp,tail_error_frequency_hz,tail_u_pp,tail_f_hat_pp,u_rms,u_peak,"
      "u_total_variation,stalled";
  for (const std::string& column : extra_columns) out += "," + column;
  out += "\n";
  for (const auto& c : cases) {
    const Metrics& m = c.metrics;
    for (const std::string& label : c.labels) out += label + ",";
    out += shortest_decimal(m.iae) + "," + shortest_decimal(m.ise) + "," +
           (m.settling_time_2pct ? shortest_decimal(*m.settling_time_2pct) : "") + "," +
           (m.overshoot_pct ? shortest_decimal(*m.overshoot_pct) : "") + "," +
           shortest_decimal(m.steady_state_error) + "," + shortest_decimal(m.max_tail_error) + "," +
           (m.diverged ? "true" : "false") + "," +
           (m.settled ? (*m.settled ? "true" : "false") : "") + "," +
           shortest_decimal(m.tail_error_pp) + "," +
           (m.tail_error_frequency_hz ? shortest_decimal(*m.tail_error_frequency_hz) : "") + "," +
           shortest_decimal(m.tail_u_pp) + "," + shortest_decimal(m.tail_f_hat_pp) + "," +
           shortest_decimal(m.u_rms) + "," + shortest_decimal(m.u_peak) + "," +
           shortest_decimal(m.u_total_variation) + "," + (m.stalled ? "true" : "false");
    for (const std::string& cell : c.extra) out += "," + cell;
    out += "\n";
  }
  return out;
}

std::string comparison_markdown(const std::string& title,
                                const std::vector<std::string>& label_columns,
                                const std::vector<CaseMetrics>& cases,
                                const std::vector<std::string>& extra_columns) {
  std::string out = "# " + title + "\n\n|";
  std::string rule = "|";
  for (const std::string& column : label_columns) {
    out += " " + column + " |";
    rule += "---|";
  }
  out +=
      " IAE | ISE | settling 2 % (s) | overshoot (%) | steady-state error | max tail error | "
      "diverged | tail e p-p | tail e (Hz) | tail F_hat p-p (N) | u RMS (N) | stalled |";
  rule += "---:|---:|---:|---:|---:|---:|---|---:|---:|---:|---:|---|";
  for (const std::string& column : extra_columns) {
    out += " " + column + " |";
    rule += "---:|";
  }
  out += "\n" + rule + "\n";
  for (const auto& c : cases) {
    const Metrics& m = c.metrics;
    out += "|";
    for (const std::string& label : c.labels) out += " " + label + " |";
    out += " " + readable(m.iae) + " | " + readable(m.ise) + " | " +
           (m.settling_time_2pct ? readable(*m.settling_time_2pct)
            : m.overshoot_pct    ? "not settled"
                                 : "-") +
           " | " + (m.overshoot_pct ? readable(*m.overshoot_pct) : "-") + " | " +
           readable(m.steady_state_error) + " | " + readable(m.max_tail_error) + " | " +
           (m.diverged ? "yes" : "no") + " | " + readable(m.tail_error_pp) + " | " +
           (m.tail_error_frequency_hz ? readable(*m.tail_error_frequency_hz) : "-") + " | " +
           readable(m.tail_f_hat_pp) + " | " + readable(m.u_rms) + " | " +
           (m.stalled ? "yes" : "no") + " |";
    for (const std::string& cell : c.extra) out += " " + readable(cell) + " |";
    out += "\n";
  }
  return out;
}

}  // namespace sliderlab::report
