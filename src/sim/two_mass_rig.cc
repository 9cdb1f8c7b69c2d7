#include "sim/two_mass_rig.h"

#include <cmath>
#include <cstdio>
#include <string>

#include "util/field_error.h"

namespace sliderlab::sim {

void check_two_mass(const TwoMassSpec& spec, double motor_mass, double dt) {
  if (!spec.active()) return;
  if (!(spec.load_mass > 0) || !std::isfinite(spec.load_mass))
    throw util::FieldError("mass", "must be > 0 and finite (0: no load body)");
  if (!(spec.stiffness > 0) || !std::isfinite(spec.stiffness))
    throw util::FieldError("stiffness", "must be > 0 and finite with a load body");
  if (!(spec.damping >= 0) || !std::isfinite(spec.damping))
    throw util::FieldError("damping", "must be >= 0 and finite");
  const double w = resonance(spec, motor_mass);
  if (w * dt < 2) return;
  char text[160];
  std::snprintf(text, sizeof text,
                "resonance %.4g rad/s is too fast for dt = %g s (needs w_r dt < 2: lower the "
                "stiffness or dt)",
                w, dt);
  throw util::FieldError("stiffness", text);
}

double coupling_force(const TwoMassSpec& spec, double x_motor, double v_motor, double x_load,
                      double v_load) {
  return spec.stiffness * (x_load - x_motor) + spec.damping * (v_load - v_motor);
}

double resonance(const TwoMassSpec& spec, double motor_mass) {
  return std::sqrt(spec.stiffness * (1 / motor_mass + 1 / spec.load_mass));
}

double anti_resonance(const TwoMassSpec& spec) {
  return std::sqrt(spec.stiffness / spec.load_mass);
}

}  // namespace sliderlab::sim
