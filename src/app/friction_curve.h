// `friction` as a typed call: a rig's friction over constant speeds, log-spaced in |v| so a
// Stribeck peak is resolved, and, for dynamic models, its pre-sliding loop.
//
//   rig Scenario + FrictionCurveRequest → OUT/curve.csv (v,F), hysteresis.csv (x,F; a
//   dynamic model), friction.png (with gnuplot), in a folder a failure leaves as it was
#pragma once

#include <filesystem>
#include <optional>
#include <string>
#include <vector>

namespace sliderlab::app {

// a curve of this many speeds is far finer than any plot shows (16 bytes a point)
inline constexpr int kMaxCurvePoints = 100000;

struct FrictionCurveRequest {
  std::filesystem::path rig;                      // RIG.ini (a scenario file; its friction is used)
  std::vector<std::string> keys = {};             // "--friction.key=value"
  std::optional<std::filesystem::path> out = {};  // else out/<rig file stem>-friction
  double v_max = 2.0;                             // m/s
  std::optional<double> v_min = {};               // m/s; else from the model's velocity scale
  int points = 401;                               // speeds, half of each sign
  bool force = false;                             // 100 times kMaxCurvePoints
  bool plot = true;
  bool log_v = false;  // the figure on a log |v| axis, one line per sign
};

struct FrictionCurveResult {
  std::filesystem::path out;
  std::string model;     // the rig's friction model
  int speeds = 0;        // points on the curve
  double v_min = 0;      // the smallest |v| swept, m/s
  bool dynamic = false;  // with a pre-sliding loop
};

// Throws InputError for a bad request (naming the field), ScenarioError for a bad rig,
// std::runtime_error on failure.
FrictionCurveResult friction_curve(const FrictionCurveRequest& request);

}  // namespace sliderlab::app
