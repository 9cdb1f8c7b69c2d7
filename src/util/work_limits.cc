#include "util/work_limits.h"

namespace sliderlab::util {
namespace {

WorkLimits& limits() noexcept {
  static WorkLimits current;
  return current;
}

}  // namespace

const WorkLimits& work_limits() noexcept {
  return limits();
}

void lift_work_limits() noexcept {
  constexpr double kLift = 100;
  limits() = WorkLimits{};
  limits().ticks *= kLift;
  limits().delay_slots *= kLift;
  limits().frequency_points *= kLift;
}

}  // namespace sliderlab::util
