// Reference and disturbance signals of time (all start at t = start, zero before).
//
//   zero      0
//   step      offset + amplitude                         (t >= start; offset before)
//   ramp      offset + slope (t - start)
//   triangle  offset + zero-mean triangle of amplitude A and period P, starting at 0
//             rising with slope 4A/P
//   sine      offset + amplitude sin(frequency (t - start) + phase)
//   square    offset + amplitude sgn(sin(2 pi (t - start)/period))
#pragma once

#include <string>

namespace sliderlab::sim {

struct SignalSpec {
  std::string shape = "zero";  // zero | step | ramp | triangle | sine | square
  double amplitude = 1.0;      // m, m/s or N
  double offset = 0.0;         // value before start and added after
  double start = 0.0;          // s
  double slope = 1.0;          // ramp rate, unit/s
  double period = 20.0;        // triangle and square period, s
  double frequency = 1.0;      // sine, rad/s
  double phase = 0.0;          // sine, rad
};

class Signal {
 public:
  Signal() = default;
  // Throws std::invalid_argument naming the field for an unknown shape or bad period.
  explicit Signal(SignalSpec spec);
  double operator()(double t) const;
  const SignalSpec& spec() const { return spec_; }

  static std::string shapes() { return "zero | step | ramp | triangle | sine | square"; }

 private:
  enum class Shape { zero, step, ramp, triangle, sine, square };
  SignalSpec spec_;
  Shape shape_ = Shape::zero;
};

}  // namespace sliderlab::sim
