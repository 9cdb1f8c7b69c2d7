#include "render/trace_sample.h"

#include <algorithm>
#include <array>

namespace sliderlab::render {
namespace {

using sim::TraceRow;

constexpr std::array<double TraceRow::*, 6> kStates = {
    &TraceRow::r_p, &TraceRow::r_v, &TraceRow::v_ref, &TraceRow::p, &TraceRow::v, &TraceRow::t};
// the rig's optional positions (the drawn load and anchor) are states too
constexpr std::array<double TraceRow::*, 3> kExtraStates = {&TraceRow::p_motor, &TraceRow::p_load,
                                                            &TraceRow::x_anchor};
constexpr std::array<double TraceRow::*, 7> kForces = {
    &TraceRow::u,     &TraceRow::u_delayed, &TraceRow::F,     &TraceRow::F_hat,
    &TraceRow::a_hat, &TraceRow::d,         &TraceRow::F_comp};
static_assert(kStates.size() + kForces.size() == sim::kTraceColumns.size(),
              "every column is a state or a force");

// A frame time computed as start + k·step may miss a row's time by rounding.
constexpr double kOnRow = 1e-9;  // of the tick

}  // namespace

bool is_held(double TraceRow::*field) {
  return std::find(kForces.begin(), kForces.end(), field) != kForces.end();
}

TraceRow sample_at(const sim::Trace& trace, double t) {
  const auto& rows = trace.rows;
  if (t <= rows.front().t) return rows.front();
  if (t >= rows.back().t) return rows.back();
  auto after = std::upper_bound(rows.begin(), rows.end(), t,
                                [](double time, const TraceRow& row) { return time < row.t; });
  if (after != rows.end() && after->t - t <= kOnRow * (after->t - (after - 1)->t)) {
    if (after + 1 == rows.end()) return *after;
    ++after;  // t is on the row `after` (up to rounding): read that row
  }
  const TraceRow& b = *after;
  const TraceRow& a = *(after - 1);
  const double weight = std::max(0.0, (t - a.t) / (b.t - a.t));
  TraceRow row = a;  // the forces over [a.t, b.t)
  for (const auto field : kStates) row.*field = a.*field + weight * (b.*field - a.*field);
  for (const auto field : kExtraStates) row.*field = a.*field + weight * (b.*field - a.*field);
  row.t = t;
  return row;
}

}  // namespace sliderlab::render
