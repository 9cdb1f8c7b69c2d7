// Tracking metrics of one run, on the error e = r_p - p (position control) or
// e = r_v - v (velocity control).
//
//   iae, ise            integral of |e| and e^2 over the run (rectangle rule, per tick)
//   settling_time_2pct  end of the last excursion outside 2 % of the final reference
//                       (empty when the run never settles)
//   overshoot_pct       largest excursion past the final reference, % of it (>= 0)
// Both need a final reference: one that is non-zero and constant over the last 10 % of
// the run (a step); for other references they are empty.
//   steady_state_error  mean |e| over the last 10 % of the run
//   max_tail_error      max |e| over the last 10 % of the run
//   steady_state_error_delayed  mean |r(t - Td) - y(t)| over the last 10 %: the error
//                       against the reference delayed by the plant's transport delay,
//                       which is what a delay-free design (T = T0 e^{-Td s}) can null
#pragma once

#include <array>
#include <optional>
#include <string>

#include "report/trace.h"
#include "util/enum_codec.h"

namespace sliderlab::report {

enum class TrackedSignal { position, velocity };
constexpr std::array<util::EnumName<TrackedSignal>, 2> enum_names(TrackedSignal) {
  return {{{TrackedSignal::position, "position"}, {TrackedSignal::velocity, "velocity"}}};
}

struct Metrics {
  TrackedSignal tracked = TrackedSignal::position;
  double iae = 0;
  double ise = 0;
  std::optional<double> settling_time_2pct;
  std::optional<double> overshoot_pct;
  double steady_state_error = 0;
  double max_tail_error = 0;
  double steady_state_error_delayed = 0;
  double final_error = 0;
  bool diverged = false;
  std::string divergence;
  double duration = 0;
};

// reference_delay: Td, s, for steady_state_error_delayed
Metrics compute_metrics(const Trace& trace, TrackedSignal tracked, double reference_delay = 0);
std::string metrics_json(const Metrics& metrics);  // one JSON object, keys as above

}  // namespace sliderlab::report
