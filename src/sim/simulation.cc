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
  rig_ = std::make_unique<Rig>(setup_.rig, std::move(setup_.friction));
  ticks_total_ = std::lround(setup_.duration / setup_.rig.dt);
  setup_.controller->reset();
  if (setup_.observer) setup_.observer->reset(rig_->velocity());
}

bool Simulation::tick(report::Trace& trace) {
  const double dt = setup_.rig.dt;
  const double t = static_cast<double>(tick_) * dt;
  report::TraceRow row;
  row.t = t;
  row.p = rig_->position();
  row.v = rig_->velocity();
  row.r_p = setup_.position_reference(t);
  row.r_v = setup_.velocity_reference(t);
  row.d = setup_.disturbance(t);

  if (setup_.observer && tick_ > 0) {
    const bool delayed = setup_.observer_input == ObserverInput::delayed;
    setup_.observer->update(row.v, delayed ? last_u_delayed_ : last_u_);
  }
  const double f_hat = setup_.observer ? setup_.observer->f_hat() : 0.0;
  row.a_hat = setup_.observer ? setup_.observer->a_hat() : 0.0;
  row.F_hat = f_hat;

  row.u = setup_.controller->command({t, row.p, row.v, row.r_p, row.r_v});
  row.v_ref = setup_.controller->velocity_reference();
  row.u_delayed = command_line_.push(row.u);
  const double compensation = setup_.compensate ? f_hat : 0.0;
  const double compensation_delayed = compensation_line_.push(compensation);
  row.F_comp =
      setup_.placement == CompensationPlacement::command ? compensation_delayed : compensation;

  rig_->step(row.u_delayed + row.F_comp + row.d);
  row.F = rig_->last_friction();
  last_u_ = row.u;
  last_u_delayed_ = row.u_delayed;
  trace.rows.push_back(row);
  breakaway_.push_back(friction_ ? friction_->breakaway(t) : 0.0);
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

report::Metrics measure(const RunResult& run, report::TrackedSignal tracked,
                        double reference_delay) {
  report::Metrics m = report::compute_metrics(run.trace, tracked, reference_delay, run.breakaway);
  m.diverged = run.diverged;
  m.divergence = run.divergence;
  return m;
}

RunResult Simulation::run() && {
  RunResult result;
  result.trace.rows.reserve(static_cast<size_t>(ticks_total_) + 1);
  breakaway_.reserve(static_cast<size_t>(ticks_total_) + 1);
  while (tick_ < ticks_total_) {
    util::throw_if_interrupted();
    if (!tick(result.trace)) {
      result.diverged = true;
      result.divergence = divergence_;
      break;
    }
  }
  result.breakaway = std::move(breakaway_);
  return result;
}

}  // namespace sliderlab::sim
