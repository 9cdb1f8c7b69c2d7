#include "report/comparison.h"

#include <charconv>
#include <cstdio>

namespace sliderlab::report {
namespace {

std::string exact(double x) {
  char buffer[32];
  const auto result = std::to_chars(buffer, buffer + sizeof buffer, x);
  return std::string(buffer, result.ptr);
}

std::string readable(double x) {
  char buffer[32];
  std::snprintf(buffer, sizeof buffer, "%.4g", x);
  return buffer;
}

}  // namespace

std::string comparison_csv(const std::vector<CaseMetrics>& cases) {
  std::string out =
      "case,iae,ise,settling_time_2pct,overshoot_pct,steady_state_error,max_tail_error,diverged\n";
  for (const auto& c : cases) {
    const Metrics& m = c.metrics;
    out += c.name + "," + exact(m.iae) + "," + exact(m.ise) + "," +
           (m.settling_time_2pct ? exact(*m.settling_time_2pct) : "") + "," +
           (m.overshoot_pct ? exact(*m.overshoot_pct) : "") + "," + exact(m.steady_state_error) +
           "," + exact(m.max_tail_error) + "," + (m.diverged ? "true" : "false") + "\n";
  }
  return out;
}

std::string comparison_markdown(const std::string& title, const std::vector<CaseMetrics>& cases) {
  std::string out = "# " + title + "\n\n";
  out +=
      "| case | IAE | ISE | settling 2 % (s) | overshoot (%) | steady-state error | "
      "max tail error | diverged |\n";
  out += "|---|---:|---:|---:|---:|---:|---:|---|\n";
  for (const auto& c : cases) {
    const Metrics& m = c.metrics;
    out += "| " + c.name + " | " + readable(m.iae) + " | " + readable(m.ise) + " | " +
           (m.settling_time_2pct ? readable(*m.settling_time_2pct)
            : m.overshoot_pct    ? "not settled"
                                 : "-") +
           " | " + (m.overshoot_pct ? readable(*m.overshoot_pct) : "-") + " | " +
           readable(m.steady_state_error) + " | " + readable(m.max_tail_error) + " | " +
           (m.diverged ? "yes" : "no") + " |\n";
  }
  return out;
}

}  // namespace sliderlab::report
