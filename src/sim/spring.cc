#include "sim/spring.h"

#include <cmath>

#include "util/field_error.h"

namespace sliderlab::sim {

Spring::Spring(const SpringSpec& spec) : spec_(spec), anchor_(spec.anchor) {
  if (!(spec.stiffness >= 0) || !std::isfinite(spec.stiffness))
    throw util::FieldError("stiffness", "must be >= 0 and finite");
  if (!(spec.damping >= 0) || !std::isfinite(spec.damping))
    throw util::FieldError("damping", "must be >= 0 and finite");
  if (!std::isfinite(spec.rest_length)) throw util::FieldError("rest_length", "must be finite");
}

double Spring::force(double x, double v, double t, double dt) const {
  const double anchor_now = anchor_(t);
  const double anchor_velocity = (anchor_(t + dt) - anchor_now) / dt;
  return spec_.stiffness * (anchor_now + spec_.rest_length - x) +
         spec_.damping * (anchor_velocity - v);
}

}  // namespace sliderlab::sim
