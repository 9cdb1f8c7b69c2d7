// Reference and disturbance signals of time (all start at t = start, zero before).
//
//   zero      0
//   step      offset + amplitude                         (t >= start; offset before)
//   ramp      offset + slope (t - start)
//   triangle  offset + zero-mean triangle of amplitude A and period P, starting at 0
//             rising with slope 4A/P
//   sine      offset + amplitude sin(frequency (t - start) + phase)
//   square    offset + amplitude over the first half of each period, offset - amplitude
//             over the second (a switching instant takes the level that follows)
#pragma once

#include <array>

#include "util/enum_codec.h"

namespace sliderlab::sim {

enum class SignalShape { zero, step, ramp, triangle, sine, square };
constexpr std::array<util::EnumName<SignalShape>, 6> enum_names(SignalShape) {
  using enum SignalShape;
  return {{{zero, "zero"},
           {step, "step"},
           {ramp, "ramp"},
           {triangle, "triangle"},
           {sine, "sine"},
           {square, "square"}}};
}

struct SignalSpec {
  SignalShape shape = SignalShape::zero;
  double amplitude = 1.0;  // m, m/s or N
  double offset = 0.0;     // value before start and added after
  double start = 0.0;      // s
  double slope = 1.0;      // ramp rate, unit/s
  double period = 20.0;    // triangle and square period, s
  double frequency = 1.0;  // sine, rad/s
  double phase = 0.0;      // sine, rad
};

class Signal {
 public:
  Signal() = default;
  // Throws util::FieldError("period") for a periodic shape without a positive period.
  explicit Signal(SignalSpec spec);
  double operator()(double t) const;
  const SignalSpec& spec() const { return spec_; }

 private:
  SignalSpec spec_;
};

}  // namespace sliderlab::sim
