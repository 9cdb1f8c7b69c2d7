// The fixed-step loop: references -> cascade (+ observer) -> delayed actuator -> rig.
//
// Tick k at t_k = k dt: measure (p, v); the observer advances over the last tick; the
// controller commands u_k; the actuator's delay line releases u_{k-N} (N = Td/dt) and
// the compensation F_hat (through the delay with the command, or straight at the
// actuator); the disturbance d(t_k) acts undelayed; the rig ticks with friction from
// its hook. Plant: M v' = u(t-Td) + F_hat(t-Td) - F(v) + d(t).
//
// Each tick's row goes to a sim::TraceSink with the friction's break-away at its t
// (trace writer, metrics, plot columns: see scenario/measured_run.h), so a run holds no more
// than its state whatever its length; run() without a sink collects the rows in memory.
#pragma once

#include <array>
#include <memory>
#include <optional>
#include <string>
#include <vector>

#include "control/cascade.h"
#include "control/delay_line.h"
#include "control/friction_estimator.h"
#include "sim/actuator_limits.h"
#include "sim/rig.h"
#include "sim/sensor.h"
#include "sim/signal.h"
#include "sim/spring.h"
#include "sim/trace.h"
#include "util/enum_codec.h"

namespace sliderlab::sim {

enum class CompensationPlacement {
  command,   // F_hat joins the command before the delay (thesis, Fig. 1.1)
  actuator,  // F_hat acts at the actuator, after the delay
};
constexpr std::array<util::EnumName<CompensationPlacement>, 2> enum_names(CompensationPlacement) {
  return {
      {{CompensationPlacement::command, "command"}, {CompensationPlacement::actuator, "actuator"}}};
}

enum class ObserverInput {
  delayed,    // u(t - Td), the modified observer (Fig. 3.6)
  undelayed,  // u(t), the original observer (Fig. 3.5)
};
constexpr std::array<util::EnumName<ObserverInput>, 2> enum_names(ObserverInput) {
  return {{{ObserverInput::delayed, "delayed"}, {ObserverInput::undelayed, "undelayed"}}};
}

struct SimulationSetup {
  RigParameters rig;
  int delay_ticks = 0;  // actuator's transport delay, ticks
  double duration = 0;  // s
  std::unique_ptr<friction::FrictionModel> friction;
  std::unique_ptr<friction::FrictionModel> load_friction;  // a two-mass rig's load (rig.two_mass)
  std::unique_ptr<control::ForceController> controller;
  std::unique_ptr<control::FrictionEstimator> observer;  // null: no estimate
  bool compensate = true;  // apply F_hat (an observer without compensation only watches)
  CompensationPlacement placement = CompensationPlacement::command;
  ObserverInput observer_input = ObserverInput::delayed;
  Signal position_reference;
  Signal velocity_reference;
  Signal disturbance;
  double max_position = 1e3;  // |p| beyond this counts as divergence, m
  double max_velocity = 1e3;  // m/s
  // a real servo's parts, each off by default: the controller and the observer run every
  // sample_ratio ticks (their outputs held between), read the sensor, and command
  // through the limiter
  int sample_ratio = 1;  // controller sample time / dt
  ActuatorLimitSpec actuator;
  SensorSpec sensor;
};

// How a streamed run ended.
struct RunEnd {
  bool diverged = false;
  std::string divergence;  // what left its bound, and when
  long rows = 0;           // rows given to the sink
};

// A run held in memory (tests, small tools): every row with the rig friction's break-away
// force at its t.
struct RunResult {
  sim::Trace trace;
  std::vector<double> breakaway;  // N, one per row
  bool diverged = false;
  std::string divergence;  // what left its bound, and when
};

class Simulation {
 public:
  explicit Simulation(SimulationSetup setup);
  // The whole run, once: a simulation is used up by it (call on an rvalue,
  // `Simulation(setup).run()`), so no run can start from a finished state.
  RunResult run() &&;
  // The same run, each row handed to sink as it is made.
  RunEnd run(sim::TraceSink& sink) &&;
  // one tick; returns false once diverged (the row of the failing tick is recorded)
  bool tick(sim::TraceSink& sink);
  long ticks_total() const { return ticks_total_; }
  double dt() const { return setup_.rig.dt; }  // s
  // the tracked reference at the last planned row's t (what a full run's last row holds)
  double final_reference(sim::TrackedSignal tracked) const;
  // rows of a run of duration s at step dt s
  static long planned_ticks(double duration, double dt);
  // the trace's optional column groups the setup's servo parts add (none by default)
  static sim::TraceExtras trace_extras(const SimulationSetup& setup);

 private:
  SimulationSetup setup_;
  std::unique_ptr<Rig> rig_;
  const friction::FrictionModel* friction_ = nullptr;  // owned by rig_
  control::DelayLine command_line_;
  control::DelayLine compensation_line_;
  long tick_ = 0;
  long ticks_total_ = 0;
  double last_u_ = 0;          // u_{k-1}
  double last_u_delayed_ = 0;  // u_{k-1-N}
  std::string divergence_;
  // ---- the servo's parts (sim/servo_tick.cc) ----
  struct Held {
    double u = 0, v_ref = 0, f_hat = 0, a_hat = 0, limiter_in = 0, limiter_out = 0;
    double observer_input = 0;  // sum of the observer's input over the sample's ticks, N
    int observer_ticks = 0;
  };
  // the controller's part of the tick: at a sample measure, observe, command, limit; the
  // held values otherwise
  void control(sim::TraceRow& row);
  std::optional<ActuatorLimiter> limiter_;
  std::optional<Sensor> sensor_;
  std::optional<Spring> anchor_;  // the anchor spring's, for the trace's x_anchor
  Held held_;
};

}  // namespace sliderlab::sim
