#include "sim/open_loop.h"

#include <cmath>

namespace sliderlab::sim {

double OpenLoopDrive::force(double t) const {
  const double tau = t - spec_.start;
  if (tau < 0) return 0.0;
  switch (spec_.signal) {
    case DriveSignal::constant:
      return spec_.amplitude;
    case DriveSignal::ramp:
      return spec_.amplitude + spec_.rate * tau;
    case DriveSignal::sine:
      return spec_.amplitude * std::sin(spec_.frequency * tau);
  }
  return 0.0;
}

}  // namespace sliderlab::sim
