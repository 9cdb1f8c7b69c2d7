// The two-mass rig against the analytic two-mass values: the coupled mode oscillates at
// the resonance w_r = sqrt(k (1/M_m + 1/M_l)), and with the motor held (stiction far
// above the coupling force) the load alone oscillates at the anti-resonance
// w_ar = sqrt(k/M_l), where the motor's force-to-position response has its zero.
//
// The coupling is an explicit force pair under semi-implicit Euler: per mode the one-tick
// map has trace 2 - w^2 dt^2 and determinant 1, so a mode of w comes out at
// 2 asin(w dt/2)/dt = w (1 + (w dt)^2/24 + ...): too fast by that second-order term, with
// no numerical damping. The measured frequencies must sit within 10 % of that term above
// the analytic ones. A swept sine of the open loop (the motor's position per unit force,
// the rigid-body drift fitted out) follows the analytic two-mass response within 1 %,
// with its dip at w_ar and its peak at w_r.
#include "sim/two_mass_rig.h"

#include <gtest/gtest.h>

#include <Eigen/Dense>
#include <cmath>
#include <complex>
#include <vector>

#include "friction/registry.h"
#include "scenario/build.h"
#include "sim/rig.h"
#include "test_support.h"
#include "util/field_error.h"

namespace sliderlab {
namespace {

std::unique_ptr<friction::FrictionModel> model(const std::string& name,
                                               friction::ParameterValues values = {}) {
  return friction::make_model(*friction::find_model(name), std::move(values),
                              friction::ZeroSpeedMode::stick);
}

// angular frequency from the first and last upward zero crossing, rad/s
double frequency(const std::vector<double>& x, double dt) {
  std::vector<double> crossings;
  for (size_t k = 1; k < x.size(); ++k)
    if (x[k - 1] < 0 && x[k] >= 0)
      crossings.push_back((static_cast<double>(k) - x[k] / (x[k] - x[k - 1])) * dt);
  return 2 * M_PI * static_cast<double>(crossings.size() - 1) /
         (crossings.back() - crossings.front());
}

void expect_second_order_above(double measured, double w, double dt) {
  const double term = w * w * dt * dt / 24;
  EXPECT_GT(measured / w - 1, 0.9 * term) << "measured " << measured << " analytic " << w;
  EXPECT_LT(measured / w - 1, 1.1 * term) << "measured " << measured << " analytic " << w;
}

constexpr double kMotorMass = 1.0, kLoadMass = 3.0, kStiffness = 400.0, kDt = 1e-3;

sim::RigParameters two_mass(double initial_velocity = 0.0) {
  sim::RigParameters p{.mass = kMotorMass, .dt = kDt, .initial_velocity = initial_velocity};
  p.two_mass = {.load_mass = kLoadMass, .stiffness = kStiffness};
  return p;
}

TEST(TwoMassRig, CoupledModeOscillatesAtTheResonance) {
  sim::Rig rig(two_mass(), model("none"), model("none"));
  const double force = 2.0;
  // the stretch x_l - x_m swings about -F M_l / (k (M_m + M_l))
  const double stretch_mean = -force * kLoadMass / (kStiffness * (kMotorMass + kLoadMass));
  std::vector<double> stretch;
  for (int k = 0; k < 20000; ++k) {
    stretch.push_back(rig.load_position() - rig.motor_position() - stretch_mean);
    rig.step(force);
  }
  const double w_r = sim::resonance(two_mass().two_mass, kMotorMass);
  EXPECT_NEAR(w_r, std::sqrt(kStiffness * (1 / kMotorMass + 1 / kLoadMass)), 1e-12);
  expect_second_order_above(frequency(stretch, kDt), w_r, kDt);
  // the centre of mass moves as one body of M_m + M_l under F
  const double t = rig.time();
  const double centre = (kMotorMass * rig.motor_position() + kLoadMass * rig.load_position()) /
                        (kMotorMass + kLoadMass);
  EXPECT_NEAR(centre, 0.5 * force / (kMotorMass + kLoadMass) * t * t, 1e-3 * centre);
}

TEST(TwoMassRig, LoadAgainstAHeldMotorOscillatesAtTheAntiResonance) {
  friction::ParameterValues stiction;
  stiction.set("a_c", friction::Coefficient(1e6));
  stiction.set("F_s", friction::Coefficient(1e6));
  // both bodies start at 0.1 m/s: stiction stops the motor in the first tick, the load
  // swings on the coupling against it
  sim::Rig rig(two_mass(0.1), model("stiction", stiction), model("none"));
  std::vector<double> load;
  rig.step(0.0);
  const double motor_at_rest = rig.motor_position();
  for (int k = 0; k < 20000; ++k) {
    load.push_back(rig.load_position() - motor_at_rest);
    rig.step(0.0);
    ASSERT_EQ(rig.motor_position(), motor_at_rest);
    ASSERT_EQ(rig.motor_velocity(), 0.0);
  }
  const double w_ar = sim::anti_resonance(two_mass().two_mass);
  EXPECT_NEAR(w_ar, std::sqrt(kStiffness / kLoadMass), 1e-12);
  expect_second_order_above(frequency(load, kDt), w_ar, kDt);
}

// |X_m/F|(w) from driving the motor with F sin(w t): least squares of the motor's position
// over the last half of the run against 1, t, sin, cos (the rigid-body drift removed)
double motor_gain(double w, double damping) {
  sim::RigParameters p = two_mass();
  p.two_mass.damping = damping;
  sim::Rig rig(p, model("none"), model("none"));
  const int ticks = 20000, from = 10000;
  Eigen::MatrixXd basis(ticks - from, 4);
  Eigen::VectorXd x(ticks - from);
  for (int k = 0; k < ticks; ++k) {
    const double t = k * kDt;
    if (k >= from) {
      basis.row(k - from) << 1.0, t, std::sin(w * t), std::cos(w * t);
      x(k - from) = rig.motor_position();
    }
    rig.step(std::sin(w * t));
  }
  const Eigen::VectorXd fit = basis.colPivHouseholderQr().solve(x);
  return std::hypot(fit(2), fit(3));
}

TEST(TwoMassRig, SweptSineShowsTheAntiResonanceZeroAndTheResonancePeak) {
  // X_m/F = (M_l s^2 + c s + k) / (s^2 (M_m M_l s^2 + c (M_m + M_l) s + k (M_m + M_l)))
  const double c = 4.0;  // N s/m: the transient decays in about 1/(zeta w_r) = 0.4 s
  const auto analytic = [&](double w) {
    const std::complex<double> s(0, w);
    return std::abs((kLoadMass * s * s + c * s + kStiffness) /
                    (s * s *
                     (kMotorMass * kLoadMass * s * s + c * (kMotorMass + kLoadMass) * s +
                      kStiffness * (kMotorMass + kLoadMass))));
  };
  const double w_ar = sim::anti_resonance(two_mass().two_mass);
  const double w_r = sim::resonance(two_mass().two_mass, kMotorMass);
  for (const double w : {0.5 * w_ar, w_ar, 0.5 * (w_ar + w_r), w_r, 2 * w_r}) {
    // first order in dt through the explicit damper: a few c dt/M_m = 4e-3 at most
    EXPECT_NEAR(motor_gain(w, c) / analytic(w), 1, 1e-2) << "w = " << w;
  }
  // the dip and the peak against the rigid body's 1/((M_m + M_l) w^2): at w_ar the motor
  // barely moves (0.15 of it, analytically), at w_r it swings 13 times as far
  const auto relative = [&](double w) {
    return motor_gain(w, c) * (kMotorMass + kLoadMass) * w * w;
  };
  EXPECT_LT(relative(w_ar), 0.2);
  EXPECT_GT(relative(w_r), 10);
}

TEST(TwoMassRig, TheEncoderReadsItsSideAndEachBodyHasItsFriction) {
  friction::ParameterValues coulomb;
  coulomb.set("a_c", friction::Coefficient(0.5));
  sim::RigParameters p = two_mass();
  p.two_mass.encoder = sim::EncoderSide::load;
  sim::Rig rig(p, model("none"), model("coulomb", coulomb));
  for (int k = 0; k < 3000; ++k) rig.step(5.0);
  EXPECT_EQ(rig.position(), rig.load_position());
  EXPECT_EQ(rig.velocity(), rig.load_velocity());
  EXPECT_NE(rig.position(), rig.motor_position());
  EXPECT_EQ(rig.last_friction(), rig.last_load_friction());
  EXPECT_EQ(rig.last_motor_friction(), 0.0);
  EXPECT_EQ(rig.last_load_friction(), 0.5);  // sliding forward: Coulomb level
}

// the trace gives each body's friction and F their sum (what the rigid-model observer
// estimates): a 5 N open-loop drive, Coulomb 0.3 N on the motor and 0.5 N on the load, so
// both slide forward at their Coulomb levels once the start's ringing has passed
TEST(TwoMassRig, TheTraceGivesEachBodysFrictionAndTheirSumAsF) {
  const scenario::Scenario s = testing::load_scenario(
      "[scenario]\nrig = " + testing::kSourceDir +
      "/models/two_mass_rig.ini\nduration = 5\n[controller]\ntype = open_loop\n"
      "[drive]\namplitude = 5\n[observer]\nenabled = false\n[friction]\nmodel = coulomb\n"
      "a_c = 0.3\n[load_friction]\nmodel = coulomb\na_c = 0.5\n[plant]\ndelay = 0\n");
  const sim::RunResult run = testing::run(s);
  ASSERT_EQ(run.trace.extras, sim::kTraceLoad);
  for (const sim::TraceRow& row : run.trace.rows) {
    ASSERT_EQ(row.F, row.F_motor + row.F_load) << row.t;
    if (row.t < 4) continue;
    EXPECT_EQ(row.F_motor, 0.3) << row.t;
    EXPECT_EQ(row.F_load, 0.5) << row.t;
  }
}

TEST(TwoMassRig, RefusesAMissingLoadFrictionAndATooStiffCoupling) {
  EXPECT_THROW(sim::Rig(two_mass(), model("none")), std::invalid_argument);
  sim::TwoMassSpec stiff{.load_mass = 1.0, .stiffness = 3e6};  // w_r dt = 2.4
  EXPECT_THROW(sim::check_two_mass(stiff, 1.0, 1e-3), util::FieldError);
  EXPECT_NO_THROW(sim::check_two_mass(stiff, 1.0, 1e-4));
  EXPECT_THROW(sim::check_two_mass({.load_mass = -1, .stiffness = 1}, 1.0, 1e-3), util::FieldError);
}

TEST(TwoMassRig, ScenarioRigFileGivesTheResonanceInTheTrace) {
  // the rig file through the scenario keys: an open-loop step on the motor, encoder on it
  const scenario::Scenario s = testing::load_scenario(
      "[scenario]\nrig = " + testing::kSourceDir +
      "/models/two_mass_rig.ini\nduration = 10\n[controller]\ntype = open_loop\n"
      "[drive]\namplitude = 1\n[observer]\nenabled = false\n[friction]\nmodel = none\n"
      "[load_friction]\nmodel = none\n[load]\ndamping = 0\n[plant]\ndelay = 0\n");
  ASSERT_TRUE(s.two_mass_rig());
  const sim::RunResult run = testing::run(s);
  // the motor's offset from the centre of mass, -(M_l/M) (x_l - x_m), swings about
  // F M_l^2/(k M^2) at w_r; the centre after k ticks of semi-implicit Euler is at
  // (F/M) dt^2 k (k + 1)/2
  const double force = 1.0, total = s.mass + s.two_mass.load_mass;
  const double w_r = sim::resonance(s.two_mass, s.mass);
  const double mean =
      force * s.two_mass.load_mass * s.two_mass.load_mass / (s.two_mass.stiffness * total * total);
  std::vector<double> relative;
  for (size_t k = 0; k < run.trace.rows.size(); ++k) {
    const double ticks = static_cast<double>(k);
    const double centre = 0.5 * force / total * s.dt * s.dt * ticks * (ticks + 1);
    relative.push_back(run.trace.rows[k].p - centre - mean);
  }
  expect_second_order_above(frequency(relative, s.dt), w_r, s.dt);
}

}  // namespace
}  // namespace sliderlab
