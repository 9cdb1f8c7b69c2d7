// How much work one command may start: a typo in dt, a delay or a gain must give a clear
// error at once, not minutes of computing and gigabytes of memory. `--force` lifts the
// limits 100-fold for a user who really wants that much.
//
//   --force → [lift_work_limits()] → scenario validation, frequency analysis read the limits
#pragma once

namespace sliderlab::util {

struct WorkLimits {
  double ticks = 1e7;             // simulation ticks per run (a trace row each)
  double delay_slots = 1e7;       // ticks of a delay line (8 bytes each)
  double frequency_points = 1e6;  // points of one frequency response (Nyquist, Bode)
};

const WorkLimits& work_limits() noexcept;
// --force: every limit 100 times larger, still within what the int tick counters hold.
void lift_work_limits() noexcept;

}  // namespace sliderlab::util
