// The controller's part of a Simulation tick (sim/simulation.h): sensor, sampling, the
// observer, the cascade and the actuator limiter.
//
//   true (p, v) -> [sensor] -> (p_meas, v_meas) -> at a sample: observer, cascade ->
//   u + F_hat -> [limiter] -> u (held until the next sample)
//
// With every part off (sample ratio 1, no sensor, no limiter) it is the thesis' loop,
// operation for operation, so the thesis scenarios keep their bytes.
#include "sim/simulation.h"

namespace sliderlab::sim {

void Simulation::control(sim::TraceRow& row) {
  const bool delayed = setup_.observer_input == ObserverInput::delayed;
  const double observer_input = delayed ? last_u_delayed_ : last_u_;
  if (tick_ > 0) {
    // the observer integrates its input over the sample: the mean over its ticks
    held_.observer_input =
        held_.observer_ticks == 0 ? observer_input : held_.observer_input + observer_input;
    ++held_.observer_ticks;
  }
  const Reading measured = sensor_ ? sensor_->tick(row.p, row.v, tick_ % setup_.sample_ratio == 0)
                                   : Reading{row.p, row.v};
  if (sensor_) {
    row.p_meas = measured.p;
    row.v_meas = measured.v;
  }
  if (tick_ % setup_.sample_ratio == 0) {
    control::FrictionEstimator* observer = setup_.observer.get();
    // with a sensor the observer starts from its first measured velocity, not the true one
    if (observer && tick_ == 0 && sensor_) observer->reset(measured.v);
    if (observer && tick_ > 0) {
      const double mean = held_.observer_ticks == 1 ? held_.observer_input
                                                    : held_.observer_input / held_.observer_ticks;
      observer->update(measured.v, mean);
    }
    held_.observer_ticks = 0;
    held_.f_hat = observer ? observer->f_hat() : 0.0;
    held_.a_hat = observer ? observer->a_hat() : 0.0;
    held_.u = setup_.controller->command({row.t, measured.p, measured.v, row.r_p, row.r_v});
    held_.v_ref = setup_.controller->velocity_reference();
    if (limiter_) {
      // the drive limits u + F_hat where F_hat joins the command
      const bool joins = setup_.compensate && setup_.placement == CompensationPlacement::command;
      const double share = joins ? held_.f_hat : 0.0;
      held_.limiter_in = held_.u + share;
      held_.limiter_out = limiter_->limit(held_.limiter_in);
      if (held_.limiter_out != held_.limiter_in) {
        held_.u = held_.limiter_out - share;
        if (setup_.actuator.anti_windup) setup_.controller->condition(held_.u);
      }
    }
  }
  row.F_hat = held_.f_hat;
  row.a_hat = held_.a_hat;
  row.u = held_.u;
  row.v_ref = held_.v_ref;
  row.limiter_in = held_.limiter_in;
  row.limiter_out = held_.limiter_out;
}

}  // namespace sliderlab::sim
