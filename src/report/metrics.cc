#include "report/metrics.h"

#include <cmath>
#include <nlohmann/json.hpp>

namespace sliderlab::report {

Metrics compute_metrics(const Trace& trace, TrackedSignal tracked, double reference_delay) {
  Metrics m;
  m.tracked = tracked;
  const auto& rows = trace.rows;
  if (rows.empty()) return m;
  const bool position = tracked == TrackedSignal::position;
  const auto reference = [&](const TraceRow& r) { return position ? r.r_p : r.r_v; };
  const auto output = [&](const TraceRow& r) { return position ? r.p : r.v; };
  const auto error = [&](const TraceRow& r) { return reference(r) - output(r); };

  for (size_t i = 0; i + 1 < rows.size(); ++i) {
    const double e = error(rows[i]);
    const double dt = rows[i + 1].t - rows[i].t;
    m.iae += std::abs(e) * dt;
    m.ise += e * e * dt;
  }
  m.duration = rows.back().t - rows.front().t;
  m.final_error = error(rows.back());

  const double final_reference = reference(rows.back());
  const double tail_start = rows.back().t - 0.1 * m.duration;
  bool constant_tail = true;
  for (const TraceRow& r : rows)
    if (r.t >= tail_start && reference(r) != final_reference) constant_tail = false;
  if (final_reference != 0.0 && constant_tail) {
    const double band = 0.02 * std::abs(final_reference);
    long last_outside = -1;
    for (size_t i = 0; i < rows.size(); ++i)
      if (std::abs(error(rows[i])) > band) last_outside = static_cast<long>(i);
    if (last_outside < 0)
      m.settling_time_2pct = rows.front().t;
    else if (static_cast<size_t>(last_outside) + 1 < rows.size())
      m.settling_time_2pct = rows[static_cast<size_t>(last_outside) + 1].t;
    double worst = 0;
    for (const TraceRow& r : rows)
      worst = std::max(worst, (output(r) - final_reference) * (final_reference > 0 ? 1 : -1));
    m.overshoot_pct = 100.0 * worst / std::abs(final_reference);
  }

  double sum = 0;
  double sum_delayed = 0;
  size_t count = 0;
  // rows are evenly spaced: the delayed reference is the row Td earlier
  const double dt = rows.size() > 1 ? rows[1].t - rows[0].t : 1.0;
  const long lag = std::lround(reference_delay / dt);
  for (size_t i = 0; i < rows.size(); ++i) {
    const TraceRow& r = rows[i];
    if (r.t < tail_start) continue;
    const double e = std::abs(error(r));
    sum += e;
    ++count;
    m.max_tail_error = std::max(m.max_tail_error, e);
    const long j = static_cast<long>(i) - lag;
    const double delayed_reference = j >= 0 ? reference(rows[static_cast<size_t>(j)]) : 0.0;
    sum_delayed += std::abs(delayed_reference - output(r));
  }
  m.steady_state_error = count ? sum / static_cast<double>(count) : 0.0;
  m.steady_state_error_delayed = count ? sum_delayed / static_cast<double>(count) : 0.0;
  return m;
}

std::string metrics_json(const Metrics& m) {
  nlohmann::ordered_json j;
  j["tracked"] = util::enum_name(m.tracked);
  j["iae"] = m.iae;
  j["ise"] = m.ise;
  j["settling_time_2pct"] =
      m.settling_time_2pct ? nlohmann::ordered_json(*m.settling_time_2pct) : nullptr;
  j["overshoot_pct"] = m.overshoot_pct ? nlohmann::ordered_json(*m.overshoot_pct) : nullptr;
  j["steady_state_error"] = m.steady_state_error;
  j["max_tail_error"] = m.max_tail_error;
  j["steady_state_error_delayed"] = m.steady_state_error_delayed;
  j["final_error"] = m.final_error;
  j["duration"] = m.duration;
  j["diverged"] = m.diverged;
  if (m.diverged) j["divergence"] = m.divergence;
  return j.dump(2) + "\n";
}

}  // namespace sliderlab::report
