// Stability analysis of the delayed loops: quasi-polynomials, Nyquist curves, margins and a
// closed-loop verdict.
//
//   L(s) = num(s)/den(s),   num, den quasi-polynomials  sum_i p_i(s) e^{-tau_i s}
//   closed loop: Delta(s) = den(s) + num(s)   (zeros = closed-loop modes)
//
// den is the open-loop characteristic function of the realisation, the product of every
// block's own characteristic function (controller states, predictor blocks, the plant's
// integrators), written as a quasi-polynomial. The builders below derive num and den from
// how the controllers are realised (smith_velocity.h, smith_position.h, feedback_loop.h)
// rather than by clearing the denominators of 1 + L: clearing them blindly keeps factors that
// are no modes (a factor s from (1 - e^{-Td s})/s, the controller denominator d_p inside C_p)
// and can invent unstable roots (C0v's pole at 0.8 in section 4.5) or hide real ones. A stable
// block that L cancels (the predictor's copy of T0v) is kept as hidden_modes.
//
// Verdict (count_zeros_right_of): Delta is normalised so its least delay is 0 and must be
// retarded (the undelayed polynomial p0 has the highest degree n). By the argument principle
// on the line Re s = sigma closed to the right,
//   Z(sigma) = n/2 - (1/pi) * change of arg Delta(sigma + j w) over w in [0, inf).
// The phase is followed by adaptive bisection (no step above 0.3 rad) up to a frequency W from
// a coefficient bound beyond which |Delta - lead s^n| < |lead s^n|/2; the rest of the change is
// then known in closed form. Zeros on the line are detected (|Delta| ~ 0) and reported; the
// count then excludes them. The verdict is cross-checked by Nyquist: Z = P + N, P the zeros
// of den right of the axis (the origin is indented around, contributing -k pi for a k-fold
// pole of L at 0), N the clockwise turns of 1 + L(j w) around 0. Rightmost roots come from
// Newton's method started on a grid over the region that must hold them, verified by the count
// just to the right and left of the rightmost real part; a delay-free Delta uses the
// polynomial's roots directly. Units: s in 1/s, omega in rad/s, delays in s, phases in rad.
#pragma once

#include <complex>
#include <limits>
#include <string>
#include <vector>

#include "control/polynomial.h"
#include "control/transfer_function.h"

namespace sliderlab::control {

// sum_i p_i(s) e^{-tau_i s}; terms sorted by delay, equal delays merged, zero terms dropped.
class QuasiPolynomial {
 public:
  struct Term {
    Polynomial p;
    double delay = 0;  // s
  };

  QuasiPolynomial() = default;
  QuasiPolynomial(const Polynomial& p, double delay = 0.0);  // NOLINT: a polynomial is one

  const std::vector<Term>& terms() const { return terms_; }
  bool is_zero() const { return terms_.empty(); }
  bool has_delays() const;

  std::complex<double> operator()(std::complex<double> s) const;
  std::complex<double> derivative(std::complex<double> s) const;
  // sum of |p_i(s) e^{-tau_i s}|: the scale against which |value| counts as zero
  double magnitude(std::complex<double> s) const;

  QuasiPolynomial operator+(const QuasiPolynomial& other) const;
  QuasiPolynomial operator-(const QuasiPolynomial& other) const;
  QuasiPolynomial operator*(const QuasiPolynomial& other) const;
  QuasiPolynomial operator*(double scale) const;
  QuasiPolynomial delayed(double tau) const;  // times e^{-tau s}

  // The same zeros with the least delay moved to 0 (multiplied by e^{tau_min s}).
  QuasiPolynomial normalized() const;
  // degree of the least-delayed polynomial
  int principal_degree() const;
  // least-delayed term has delay 0 after normalized() and strictly the highest degree
  bool is_retarded() const;
  // Drops delayed terms whose coefficients are all below relative * the largest coefficient
  // of the principal term (rounding left over where a matched predictor cancels a delay).
  QuasiPolynomial pruned(double relative = 1e-11) const;

  // first `count` Taylor coefficients at s = 0
  std::vector<double> taylor(int count) const;
  // order of the zero at s = 0 (0 if none); a coefficient counts as zero when it is below
  // relative * the sum of the magnitudes that make it up
  int order_at_origin(double relative = 1e-9) const;

  // "(s^2 + 4 s) + (4) e^{-0.2 s}"
  std::string to_string(int precision = 6) const;

 private:
  void merge(const Polynomial& p, double delay);
  std::vector<Term> terms_;
};

// num/den, both quasi-polynomials.
struct QuasiRational {
  QuasiPolynomial num;
  QuasiPolynomial den{Polynomial{1.0}};

  static QuasiRational from(const TransferFunction& tf) { return {tf.num, tf.den}; }
  std::complex<double> operator()(std::complex<double> s) const { return num(s) / den(s); }
  QuasiRational operator*(const QuasiRational& o) const { return {num * o.num, den * o.den}; }
  QuasiRational operator+(const QuasiRational& o) const {
    return {num * o.den + o.num * den, den * o.den};
  }
  QuasiRational operator*(double k) const { return {num * k, den}; }
};

// Zeros of a retarded quasi-polynomial to the right of the line Re s = sigma.
struct ZeroCount {
  int right = 0;                // zeros with Re s > sigma (those on the line excluded)
  std::vector<double> on_line;  // omega >= 0 of zeros found on the line
  double residual = 0;          // distance of the raw count from the integer (quality figure)
  int evaluations = 0;
};
// Throws std::invalid_argument for a zero or neutral quasi-polynomial.
ZeroCount count_zeros_right_of(const QuasiPolynomial& q, double sigma = 0.0);

struct RightmostRoots {
  std::vector<std::complex<double>> roots;  // rightmost first, one of each conjugate pair
  // of each root, from the polynomial's roots; 1 when found by Newton's method
  std::vector<int> multiplicity;
  bool verified = false;  // the count confirms that nothing lies right of roots.front()
};
RightmostRoots rightmost_roots(const QuasiPolynomial& q, int how_many = 3);

struct NyquistPoint {
  double omega = 0;  // rad/s
  std::complex<double> value;
};
// L(j w) on a logarithmic grid from omega_min to omega_max (rad/s), refined wherever the
// curve moves fast, so that consecutive points are close in the plane.
std::vector<NyquistPoint> nyquist_curve(const QuasiRational& loop, double omega_min,
                                        double omega_max, int points_per_decade = 100);

// Frequencies that hold every crossover of a strictly proper loop with a retarded den:
// below omega_min the loop is dominated by its low-frequency asymptote, above omega_max
// |L| < 1e-3 (so no gain crossover and no gain margin below 1000 lies beyond).
struct FrequencyRange {
  double omega_min = 1e-4;  // rad/s
  double omega_max = 1e3;   // rad/s
};
FrequencyRange frequency_range(const QuasiRational& loop);

struct Crossing {
  double omega = 0;  // rad/s
  std::complex<double> value;
};

struct Margins {
  std::vector<Crossing> gain_crossovers;   // |L| = 1
  std::vector<Crossing> phase_crossovers;  // L real and negative
  // smallest factor k > 1 on the loop gain that puts -1 on the curve (inf if none)
  double gain_margin = std::numeric_limits<double>::infinity();
  double phase_crossover_omega = std::numeric_limits<double>::quiet_NaN();
  // largest factor k < 1 that does (0 if none; conditionally stable loops)
  double lower_gain_margin = 0;
  double lower_phase_crossover_omega = std::numeric_limits<double>::quiet_NaN();
  // 180 deg + arg L at the gain crossover where it is smallest, in (-pi, pi], rad
  double phase_margin = std::numeric_limits<double>::infinity();
  double gain_crossover_omega = std::numeric_limits<double>::quiet_NaN();
  // smallest extra loop delay (s) that puts -1 on the curve: min over crossovers of the phase
  // margin taken in [0, 2 pi) over omega_c (= PM/omega_c for a single crossover)
  double delay_margin = std::numeric_limits<double>::infinity();
  double delay_margin_omega = std::numeric_limits<double>::quiet_NaN();
};
// Crossings are found on the refined curve and bisected to a relative 1e-13 in omega.
Margins margins(const QuasiRational& loop);
Margins margins(const QuasiRational& loop, const FrequencyRange& range);

// One loop of the cascade, as realised.
struct LoopModel {
  std::string name;
  QuasiPolynomial num;           // L = num/den
  QuasiPolynomial den;           // open-loop characteristic function (zeros: modes)
  Polynomial hidden_modes{1.0};  // closed-loop modes that L cancels (stable blocks)
  std::string description;       // e.g. "L_v = C_v P"

  QuasiRational loop() const { return {num, den}; }
  QuasiPolynomial characteristic() const { return (den + num).pruned(); }
  // the same loop with its gain multiplied by k (num * k)
  LoopModel with_gain(double k) const;
};

// Plant and the controller's model of it.
struct PlantModel {
  double mass = 5.0;         // M, kg
  double delay = 0.2;        // Td, s
  double model_mass = 5.0;   // M^, kg
  double model_delay = 0.2;  // Td^, s
};

// Smith velocity loop: u = M^ C0v (v_ref - v - w), w = (1 - e^{-Td^ s})/(M^ s) u, plant
// e^{-Td s}/(M s). With C0v = n/d: den = d s + n (1 - e^{-Td^ s}) (plant integrator times
// the controller's d + n (1 - e^{-Td^ s})/s), num = (M^/M) n e^{-Td s}.
LoopModel smith_velocity_loop(const TransferFunction& c0v, const PlantModel& plant);
// Smith position loop around the closed Smith velocity loop: v_cmd = C0p (r - p - w_p),
// w_p = (1 - T0v)/s v_cmd + T0v (1 - e^{-Td^ s})/s v_cmd, p = v/s. With C0p = n_p/d_p,
// T0v = t_n/t_d and Delta_v the velocity loop's characteristic:
// den = (d_p t_d s + n_p (t_d - t_n e^{-Td^ s})) Delta_v, num = (M^/M) n_p t_d n_v e^{-Td s};
// the predictor's second copy of T0v's dynamics, t_d, is a hidden mode.
LoopModel smith_position_loop(const TransferFunction& c0p, const TransferFunction& c0v,
                              const TransferFunction& t0v, const PlantModel& plant);
// Classical velocity loop: u = scale C_v(v_ref - v); den = d_v M s, num = scale n_v e^{-Td s}.
LoopModel classical_velocity_loop(const TransferFunction& cv, double scale,
                                  const PlantModel& plant);
// Classical position loop around the closed velocity loop: L_p = C_p T_v / s.
LoopModel classical_position_loop(const TransferFunction& cp, const TransferFunction& cv,
                                  double scale, const PlantModel& plant);
// The cascade broken at the force command (position loop closed): L_u = C_v P (1 + C_p/s).
// Its gain margin is the factor on the velocity gain at which the cascade loses stability.
LoopModel classical_actuator_loop(const TransferFunction& cp, const TransferFunction& cv,
                                  double scale, const PlantModel& plant);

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
};
Verdict stability(const LoopModel& model, bool with_rightmost = true);

// Clockwise encirclements of -1 by L(j w), w over the whole axis, indented right of s = 0
// around a pole of L of order origin_order.
int clockwise_encirclements(const QuasiRational& loop, int origin_order,
                            const FrequencyRange& range);

struct LoopAnalysis {
  LoopModel model;
  Margins margins;
  Verdict verdict;
  std::vector<NyquistPoint> nyquist;
};
LoopAnalysis analyze(const LoopModel& model);

}  // namespace sliderlab::control
