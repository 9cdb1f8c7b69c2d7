// Closed-loop stability of a loop as realised: its unstable modes counted on the exact
// characteristic, cross-checked by Nyquist, and the factor on its gain where it is lost.
//
//   Delta(s) = den(s) + num(s),   Z = zeros of Delta (and hidden modes) with Re s > 0
//   Nyquist:  Z = P + N
//
// P is the number of zeros of den right of the axis (the origin is indented around,
// contributing -k pi for a k-fold pole of L at 0) and N the clockwise turns of 1 + L(j w)
// around 0; the two counts are found independently, so their agreement is a check on both.
// The rightmost roots say how far from the axis the verdict is. The critical gain is taken
// from the margins and then confirmed by the verdict just below and just above it.
//
// see also: loop_model.h (the loops), zero_count.h (the count), frequency_response.h
// (the encirclements), margins.h, quasi_polynomial.h
#pragma once

#include <optional>
#include <vector>

#include "control/frequency_response.h"
#include "control/loop_model.h"
#include "control/margins.h"
#include "control/zero_count.h"

namespace sliderlab::control {

struct Verdict {
  bool stable = false;
  int unstable_roots = 0;          // closed-loop modes with Re s > 0 (hidden ones included)
  std::vector<double> axis_roots;  // omega >= 0 of closed-loop modes on the imaginary axis
  RightmostRoots rightmost;
  double count_residual = 0;
  // Nyquist cross-check: Z = P + N
  int open_loop_unstable = 0;  // P: zeros of den with Re s > 0
  int origin_poles = 0;        // k: order of L's pole at s = 0
  int encirclements = 0;       // N: clockwise turns of L(j w) around -1
  int nyquist_unstable = 0;    // P + N
  bool nyquist_agrees = false;
  // omega > 0 of open-loop poles on the imaginary axis (an undamped mode, a controller's
  // internal model of a sine): the contour is indented right of each
  std::vector<double> open_loop_axis_poles;
};
Verdict stability(const LoopModel& model, bool with_rightmost = true);

// The factor on a loop's gain at which its verdict changes, checked on both sides.
struct CriticalGain {
  // stable loops: the gain margin (the first crossing above); unstable ones: the lower gain
  // margin (the factor the gain must drop to)
  double factor = 0;
  bool below_stable = false;  // verdict at 0.99 factor
  bool above_stable = false;  // verdict at 1.01 factor
};
// nullopt when the loop has no such factor (stable for every larger gain).
std::optional<CriticalGain> critical_gain(const LoopModel& model);

struct LoopAnalysis {
  LoopModel model;
  Margins margins;
  Verdict verdict;
  std::vector<NyquistPoint> nyquist;  // from 1e-3 rad/s, with the exact crossovers on it
};
LoopAnalysis analyze(const LoopModel& model);

}  // namespace sliderlab::control
