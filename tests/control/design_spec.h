// A loop design spec in one call, for the design and disturbance-response tests.
#pragma once

#include <optional>
#include <string>
#include <utility>
#include <vector>

#include "control/design.h"

namespace sliderlab::control::testing {

// K in 1/s, delay in s, objective as DesignObjective::parse reads it, Q's free poles
inline LoopDesignSpec spec(double K, double delay, const std::string& objective,
                           std::vector<double> alphas = {}, std::optional<double> wd = {}) {
  LoopDesignSpec s;
  s.K = K;
  s.delay = delay;
  s.objective = DesignObjective::parse(objective, wd);
  s.q_denominator = std::move(alphas);
  return s;
}

}  // namespace sliderlab::control::testing
