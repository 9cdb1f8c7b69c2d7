#include "sim/benchmark_quantities.h"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <nlohmann/json.hpp>

#include "util/decimal.h"

namespace sliderlab::sim {

namespace {

// the shares of the break-away force between which the pre-sliding secant is taken
constexpr double kPreslidingLow = 0.005, kPreslidingHigh = 0.01;

// p where |F| reached level between the previous row and this one (nullopt: it did not)
std::optional<double> crossing(double level, double f0, double p0, double f1, double p1) {
  if (!(std::abs(f0) < level && std::abs(f1) >= level)) return std::nullopt;
  return p0 + (p1 - p0) * (level - std::abs(f0)) / (std::abs(f1) - std::abs(f0));
}

}  // namespace

BenchmarkWatch::BenchmarkWatch(const BenchmarkSpec& spec, const SpringSpec& spring, double dt)
    : spec_(spec), spring_(spring), dt_(dt) {
  q_.kind = spec.kind;
}

void BenchmarkWatch::add(const sim::TraceRow& row, double breakaway) {
  if (first_) {
    p0_ = p_low_ = p_high_ = row.p;
    f_low_ = f_high_ = row.F;
  } else {
    q_.friction_work += previous_F_ * (row.p - previous_p_);
  }
  const double threshold = spec_.slip_speed;
  if (!first_ && !slipping_ && row.v > threshold && previous_v_ <= threshold) {
    // the crossing between the rows, linearly
    const double t =
        previous_t_ + (row.t - previous_t_) * (threshold - previous_v_) / (row.v - previous_v_);
    if (q_.slips == 0) {
      first_slip_ = t;
      q_.breakaway_force = std::max(peak_abs_friction_, std::abs(row.F));
      q_.breakaway_time = std::abs(row.F) > peak_abs_friction_ ? row.t : peak_abs_friction_t_;
    }
    ++q_.slips;
    last_slip_ = t;
    slip_started_ = t;
    slipping_ = true;
  } else if (slipping_ && row.v <= threshold) {
    slip_total_ += row.t - slip_started_;
    ++slips_ended_;
    slipping_ = false;
  }
  if (q_.slips == 0 && std::abs(row.F) > peak_abs_friction_) {
    peak_abs_friction_ = std::abs(row.F);
    peak_abs_friction_t_ = row.t;
  }
  if (q_.slips > 0) q_.min_friction = std::min(q_.min_friction.value_or(row.F), row.F);
  q_.peak_friction = first_ ? row.F : std::max(q_.peak_friction, row.F);
  q_.peak_slip_speed = first_ ? row.v : std::max(q_.peak_slip_speed, row.v);
  if (spring_.active()) {
    const double pull = spring_.force(row.p, row.v, row.t, dt_);
    q_.peak_spring_force = first_ ? pull : std::max(q_.peak_spring_force, pull);
  }
  if (!first_ && !q_.presliding_stiffness && breakaway > 0) {
    const double low = kPreslidingLow * breakaway, high = kPreslidingHigh * breakaway;
    if (!loading_p_) loading_p_ = crossing(low, previous_F_, previous_p_, row.F, row.p);
    const auto p_high = crossing(high, previous_F_, previous_p_, row.F, row.p);
    if (loading_p_ && p_high && *p_high != *loading_p_)
      q_.presliding_stiffness = std::copysign(high - low, row.F) / (*p_high - *loading_p_);
  }
  p_low_ = std::min(p_low_, row.p);
  p_high_ = std::max(p_high_, row.p);
  f_low_ = std::min(f_low_, row.F);
  f_high_ = std::max(f_high_, row.F);
  q_.displacement_range = p_high_ - p_low_;
  q_.friction_range = f_high_ - f_low_;
  if (q_.slips >= 2) q_.period = (last_slip_ - first_slip_) / static_cast<double>(q_.slips - 1);
  if (slips_ended_ > 0) q_.slip_time = slip_total_ / static_cast<double>(slips_ended_);
  previous_t_ = row.t;
  previous_v_ = row.v;
  previous_p_ = row.p;
  previous_F_ = row.F;
  first_ = false;
}

namespace {

std::string number(const std::optional<double>& x, const char* unit) {
  if (!x) return "-";
  char buffer[48];
  std::snprintf(buffer, sizeof buffer, "%.5g %s", *x, unit);
  return buffer;
}

}  // namespace

std::string benchmark_summary(const BenchmarkQuantities& q) {
  std::string out;
  switch (q.kind) {
    case BenchmarkKind::stick_slip:
      out += "  stick-slip: " + std::to_string(q.slips) + " slips, period " +
             number(q.period, "s") + ", slip time " + number(q.slip_time, "s") + "\n";
      out += "  friction peak " + number(q.peak_friction, "N") + ", minimum " +
             number(q.min_friction, "N") + "; peak slip speed " + number(q.peak_slip_speed, "m/s") +
             "; peak spring force " + number(q.peak_spring_force, "N") + "\n";
      break;
    case BenchmarkKind::breakaway:
      out += "  break-away: force " + number(q.breakaway_force, "N") +
             " at t = " + number(q.breakaway_time, "s") + "\n";
      break;
    case BenchmarkKind::presliding:
      out += "  pre-sliding: stiffness " + number(q.presliding_stiffness, "N/m") +
             ", displacement range " + number(q.displacement_range, "m") + ", friction range " +
             number(q.friction_range, "N") + ", friction work " + number(q.friction_work, "J") +
             "\n";
      break;
    case BenchmarkKind::none:
      break;
  }
  return out;
}

std::vector<BenchmarkValue> benchmark_values(const BenchmarkQuantities& q) {
  switch (q.kind) {
    case BenchmarkKind::stick_slip:
      return {{"slips", static_cast<double>(q.slips), true},
              {"period", q.period},
              {"slip_time", q.slip_time},
              {"peak_friction", q.peak_friction},
              {"min_friction", q.min_friction},
              {"peak_slip_speed", q.peak_slip_speed},
              {"peak_spring_force", q.peak_spring_force}};
    case BenchmarkKind::breakaway:
      return {{"breakaway_force", q.breakaway_force}, {"breakaway_time", q.breakaway_time}};
    case BenchmarkKind::presliding:
      return {{"presliding_stiffness", q.presliding_stiffness},
              {"displacement_range", q.displacement_range},
              {"friction_range", q.friction_range},
              {"friction_work", q.friction_work}};
    case BenchmarkKind::none:
      break;
  }
  return {};
}

namespace {

BenchmarkQuantities none_of(BenchmarkKind kind) {
  BenchmarkQuantities q;
  q.kind = kind;
  return q;
}

}  // namespace

std::vector<std::string> benchmark_columns(BenchmarkKind kind) {
  std::vector<std::string> columns;
  for (const BenchmarkValue& value : benchmark_values(none_of(kind)))
    columns.push_back("benchmark_" + value.name);
  return columns;
}

std::vector<std::string> benchmark_cells(const BenchmarkQuantities& q) {
  std::vector<std::string> cells;
  for (const BenchmarkValue& value : benchmark_values(q))
    cells.push_back(value.value ? util::shortest_decimal(*value.value) : "");
  return cells;
}

std::string with_benchmark(const std::string& metrics_json, const BenchmarkQuantities& q) {
  using json = nlohmann::ordered_json;
  json b;
  b["kind"] = util::enum_name(q.kind);
  for (const BenchmarkValue& value : benchmark_values(q)) {
    if (!value.value)
      b[value.name] = nullptr;
    else if (value.integer)
      b[value.name] = std::lround(*value.value);
    else
      b[value.name] = *value.value;
  }
  json j = json::parse(metrics_json);
  j["benchmark"] = b;
  return j.dump(2) + "\n";
}

}  // namespace sliderlab::sim
