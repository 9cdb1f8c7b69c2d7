#include "sim/simulation.h"

#include <cmath>
#include <sstream>
#include <stdexcept>

#include "util/interrupt.h"

namespace sliderlab::sim {

Simulation::Simulation(SimulationSetup setup)
    : setup_(std::move(setup)),
      command_line_(setup_.delay_ticks),
      compensation_line_(setup_.delay_ticks) {
  if (!setup_.controller) throw std::invalid_argument("simulation: a controller is required");
  friction_ = setup_.friction.get();
  rig_ = std::make_unique<Rig>(setup_.rig, std::move(setup_.friction),
                               std::move(setup_.load_friction));
  ticks_total_ = planned_ticks(setup_.duration, setup_.rig.dt);
  setup_.controller->reset();
  // with a sensor the observer starts from the sensor's first reading (control(), tick 0):
  // it sees only measured signals
  if (setup_.observer && !setup_.sensor.enabled()) setup_.observer->reset(rig_->velocity());
  if (setup_.actuator.enabled())
    limiter_.emplace(setup_.actuator, setup_.rig.dt * setup_.sample_ratio);
  if (setup_.sensor.enabled())
    sensor_.emplace(setup_.sensor, setup_.rig.dt, setup_.rig.dt * setup_.sample_ratio);
  if (setup_.rig.spring.active()) anchor_.emplace(setup_.rig.spring);
}

long Simulation::planned_ticks(double duration, double dt) {
  return std::lround(duration / dt);
}

sim::TraceExtras Simulation::trace_extras(const SimulationSetup& setup) {
  return (setup.actuator.enabled() ? sim::kTraceLimiter : 0u) |
         (setup.sensor.enabled() ? sim::kTraceSensor : 0u) |
         (setup.rig.two_mass.active() ? sim::kTraceLoad : 0u) |
         (setup.rig.spring.active() ? sim::kTraceAnchor : 0u);
}

double Simulation::final_reference(sim::TrackedSignal tracked) const {
  const double t = static_cast<double>(ticks_total_ - 1) * setup_.rig.dt;
  return tracked == sim::TrackedSignal::position ? setup_.position_reference(t)
                                                 : setup_.velocity_reference(t);
}

bool Simulation::tick(sim::TraceSink& sink) {
  const double dt = setup_.rig.dt;
  const double t = static_cast<double>(tick_) * dt;
  sim::TraceRow row;
  row.t = t;
  row.p = rig_->position();
  row.v = rig_->velocity();
  row.r_p = setup_.position_reference(t);
  row.r_v = setup_.velocity_reference(t);
  row.d = setup_.disturbance(t);
  if (setup_.rig.two_mass.active()) {
    row.p_motor = rig_->motor_position();
    row.p_load = rig_->load_position();
  }
  if (anchor_) row.x_anchor = anchor_->anchor(t) + setup_.rig.spring.rest_length;

  control(row);
  const double f_hat = row.F_hat;
  row.u_delayed = command_line_.push(row.u);
  const double compensation = setup_.compensate ? f_hat : 0.0;
  const double compensation_delayed = compensation_line_.push(compensation);
  row.F_comp =
      setup_.placement == CompensationPlacement::command ? compensation_delayed : compensation;

  rig_->step(row.u_delayed + row.F_comp + row.d);
  row.F = rig_->last_friction();
  if (setup_.rig.two_mass.active()) {
    row.F_motor = rig_->last_motor_friction();
    row.F_load = rig_->last_load_friction();
    row.F = row.F_motor + row.F_load;
  }
  last_u_ = row.u;
  last_u_delayed_ = row.u_delayed;
  // a spring or a load adds force the stall verdict does not see: no verdict then
  const bool compliant = setup_.rig.spring.active() || setup_.rig.two_mass.active();
  sink.add(row, friction_ && !compliant ? friction_->breakaway(t) : 0.0);
  ++tick_;

  const double p = rig_->position();
  const double v = rig_->velocity();
  const double t_next = static_cast<double>(tick_) * dt;
  const bool finite = std::isfinite(p) && std::isfinite(v) && std::isfinite(row.u) &&
                      std::isfinite(row.F) && std::isfinite(f_hat);
  if (finite && std::abs(p) <= setup_.max_position && std::abs(v) <= setup_.max_velocity)
    return true;
  // the message is worded only once the run has left its bounds
  std::ostringstream why;
  if (!finite)
    why << "state became non-finite at t = " << t_next << " s";
  else if (std::abs(p) > setup_.max_position)
    why << "|p| = " << std::abs(p) << " m exceeded limits.max_position = " << setup_.max_position
        << " m at t = " << t_next << " s";
  else
    why << "|v| = " << std::abs(v) << " m/s exceeded limits.max_velocity = " << setup_.max_velocity
        << " m/s at t = " << t_next << " s";
  divergence_ = why.str();
  return false;
}

namespace {

// keeps every row and its break-away
class Collector : public sim::TraceSink {
 public:
  explicit Collector(RunResult& result) : result_(result) {}
  void add(const sim::TraceRow& row, double breakaway) override {
    result_.trace.rows.push_back(row);
    result_.breakaway.push_back(breakaway);
  }

 private:
  RunResult& result_;
};

}  // namespace

RunResult Simulation::run() && {
  RunResult result;
  result.trace.rows.reserve(static_cast<size_t>(ticks_total_) + 1);
  result.breakaway.reserve(static_cast<size_t>(ticks_total_) + 1);
  result.trace.extras = trace_extras(setup_);
  Collector collector(result);
  RunEnd end = std::move(*this).run(collector);
  result.diverged = end.diverged;
  result.divergence = std::move(end.divergence);
  return result;
}

RunEnd Simulation::run(sim::TraceSink& sink) && {
  RunEnd end;
  while (tick_ < ticks_total_) {
    util::throw_if_interrupted();
    const bool within_bounds = tick(sink);
    ++end.rows;
    if (!within_bounds) {
      end.diverged = true;
      end.divergence = divergence_;
      break;
    }
  }
  return end;
}

}  // namespace sliderlab::sim
