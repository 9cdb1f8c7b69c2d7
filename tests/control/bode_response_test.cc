// Bode data against loops known in closed form: the delayed integrator K e^{-Td s}/s has
// |L| = K/w and arg L = -90 deg - w Td 180/pi for every w (the delay keeps turning the phase,
// so the unwrapping is tested over many turns); |S| and |T| follow from L(j w) directly.
#include <gtest/gtest.h>

#include <cmath>
#include <complex>
#include <numbers>
#include <string>

#include "control/frequency_response.h"
#include "control/margins.h"

namespace sliderlab {
namespace {

using control::Polynomial;
using control::QuasiPolynomial;
using cd = std::complex<double>;
constexpr double kPi = std::numbers::pi;
constexpr double kDbTolerance = 1e-9;     // dB
constexpr double kPhaseTolerance = 1e-9;  // deg, over up to a few thousand unwrapped steps

// K e^{-Td s}/s^order
control::QuasiRational delayed_integrator(double K, double Td, int order = 1) {
  std::vector<double> c(static_cast<size_t>(order) + 1, 0.0);
  c.back() = 1.0;
  return {QuasiPolynomial(Polynomial{K}, Td), QuasiPolynomial(Polynomial(c))};
}

double db(double x) {
  return 20 * std::log10(x);
}

TEST(BodeResponse, DelayedIntegratorIsItsClosedForm) {
  const double K = 4, Td = 0.2;
  const std::vector<double> include = {4.0, kPi / (2 * Td)};
  const auto bode = control::bode_response(delayed_integrator(K, Td), 1e-2, 1e2, 1, include);
  ASSERT_GE(bode.size(), 201u);
  EXPECT_EQ(bode.front().omega, 1e-2);
  EXPECT_EQ(bode.back().omega, 1e2);
  int included = 0;
  for (size_t i = 0; i < bode.size(); ++i) {
    const control::BodePoint& p = bode[i];
    const double w = p.omega;
    const cd L = K * std::exp(cd(0.0, -w * Td)) / cd(0.0, w);
    EXPECT_NEAR(p.magnitude_db, db(K / w), kDbTolerance) << w;
    EXPECT_NEAR(p.phase_deg, -90 - w * Td * 180 / kPi, kPhaseTolerance) << w;
    EXPECT_NEAR(p.sensitivity_db, db(1 / std::abs(1.0 + L)), kDbTolerance) << w;
    EXPECT_NEAR(p.complementary_db, db(std::abs(L / (1.0 + L))), kDbTolerance) << w;
    included += w == include[0] || w == include[1];
    if (i == 0) continue;
    EXPECT_GT(w, bode[i - 1].omega);
    EXPECT_LE(std::abs(p.phase_deg - bode[i - 1].phase_deg),
              control::kBodePhaseStep * 180 / kPi * (1 + 1e-9));
  }
  EXPECT_EQ(included, 2);  // the crossovers are rows, so the curve passes through the marks
  EXPECT_THROW(control::bode_response(delayed_integrator(K, Td), 0.0, 1.0, 1),
               std::invalid_argument);
}

TEST(BodeResponse, PhaseStartsOnTheIntegratorsBranchEvenOnASparseGrid) {
  // a double integrator starts at -180 deg (std::arg gives about +180 there); one point a
  // decade over four decades still unwraps the delay's 57 turns
  const double K = 2, Td = 0.5;
  const auto bode = control::bode_response(delayed_integrator(K, Td, 2), 1e-1, 1e3, 2, {}, 1);
  for (const control::BodePoint& p : bode) {
    EXPECT_NEAR(p.phase_deg, -180 - p.omega * Td * 180 / kPi, kPhaseTolerance) << p.omega;
    EXPECT_NEAR(p.magnitude_db, db(K / (p.omega * p.omega)), kDbTolerance) << p.omega;
  }
}

TEST(BodeBand, SpansTheMarginsCrossovers) {
  const double K = 4, Td = 0.2;
  const auto L = delayed_integrator(K, Td);
  const control::FrequencyRange range = control::frequency_range(L);
  const control::FrequencyRange band = control::bode_band(control::margins(L), range);
  // crossovers at w_gc = K and w_pc = pi/(2 Td): two decades below the first, one above the last
  EXPECT_NEAR(band.omega_min, K / 100, 1e-9);
  EXPECT_NEAR(band.omega_max, 10 * kPi / (2 * Td), 1e-7);
  // no crossover at all (|L| < 1 everywhere): the whole range from 1e-3 rad/s
  const auto small = control::QuasiRational{QuasiPolynomial(Polynomial{0.5}),
                                            QuasiPolynomial(Polynomial{1.0, 1.0})};
  const control::FrequencyRange whole = control::frequency_range(small);
  const control::FrequencyRange none = control::bode_band(control::margins(small), whole);
  EXPECT_EQ(none.omega_min, 1e-3);
  EXPECT_EQ(none.omega_max, whole.omega_max);
}

}  // namespace
}  // namespace sliderlab
