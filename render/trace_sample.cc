#include "render/trace_sample.h"

#include <algorithm>
#include <array>

namespace sliderlab::render {
namespace {

constexpr std::array<double report::TraceRow::*, 13> kFields = {
    &report::TraceRow::t,     &report::TraceRow::r_p,       &report::TraceRow::r_v,
    &report::TraceRow::v_ref, &report::TraceRow::p,         &report::TraceRow::v,
    &report::TraceRow::u,     &report::TraceRow::u_delayed, &report::TraceRow::F,
    &report::TraceRow::F_hat, &report::TraceRow::a_hat,     &report::TraceRow::d,
    &report::TraceRow::F_comp};
static_assert(kFields.size() == report::kTraceColumns.size(), "interpolate every column");

}  // namespace

report::TraceRow sample_at(const report::Trace& trace, double t) {
  const auto& rows = trace.rows;
  if (t <= rows.front().t) return rows.front();
  if (t >= rows.back().t) return rows.back();
  const auto after =
      std::upper_bound(rows.begin(), rows.end(), t,
                       [](double time, const report::TraceRow& row) { return time < row.t; });
  const report::TraceRow& b = *after;
  const report::TraceRow& a = *(after - 1);
  const double weight = (t - a.t) / (b.t - a.t);
  report::TraceRow row;
  for (const auto field : kFields) row.*field = a.*field + weight * (b.*field - a.*field);
  row.t = t;
  return row;
}

}  // namespace sliderlab::render
