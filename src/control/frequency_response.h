// Frequency response of a delayed loop: the Nyquist curve L(j w), the band of frequencies
// that holds all its crossovers, and its clockwise turns around -1.
//
//   L(j w) = num(j w)/den(j w),   w in rad/s
//
// The curve is sampled on a logarithmic grid and refined wherever it moves fast, so that
// consecutive points are close in the plane and no turn around -1 is missed. Above the
// band's top |L| < 1e-3 follows from a coefficient bound, so the curve's tail can neither
// cross the unit circle nor turn around -1. The turns are counted with s = 0 indented
// around on the right, for the Nyquist cross-check Z = P + N of stability_verdict.h.
//
// see also: margins.h (crossovers found on this curve), quasi_polynomial.h, zero_count.h,
// loop_model.h, stability_verdict.h
#pragma once

#include <complex>
#include <stdexcept>
#include <vector>

#include "control/quasi_polynomial.h"

namespace sliderlab::control {

// What a response throws once it needs more points than util::work_limits() allows.
class FrequencyPointLimit : public std::length_error {
 public:
  using std::length_error::length_error;
};

struct NyquistPoint {
  double omega = 0;  // rad/s
  std::complex<double> value;
};
// L(j w) on a logarithmic grid from omega_min to omega_max (rad/s), refined wherever the
// curve moves fast, so that consecutive points are close in the plane.
std::vector<NyquistPoint> nyquist_curve(const QuasiRational& loop, double omega_min,
                                        double omega_max, int points_per_decade = 100);

// One frequency of a loop's Bode diagram, with its sensitivities (python-control's
// bode_plot and gangof4 conventions: magnitudes in dB, phase in degrees, unwrapped).
struct BodePoint {
  double omega = 0;             // rad/s
  double magnitude_db = 0;      // 20 log10 |L(j w)|
  double phase_deg = 0;         // arg L(j w), continuous in omega
  double sensitivity_db = 0;    // |S| = |1/(1 + L)|, dB
  double complementary_db = 0;  // |T| = |L/(1 + L)|, dB
};
// L(j w) on a logarithmic grid from omega_min to omega_max (rad/s) plus the frequencies of
// `include` inside it, refined until consecutive phases differ by at most kBodePhaseStep
// and consecutive frequencies by at most kBodePhaseStep / (largest delay of num and den),
// so the unwrapped phase follows every turn of a delay's -w Td. The phase starts on the
// branch of arg L(j omega_min) nearest -90 deg x origin_order (an integrator starts at
// -90 deg, a double integrator at -180 deg).
constexpr double kBodePhaseStep = 0.05;  // rad
std::vector<BodePoint> bode_response(const QuasiRational& loop, double omega_min, double omega_max,
                                     int origin_order, const std::vector<double>& include = {},
                                     int points_per_decade = 50);

// Frequencies that hold every crossover of a strictly proper loop with a retarded den:
// below omega_min the loop is dominated by its low-frequency asymptote, above omega_max
// |L| < 1e-3 (so no gain crossover and no gain margin below 1000 lies beyond).
struct FrequencyRange {
  double omega_min = 1e-4;  // rad/s
  double omega_max = 1e3;   // rad/s
};
// Throws std::invalid_argument for a zero, improper or neutral loop.
FrequencyRange frequency_range(const QuasiRational& loop);

// Clockwise encirclements of -1 by L(j w), w over the whole axis, indented right of s = 0
// around a pole of L of order origin_order, and right of +-j w_p around each simple pole
// w_p of axis_poles (in the range; an undamped mode, or a controller's internal model of
// a sine): L turns by -pi on each arc.
int clockwise_encirclements(const QuasiRational& loop, int origin_order,
                            const FrequencyRange& range,
                            const std::vector<double>& axis_poles = {});

}  // namespace sliderlab::control
