// `design` as typed calls: each loop's internal controller, closed loop, poles and
// residuals, as text or one JSON object per loop.
//
//   Smith loops: Q, C0, T0 and their residuals (control/design.h), from a scenario or from
//   one loop's parameters; p-p and pi-pi baselines: C, the closed loop without the delay;
//   discrete: each loop's difference equations at controller.sample_time
//   (app/design_discrete.h)
#pragma once

#include <array>
#include <optional>
#include <string>
#include <vector>

#include "control/design.h"
#include "scenario/loop_models.h"
#include "scenario/scenario.h"

namespace sliderlab::app {

std::string smith_design(const std::vector<scenario::DesignedLoop>& loops, bool json);
std::string scenario_design(const scenario::Scenario& scenario, bool json);
std::string discrete_design(const scenario::Scenario& scenario, bool json);

// The parameters' names, as the design engine blames them and `design` takes them as flags.
inline constexpr std::array<const char*, 6> kLoopParameterNames = {"objective", "K",      "delay",
                                                                   "alpha4",    "alpha5", "wd"};

// One Smith loop's parameters, as `design --objective ... --K ... --delay ...` gives them.
struct LoopParameters {
  scenario::LoopRole loop = scenario::LoopRole::velocity;
  std::string objective;                   // '+'-joined: step, ramp, constant_disturbance, ...
  double K = 0;                            // double pole of T0 at -K, 1/s
  double delay = 0;                        // Td, s
  std::optional<double> wd = {};           // a sine disturbance's frequency, rad/s
  std::vector<double> q_denominator = {};  // alpha4, alpha5
};

// The loop designed. Throws InputError naming the parameter the design engine blames
// ("K", "delay", "alpha4", "alpha5", "wd", else "objective").
scenario::DesignedLoop design_from_parameters(const LoopParameters& parameters);

}  // namespace sliderlab::app
