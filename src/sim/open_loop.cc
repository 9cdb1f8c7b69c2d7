#include "sim/open_loop.h"

#include <cmath>
#include <stdexcept>

namespace sliderlab::sim {

OpenLoopDrive::OpenLoopDrive(DriveSpec spec) : spec_(std::move(spec)) {
  if (spec_.signal != "constant" && spec_.signal != "ramp" && spec_.signal != "sine")
    throw std::invalid_argument("unknown drive signal '" + spec_.signal + "' (" + signals() + ")");
}

double OpenLoopDrive::force(double t) const {
  const double tau = t - spec_.start;
  if (tau < 0) return 0.0;
  if (spec_.signal == "ramp") return spec_.amplitude + spec_.rate * tau;
  if (spec_.signal == "sine") return spec_.amplitude * std::sin(spec_.frequency * tau);
  return spec_.amplitude;
}

}  // namespace sliderlab::sim
