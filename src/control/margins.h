// Stability margins of a delayed loop, read off its Nyquist curve.
//
//   gain margin   k > 1 with k L(j w_pc) = -1 at a phase crossover (arg L = -pi)
//   phase margin  pi + arg L(j w_gc) at a gain crossover (|L| = 1)
//   delay margin  the extra loop delay that turns a gain crossover onto -1: PM / w_gc
//
// Crossings are located on the refined curve of frequency_response.h and bisected to a
// relative 1e-13 in omega. A conditionally stable loop also has a lower gain margin (k < 1);
// a loop that is unstable at its gain needs that one to know how far to lower it.
// Units: omega in rad/s, phases in rad, delays in s, gains as ratios.
//
// see also: frequency_response.h, stability_verdict.h (the verdict and the critical gain),
// quasi_polynomial.h, zero_count.h, loop_model.h
#pragma once

#include <complex>
#include <limits>
#include <vector>

#include "control/frequency_response.h"
#include "control/quasi_polynomial.h"

namespace sliderlab::control {

struct Crossing {
  double omega = 0;  // rad/s
  std::complex<double> value;
};

struct Margins {
  std::vector<Crossing> gain_crossovers;   // |L| = 1
  std::vector<Crossing> phase_crossovers;  // L real and negative
  // smallest factor k > 1 on the loop gain that puts -1 on the curve (inf if none)
  double gain_margin = std::numeric_limits<double>::infinity();
  double phase_crossover_omega = std::numeric_limits<double>::quiet_NaN();  // rad/s
  // largest factor k < 1 that does (0 if none; conditionally stable loops)
  double lower_gain_margin = 0;
  double lower_phase_crossover_omega = std::numeric_limits<double>::quiet_NaN();  // rad/s
  // 180 deg + arg L at the gain crossover where it is smallest, in (-pi, pi], rad
  double phase_margin = std::numeric_limits<double>::infinity();
  double gain_crossover_omega = std::numeric_limits<double>::quiet_NaN();  // rad/s
  // smallest extra loop delay (s) that puts -1 on the curve: min over crossovers of the phase
  // margin taken in [0, 2 pi) over omega_c (= PM/omega_c for a single crossover)
  double delay_margin = std::numeric_limits<double>::infinity();
  double delay_margin_omega = std::numeric_limits<double>::quiet_NaN();  // rad/s
};
// Throws std::invalid_argument where frequency_range does (zero, improper or neutral loop).
Margins margins(const QuasiRational& loop);
Margins margins(const QuasiRational& loop, const FrequencyRange& range);

// The band a Bode diagram of the loop shows: from two decades below the lowest frequency
// its margins are read at (every gain crossover, the phase crossovers of the gain margin and
// the lower gain margin) to one decade above the highest, inside `range`; without any, from
// 1e-3 rad/s to the top of `range`.
FrequencyRange bode_band(const Margins& margins, const FrequencyRange& range);

}  // namespace sliderlab::control
