#include "sim/sensor.h"

#include <cmath>
#include <numbers>

namespace sliderlab::sim {

bool SensorSpec::enabled() const {
  return resolution > 0 || noise > 0 || delay > 0 || velocity != VelocitySource::truth;
}

double GaussianSource::uniform_open() {
  // the top 53 bits, shifted by one so that log() never sees 0
  return (static_cast<double>(engine_() >> 11) + 1.0) * 0x1.0p-53;
}

// Box-Muller: two uniforms give two independent N(0, 1); log, sin and cos are libm's, as
// every other function of the run is (the golden traces pin one toolchain)
double GaussianSource::next() {
  if (has_spare_) {
    has_spare_ = false;
    return spare_;
  }
  const double radius = std::sqrt(-2.0 * std::log(uniform_open()));
  const double angle = 2.0 * std::numbers::pi * uniform_open();
  spare_ = radius * std::sin(angle);
  has_spare_ = true;
  return radius * std::cos(angle);
}

Sensor::Sensor(const SensorSpec& spec, double dt, double sample_time)
    : spec_(spec),
      sample_time_(sample_time),
      delay_ticks_(static_cast<int>(std::lround(spec.delay / dt))),
      p_line_(delay_ticks_),
      v_line_(delay_ticks_),
      noise_(spec.seed) {
  if (spec.velocity == VelocitySource::filtered)
    filter_pole_ = std::exp(-2.0 * std::numbers::pi * spec.velocity_cutoff * sample_time);
}

double Sensor::grid(double p) const {
  return spec_.resolution > 0 ? spec_.resolution * std::round(p / spec_.resolution) : p;
}

Reading Sensor::tick(double p, double v, bool sample) {
  if (!primed_) {
    // before the run the body sat at its initial state: the delay line holds it
    for (int i = 0; i < delay_ticks_; ++i) {
      p_line_.push(p);
      v_line_.push(v);
    }
  }
  const double p_seen = p_line_.push(p);
  const double v_seen = v_line_.push(v);
  if (!sample) return last_;
  const double p_meas = grid(spec_.noise > 0 ? p_seen + spec_.noise * noise_.next() : p_seen);
  const double difference = primed_ ? (p_meas - last_.p) / sample_time_ : 0.0;
  Reading now{p_meas, v_seen};
  if (spec_.velocity == VelocitySource::difference) now.v = difference;
  if (spec_.velocity == VelocitySource::filtered)
    now.v = filter_pole_ * last_.v + (1.0 - filter_pole_) * difference;
  primed_ = true;
  last_ = now;
  return now;
}

}  // namespace sliderlab::sim
