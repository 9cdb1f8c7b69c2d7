// The quantities a reader of the friction literature checks in its classic experiments,
// measured from a run's rows as they are made (a trace sink, nothing kept per row):
//
//   rows -> [benchmark watch] -> stick-slip period, peak and minimum friction, peak slip
//                                speed; break-away force and time; pre-sliding stiffness
//
//   stick_slip  (Canudas de Wit et al. 1995: a spring pulled at constant speed)
//     a slip starts when v rises above slip_speed (the crossing time interpolated between
//     rows) and ends when it falls back; period: the mean time between slip starts after
//     the first; peak friction: the largest F; minimum friction: the smallest F after the
//     first slip starts (the cycles, not the first loading); peak slip speed: the largest v.
//   breakaway   (a force ramp): the largest |F| up to the first slip start and its t.
//   presliding  (an oscillating force below break-away): the stiffness dF/dx on the first
//     loading, the secant between the points where |F| reaches 0.5 % and 1 % of the
//     break-away force (p interpolated between rows); a difference, so a bristle damper's
//     constant share of F under a slow steady loading cancels. For LuGre it is
//     0.9925 sigma0 (z = z_ss (1 - e^{-x/z_ss}), z_ss = F_s/sigma0). Also the ranges of p
//     and F, and the friction's work sum F_k (p_{k+1} - p_k) (> 0: a hysteresis loop).
//     The break-away force comes with the rows (0 on a compliant rig: no stiffness then).
// The spring force k (x_a + L - p) + c (v_a - v) is the one the rig applied when the
// spring pulls the body the trace's p is on (a one-mass rig).
#pragma once

#include <array>
#include <optional>
#include <string>
#include <vector>

#include "sim/spring.h"
#include "sim/trace.h"
#include "util/enum_codec.h"

namespace sliderlab::sim {

enum class BenchmarkKind { none, stick_slip, breakaway, presliding };
constexpr std::array<util::EnumName<BenchmarkKind>, 4> enum_names(BenchmarkKind) {
  using enum BenchmarkKind;
  return {{{none, "none"},
           {stick_slip, "stick_slip"},
           {breakaway, "breakaway"},
           {presliding, "presliding"}}};
}

struct BenchmarkSpec {
  BenchmarkKind kind = BenchmarkKind::none;
  double slip_speed = 0.01;  // m/s, > 0: above it the body slips
};

struct BenchmarkQuantities {
  BenchmarkKind kind = BenchmarkKind::none;
  // stick-slip
  long slips = 0;                      // slip starts seen
  std::optional<double> period;        // s, with two slips or more
  std::optional<double> slip_time;     // mean slip duration, s, with a finished slip
  double peak_friction = 0;            // N
  std::optional<double> min_friction;  // N, after the first slip start
  double peak_slip_speed = 0;          // m/s
  double peak_spring_force = 0;        // N
  // break-away
  std::optional<double> breakaway_force;  // N, once a slip started
  std::optional<double> breakaway_time;   // s
  // pre-sliding
  std::optional<double> presliding_stiffness;  // N/m
  double displacement_range = 0;               // m
  double friction_range = 0;                   // N
  double friction_work = 0;                    // J
};

class BenchmarkWatch final : public sim::TraceSink {
 public:
  // spring: the rig's; dt: the tick, s
  BenchmarkWatch(const BenchmarkSpec& spec, const SpringSpec& spring, double dt);
  void add(const sim::TraceRow& row, double breakaway) override;
  const BenchmarkQuantities& quantities() const { return q_; }

 private:
  BenchmarkSpec spec_;
  Spring spring_;
  double dt_;
  BenchmarkQuantities q_;
  bool first_ = true, slipping_ = false;
  double previous_t_ = 0, previous_v_ = 0, previous_p_ = 0, previous_F_ = 0;
  double p0_ = 0, first_slip_ = 0, last_slip_ = 0, slip_started_ = 0, slip_total_ = 0;
  long slips_ended_ = 0;
  double peak_abs_friction_ = 0, peak_abs_friction_t_ = 0;
  std::optional<double> loading_p_;  // p where |F| reached the lower pre-sliding level
  double p_low_ = 0, p_high_ = 0, f_low_ = 0, f_high_ = 0;
};

// the quantities of q's kind as printed by `sliderlab run`: lines, each indented, each
// ending in '\n'
std::string benchmark_summary(const BenchmarkQuantities& q);
// one quantity of a kind, by the name metrics.json gives it (nullopt: not reached)
struct BenchmarkValue {
  std::string name;
  std::optional<double> value;
  bool integer = false;  // a count
};
// q's quantities of its kind, in print order
std::vector<BenchmarkValue> benchmark_values(const BenchmarkQuantities& q);
// the kind's quantities as table columns, "benchmark_<name>" (none: no column), and q's
// cells for them: shortest round-trip decimals, "" for a quantity not reached
std::vector<std::string> benchmark_columns(BenchmarkKind kind);
std::vector<std::string> benchmark_cells(const BenchmarkQuantities& q);
// a metrics JSON object (report::metrics_json) with the quantities of q's kind added as
// its "benchmark" member (null for a quantity not reached)
std::string with_benchmark(const std::string& metrics_json, const BenchmarkQuantities& q);

}  // namespace sliderlab::sim
