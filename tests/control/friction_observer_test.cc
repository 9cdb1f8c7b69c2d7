// The friction observer alone, then its discrete Lemma 1 identity in one loop.
//
// Loop: a body of mass M under Coulomb friction a_c sgn(v) with the compensation F_hat
// applied, force u held over each tick (no delay: the observer's input is the force that
// acted): v_k = v_{k-1} + dt (u_{k-1} - a_c sgn(v_{k-1}) + F_hat_{k-1})/M, with
// F_hat_{k-1} = a_hat_{k-1} sgn(v_{k-1}). With the secant slope
// s_k = (g(v_k) - g(v_{k-1}))/(v_k - v_{k-1}) the observer's a_hat_k - a_hat_{k-1} =
// s_k (dt u_{k-1}/M - (v_k - v_{k-1})) = s_k sgn(v_{k-1}) dt e_{k-1}/M, so the error
// e = a_c - a_hat obeys e_k = e_{k-1} (1 - s_k sgn(v_{k-1}) dt/M) exactly.
#include "control/friction_observer.h"

#include <gtest/gtest.h>

#include <cmath>
#include <memory>
#include <vector>

#include "control/observer_function.h"

namespace sliderlab::control {
namespace {

constexpr double kMass = 5.0;     // kg
constexpr double kDt = 1e-3;      // s
constexpr double kGainK = 5.0;    // g(v) = k |v|^mu, N s/m^mu
constexpr double kMu = 1.2;       // exponent of g
constexpr double kCoulomb = 3.0;  // a_c, N
// a_hat = z - g(v) with z and g of order ten: a few ulps of them per tick, over the run
constexpr double kRounding = 1e-12;

double g(double v) {
  return kGainK * std::pow(std::abs(v), kMu);
}
double dg(double v) {
  return v == 0.0 ? 0.0 : std::copysign(kGainK * kMu * std::pow(std::abs(v), kMu - 1.0), v);
}
double sgn(double v) {
  return v > 0 ? 1.0 : (v < 0 ? -1.0 : 0.0);
}

FrictionObserver power_observer(double initial_estimate = 0.0) {
  ObserverFunctionParameters parameters;
  parameters.k = kGainK;
  parameters.mu = kMu;
  return FrictionObserver(find_observer_function("power")->make(parameters), kMass, kDt,
                          initial_estimate);
}

TEST(FrictionObserver, StartsAtItsInitialEstimate) {
  FrictionObserver observer = power_observer(1.5);
  EXPECT_DOUBLE_EQ(observer.a_hat(), 1.5);
  observer.reset(-0.4);
  EXPECT_DOUBLE_EQ(observer.a_hat(), 1.5);
}

TEST(FrictionObserver, EstimateActsAgainstTheDirectionOfMotionAndNotAtRest) {
  FrictionObserver observer = power_observer(1.5);
  observer.reset(0.3);
  EXPECT_DOUBLE_EQ(observer.f_hat(), 1.5);
  observer.reset(-0.3);
  EXPECT_DOUBLE_EQ(observer.f_hat(), -1.5);
  observer.reset(0.0);
  EXPECT_EQ(observer.f_hat(), 0.0);
}

TEST(FrictionObserver, UpdateAdvancesAlongTheSecantOfG) {
  // a_hat_1 - a_hat_0 = s dt u/M - (g(v_1) - g(v_0)), s the secant slope
  FrictionObserver observer = power_observer();
  const double v0 = 0.2;
  const double v1 = 0.25;
  const double u = 4.0;
  observer.reset(v0);
  observer.update(v1, u);
  const double slope = (g(v1) - g(v0)) / (v1 - v0);
  EXPECT_NEAR(observer.a_hat(), slope * kDt * u / kMass - (g(v1) - g(v0)), kRounding);
}

TEST(FrictionObserver, UpdateWithoutMotionUsesTheDerivative) {
  // v did not move: a_hat changes by g'(v) dt u/M
  FrictionObserver observer = power_observer();
  const double v = 0.2;
  const double u = 4.0;
  observer.reset(v);
  observer.update(v, u);
  EXPECT_NEAR(observer.a_hat(), dg(v) * kDt * u / kMass, kRounding);
}

TEST(FrictionObserver, CompensatedCoulombErrorObeysTheDiscreteLemmaOne) {
  FrictionObserver observer = power_observer();
  double v = 0.3;
  observer.reset(v);
  double expected_error = kCoulomb - observer.a_hat();
  int sign_changes = 0;
  for (int k = 1; k <= 6000; ++k) {
    // a drive that reverses the body every few seconds
    const double u = 12.0 * std::sin(1.5 * (k - 1) * kDt);
    const double v_next = v + kDt * (u - kCoulomb * sgn(v) + observer.f_hat()) / kMass;
    observer.update(v_next, u);
    const double slope = (g(v_next) - g(v)) / (v_next - v);
    expected_error *= 1.0 - slope * sgn(v) * kDt / kMass;
    if (sgn(v_next) != sgn(v)) ++sign_changes;
    v = v_next;
    ASSERT_NEAR(kCoulomb - observer.a_hat(), expected_error, kRounding) << "k = " << k;
  }
  EXPECT_GE(sign_changes, 2);                            // the identity held through reversals too
  EXPECT_LT(std::abs(expected_error), 0.01 * kCoulomb);  // and the estimate converged
}

}  // namespace
}  // namespace sliderlab::control
