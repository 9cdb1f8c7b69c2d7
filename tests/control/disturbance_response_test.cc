// Step-disturbance response of a cascade of two designs: analytic truths of the exact
// response and what the true-plant position design changes on sections 4.5 and 4.8.
#include "control/disturbance_response.h"

#include <gtest/gtest.h>

#include <cmath>
#include <optional>
#include <stdexcept>
#include <string>
#include <vector>

#include "control/design_spec.h"
#include "util/field_error.h"

namespace sliderlab::control {
namespace {

using testing::spec;

constexpr double kMass = 5.0;  // kg, the thesis rig

// Analytic truths of the simulated response: before the controllers react (t <= Td) the
// unit force only accelerates the mass, p = t^2/(2M); the trapezoid integral matches the
// exact one; a design without disturbance rejection settles where the final-value theorem
// puts it.
TEST(StepDisturbance, ResponseMatchesAnalyticTruths) {
  const auto c = compare_position_designs(spec(2, 0.2, "constant_disturbance"),
                                          spec(3, 0.2, "constant_disturbance"), kMass, 30.0, 1e-3);
  for (const auto* r : {&c.ideal_response, &c.true_plant_response}) {
    ASSERT_NEAR(r->dt, 1e-3, 1e-15);
    for (int k = 0; k <= 200; ++k) {
      const double t = k * r->dt;
      EXPECT_NEAR(r->position[static_cast<size_t>(k)], t * t / (2 * kMass), 1e-12);
    }
    double sum = 0;
    for (size_t k = 1; k < r->position.size(); ++k)
      sum += 0.5 * r->dt * (r->position[k] + r->position[k - 1]);
    EXPECT_NEAR(sum, r->integral, 1e-6);
    EXPECT_LT(std::abs(r->final_value), 1e-9);
  }
  // step-only designs (section 4.1): p(inf) = (1 + Td)(1 + 1/3 + Td)/M with Kv = 1, Kp = 3
  const auto step =
      compare_position_designs(spec(1, 0.2, "step"), spec(3, 0.2, "step"), kMass, 60.0, 1e-3);
  EXPECT_NEAR(step.ideal_response.final_value, 1.2 * (1.0 / 3.0 + 1.2) / kMass, 1e-9);
  EXPECT_TRUE(std::isnan(step.ideal_response.integral));
}

// What the true-plant design changes, measured on section 4.5's cascade (M = 5 kg,
// Td = 0.2 s, Kv = 2, Kp = 3, unit step force): 1 - T gets its double zero, so the
// position error integrates to zero; IAE and ISE drop, the peak rises.
TEST(StepDisturbance, TruePlantDesignOnSection45) {
  const auto c = compare_position_designs(spec(2, 0.2, "constant_disturbance"),
                                          spec(3, 0.2, "constant_disturbance"), kMass, 30.0, 1e-3);
  const auto& a = c.ideal_response;
  const auto& b = c.true_plant_response;
  EXPECT_EQ(a.sensitivity_zero_order, 1);
  EXPECT_EQ(b.sensitivity_zero_order, 2);
  EXPECT_NEAR(a.integral, -0.0188, 1e-12);
  EXPECT_NEAR(b.integral, 0.0, 1e-12);
  // measured (rounded to the digits pinned here)
  EXPECT_NEAR(a.peak, 0.026724, 1e-6);
  EXPECT_NEAR(b.peak, 0.029535, 1e-6);
  EXPECT_NEAR(a.iae, 0.059759, 1e-6);
  EXPECT_NEAR(b.iae, 0.052689, 1e-6);
  EXPECT_NEAR(a.ise, 1.07218e-3, 1e-8);
  EXPECT_NEAR(b.ise, 8.67192e-4, 1e-8);
  EXPECT_LT(b.iae, a.iae);
  EXPECT_GT(b.peak, a.peak);
}

// Section 4.8's cascade: the true-plant design is worse for a step force (both loops
// already reject the constant part in steady state through the velocity loop).
TEST(StepDisturbance, TruePlantDesignOnSection48IsNotBetter) {
  const auto c = compare_position_designs(
      spec(1, 0.2, "constant_disturbance+sine_disturbance", {2, 3}, 1.5),
      spec(4, 0.2, "constant_disturbance+sine_disturbance", {3, 5}, 1.5), kMass, 30.0, 1e-3);
  EXPECT_EQ(c.ideal_response.sensitivity_zero_order, 1);
  EXPECT_EQ(c.true_plant_response.sensitivity_zero_order, 2);
  EXPECT_GT(c.true_plant_response.peak, c.ideal_response.peak);
  EXPECT_GT(c.true_plant_response.iae, c.ideal_response.iae);
}

// the field a bad argument is blamed on, "" when the call does not throw a FieldError
std::string blamed(double mass, double horizon, double dt) {
  const LoopDesign v = design_loop(spec(2, 0.2, "constant_disturbance"));
  try {
    step_disturbance_response(v, v, mass, horizon, dt);
  } catch (const util::FieldError& e) {
    return e.field();
  }
  return "";
}

TEST(StepDisturbance, RejectsMismatchedDelaysAndNamesBadArguments) {
  const LoopDesign v = design_loop(spec(2, 0.2, "constant_disturbance"));
  const LoopDesign p = design_loop(spec(3, 0.3, "constant_disturbance"));
  EXPECT_THROW(step_disturbance_response(v, p, kMass, 10.0, 1e-3), std::invalid_argument);
  EXPECT_THROW(step_disturbance_response(v, v, 0.0, 10.0, 1e-3), std::invalid_argument);
  EXPECT_EQ(blamed(0.0, 10.0, 1e-3), "mass");
  EXPECT_EQ(blamed(kMass, NAN, 1e-3), "horizon");
  EXPECT_EQ(blamed(kMass, 10.0, -1e-3), "dt");
  EXPECT_EQ(blamed(kMass, 1.0, 1e-3), "");
}

}  // namespace
}  // namespace sliderlab::control
