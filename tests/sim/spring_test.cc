// The spring-damper to an anchor, in the Bullet rig, against the exact damped oscillator.
//
// M x'' = -k x - c x' has x = e^{-g t}(A cos wd t + B sin wd t), g = c/2M,
// wd = sqrt(k/M - g^2). The rig integrates it with semi-implicit Euler and the spring
// force taken at the start of the tick: its one-tick map has determinant 1 - 2 g dt and
// trace 2 - (k/M) dt^2 - 2 g dt, so its decay is -ln(1 - 2 g dt)/(2 dt) = g (1 + g dt + ...)
// and its frequency sqrt(wd^2 + g (k/M) dt + ...) = wd (1 + g dt/2 + (k/M) dt^2/24 + ...):
// first order in dt through the explicit damper, second order without it. The measured
// frequency and decay must stay within those leading errors (plus 10 % of them) of the
// exact values, and be near the one-tick map's own values (the measurement is good).
#include "sim/spring.h"

#include <gtest/gtest.h>

#include <cmath>
#include <complex>
#include <vector>

#include "friction/registry.h"
#include "sim/rig.h"
#include "util/field_error.h"

namespace sliderlab {
namespace {

std::unique_ptr<friction::FrictionModel> no_friction() {
  return friction::make_model(*friction::find_model("none"), {}, friction::ZeroSpeedMode::naive);
}

struct Oscillation {
  double frequency = 0;  // rad/s, from zero crossings
  double decay = 0;      // 1/s, from the peaks
};

// frequency from the first and last upward zero crossing (linear interpolation), decay
// from the first and last positive peak (parabola through the three samples around it)
Oscillation measure(const std::vector<double>& x, double dt) {
  std::vector<double> crossings, peak_t, peak_x;
  for (size_t k = 1; k + 1 < x.size(); ++k) {
    if (x[k - 1] < 0 && x[k] >= 0)
      crossings.push_back((static_cast<double>(k) - x[k] / (x[k] - x[k - 1])) * dt);
    if (x[k] > 0 && x[k] >= x[k - 1] && x[k] > x[k + 1]) {
      const double a = x[k - 1], b = x[k], c = x[k + 1];
      const double shift = 0.5 * (a - c) / (a - 2 * b + c);
      peak_t.push_back((static_cast<double>(k) + shift) * dt);
      peak_x.push_back(b - 0.25 * (a - c) * shift);
    }
  }
  Oscillation o;
  o.frequency =
      2 * M_PI * static_cast<double>(crossings.size() - 1) / (crossings.back() - crossings.front());
  o.decay = std::log(peak_x.front() / peak_x.back()) / (peak_t.back() - peak_t.front());
  return o;
}

TEST(Spring, FreeOscillationMatchesTheExactDampedOscillator) {
  const double mass = 2.0, k = 50.0, c = 2.0, dt = 1e-3, x0 = 0.1;
  sim::RigParameters parameters{.mass = mass, .dt = dt, .initial_position = x0};
  parameters.spring = {.stiffness = k, .damping = c};
  sim::Rig rig(parameters, no_friction());
  std::vector<double> x;
  for (int i = 0; i < 10000; ++i) {
    x.push_back(rig.position());
    rig.step(0.0);
  }
  const Oscillation measured = measure(x, dt);
  const double g = c / (2 * mass), w2 = k / mass, wd = std::sqrt(w2 - g * g);
  const double frequency_bound = 1.1 * (g * dt / 2 + w2 * dt * dt / 24);
  const double decay_bound = 1.1 * g * dt;
  EXPECT_LT(std::abs(measured.frequency / wd - 1), frequency_bound);
  EXPECT_LT(std::abs(measured.decay / g - 1), decay_bound);
  // the one-tick map's eigenvalue: what the integrator computes, without measuring
  const double trace = 2 - w2 * dt * dt - 2 * g * dt, determinant = 1 - 2 * g * dt;
  const std::complex<double> root =
      (trace + std::sqrt(std::complex<double>(trace * trace - 4 * determinant))) / 2.0;
  EXPECT_NEAR(measured.frequency, std::arg(root) / dt, 1e-3 * frequency_bound * wd);
  EXPECT_NEAR(measured.decay, -std::log(std::abs(root)) / dt, 1e-2 * decay_bound * g);
  // and the error is of the size derived, not far below it
  EXPECT_GT(std::abs(measured.decay / g - 1), 0.5 * decay_bound);
}

TEST(Spring, UndampedOscillationIsSecondOrderAndKeepsItsAmplitude) {
  const double mass = 1.0, k = 400.0, dt = 1e-3, x0 = 0.01;
  sim::RigParameters parameters{.mass = mass, .dt = dt, .initial_position = x0};
  parameters.spring = {.stiffness = k};
  sim::Rig rig(parameters, no_friction());
  std::vector<double> x;
  for (int i = 0; i < 20000; ++i) {
    x.push_back(rig.position());
    rig.step(0.0);
  }
  const Oscillation measured = measure(x, dt);
  const double w = std::sqrt(k / mass);
  const double error = measured.frequency / w - 1;
  // 2 asin(w dt/2)/dt = w (1 + (w dt)^2/24 + ...): too fast by the second-order term
  EXPECT_GT(error, 0.9 * w * w * dt * dt / 24);
  EXPECT_LT(error, 1.1 * w * w * dt * dt / 24);
  EXPECT_LT(std::abs(measured.decay), 1e-6);  // symplectic: no numerical damping
}

TEST(Spring, FollowsAMovingAnchorWithTheSpringsStaticLag) {
  // a ramp anchor 0.1 m/s, 1 N of constant opposing force: in steady sliding
  // k (x_a + L - x) = 1 N, and the damper carries nothing (v = anchor's velocity)
  const double mass = 1.0, k = 100.0, c = 20.0, dt = 1e-3, rest = 0.05;
  sim::RigParameters parameters{.mass = mass, .dt = dt};
  parameters.spring = {.stiffness = k,
                       .damping = c,
                       .rest_length = rest,
                       .anchor = {.shape = sim::SignalShape::ramp, .slope = 0.1}};
  sim::Rig rig(parameters, no_friction());
  for (int i = 0; i < 5000; ++i) rig.step(-1.0);
  const double t = rig.time();
  EXPECT_NEAR(rig.velocity(), 0.1, 1e-9);
  EXPECT_NEAR(rig.position(), 0.1 * t + rest - 1.0 / k, 1e-6);
  EXPECT_NEAR(rig.last_spring_force(), 1.0, 1e-6);
}

TEST(Spring, RefusesNegativeOrNonFiniteParameters) {
  EXPECT_THROW(sim::Spring({.stiffness = -1}), util::FieldError);
  EXPECT_THROW(sim::Spring({.damping = -1}), util::FieldError);
  EXPECT_THROW(sim::Spring({.stiffness = INFINITY}), util::FieldError);
  EXPECT_FALSE(sim::Spring(sim::SpringSpec{}).active());
}

}  // namespace
}  // namespace sliderlab
