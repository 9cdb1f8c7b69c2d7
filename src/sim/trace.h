// The rows of one run as the simulation makes them: one row per controller tick, SI units.
//
// Row k holds the state measured at t_k and the forces that act over [t_k, t_k + dt),
// for k = 0 .. duration/dt - 1. The simulation hands each row to a TraceSink as it is made
// (report/ writes, measures and plots them): no sink need hold the whole run.
#pragma once

#include <array>
#include <string_view>
#include <utility>
#include <vector>

#include "util/enum_codec.h"

namespace sliderlab::sim {

// The error a run is measured on: r_p - p (position control) or r_v - v (velocity control).
enum class TrackedSignal { position, velocity };
constexpr std::array<util::EnumName<TrackedSignal>, 2> enum_names(TrackedSignal) {
  return {{{TrackedSignal::position, "position"}, {TrackedSignal::velocity, "velocity"}}};
}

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

}  // namespace sliderlab::sim
