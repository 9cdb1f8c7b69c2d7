// Dahl (2.7) and its general form (2.6): the force follows the path, not the rate.
#include "friction/dahl.h"

#include <gtest/gtest.h>

#include <cmath>
#include <functional>
#include <limits>
#include <string>

#include "friction/friction_test_util.h"

namespace sliderlab::friction {
namespace {

using testing::make;

constexpr double kA_c = 5.0;                // N
constexpr double kSigma0 = 1e5;             // N/m
constexpr double kLength = kA_c / kSigma0;  // m

// Drives the model from rest at constant v over a distance, checking F(x) against `exact`.
void expect_virgin_curve(FrictionModel& model, double v, double distance,
                         const std::function<double(double)>& exact) {
  model.reset();
  FrictionInput in;
  in.v = v;
  in.mass = std::numeric_limits<double>::infinity();
  in.dt = 1e-3;
  const auto ticks = static_cast<long>(std::ceil(distance / (std::abs(v) * in.dt)));
  for (long k = 1; k <= ticks; ++k) {
    const double x = static_cast<double>(k) * std::abs(v) * in.dt;
    const double f = model.force(in);
    ASSERT_NEAR(v > 0 ? f : -f, exact(x), 1e-9 * kA_c) << "x = " << x << ", v = " << v;
    in.t += in.dt;
  }
}

TEST(Dahl, ReachesCoulombLevelAfterAFewLengthsAtAnyRate) {
  auto model = make("dahl", {{"a_c", "5"}, {"sigma0", "1e5"}});
  const auto exact = [](double x) { return kA_c * (1 - std::exp(-x / kLength)); };
  // rate independence: the same F(x) three decades of speed apart, either direction
  for (double v : {1e-4, 1e-2, -1e-1}) expect_virgin_curve(*model, v, 8 * kLength, exact);
  EXPECT_GT(exact(5 * kLength), 0.99 * kA_c);
  EXPECT_NEAR(model->presliding_length(0), kLength, 1e-15);
}

TEST(DahlGeneral, ExponentOneIsDahl) {
  auto general = make("dahl_general", {{"i", "1"}});
  auto plain = make("dahl");
  FrictionInput in;
  in.applied_force = 3;
  in.mass = 5;
  for (int k = 0; k < 2000; ++k) {
    in.v = 1e-4 * std::sin(0.01 * k);
    EXPECT_EQ(general->force(in), plain->force(in));
  }
}

TEST(DahlGeneral, ExponentTwoDecaysAlgebraically) {
  // dw/dx = -c w^2, w(0) = 1: w = 1/(1 + c x), F = a_c c x/(1 + c x)
  auto model = make("dahl_general", {{"i", "2"}});
  const auto exact = [](double x) { return kA_c * (x / kLength) / (1 + x / kLength); };
  for (double v : {2e-4, -5e-2}) expect_virgin_curve(*model, v, 20 * kLength, exact);
}

TEST(DahlGeneral, ExponentBelowOneSaturatesInFiniteDistance) {
  // i = 1/2: sqrt(w) = 1 - c x/2, so F = a_c exactly from x = 2 a_c/sigma0 on
  auto model = make("dahl_general", {{"i", "0.5"}});
  const auto exact = [](double x) {
    const double root = std::max(0.0, 1 - 0.5 * x / kLength);
    return kA_c * (1 - root * root);
  };
  for (double v : {1e-4, 3e-2}) expect_virgin_curve(*model, v, 4 * kLength, exact);
}

TEST(Dahl, ReversalFollowsTheMirroredCurve) {
  // saturated at +a_c, then driven back: F = -a_c + 2 a_c e^{-s/L} after a return s
  auto model = make("dahl");
  FrictionInput in;
  in.mass = std::numeric_limits<double>::infinity();
  in.v = 1e-2;
  for (int k = 0; k < 1000; ++k) model->force(in);  // 10 mm: saturated
  in.v = -1e-3;
  for (int k = 1; k <= 200; ++k) {
    const double s = k * 1e-3 * 1e-3;
    EXPECT_NEAR(model->force(in), -kA_c + 2 * kA_c * std::exp(-s / kLength), 1e-9 * kA_c);
  }
}

TEST(DahlRelax, IsAFlow) {
  // relaxing by a then b equals relaxing by a + b, for every exponent and both signs
  for (double i : {0.0, 0.5, 1.0, 1.5, 3.0})
    for (double w : {1.0, 2.0, 0.3, -0.7})
      for (double a : {0.01, 0.4}) {
        const double two_steps = dahl_relax(dahl_relax(w, a, i), 0.25, i);
        EXPECT_NEAR(two_steps, dahl_relax(w, a + 0.25, i), 1e-13) << i << " " << w << " " << a;
        // never overshoots zero
        EXPECT_GE(two_steps * w, 0.0);
        EXPECT_LE(std::abs(two_steps), std::abs(w));
      }
  EXPECT_EQ(dahl_relax(0.0, 1.0, 2.0), 0.0);
  EXPECT_EQ(dahl_relax(0.5, 0.0, 2.0), 0.5);
}

}  // namespace
}  // namespace sliderlab::friction
