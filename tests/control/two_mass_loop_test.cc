// The loops around the two-mass plant (control::set_two_mass_compliance), checked against
// what is known of it without this code:
//   - Routh-Hurwitz on the delay-free P velocity loop: with the encoder on the load the
//     closed loop M_m M_l s^3 + M c s^2 + (M k + K c) s + K k is stable only for
//     K < K_crit = M^2 c k / (M_m M_l k - M c^2), crossing the axis at w^2 = K k / (M c);
//     with it on the motor (collocated) it is stable for every K > 0;
//   - a very stiff coupling is the rigid body the designs assume;
//   - Bullet: the two-mass rig driven by the same loop rings at the analysis' rightmost
//     closed-loop root, its envelope decaying or growing at that root's real part, where
//     the rigid model finds the loop stable either way.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <complex>
#include <string>
#include <vector>

#include "control/feedback_loop.h"
#include "control/loop_model.h"
#include "control/stability_verdict.h"
#include "scenario/loop_models.h"
#include "test_support.h"

namespace sliderlab {
namespace {

constexpr double kMotor = 2, kLoad = 3, kStiffness = 2000, kDamping = 2;  // the rig file's
constexpr double kMass = kMotor + kLoad;

control::PlantModel two_mass_plant(bool on_load, double stiffness = kStiffness,
                                   double damping = kDamping) {
  control::PlantModel plant{kMass, 0.0, kMass, 0.0};
  control::set_two_mass_compliance(plant, kMotor, kLoad, stiffness, damping, on_load);
  return plant;
}

double routh_critical_gain() {
  return kMass * kMass * kDamping * kStiffness /
         (kMotor * kLoad * kStiffness - kMass * kDamping * kDamping);
}

control::LoopModel p_velocity_loop(double gain, const control::PlantModel& plant) {
  return control::classical_velocity_loop(control::FeedbackLoop::pi(gain, 0.0), 1.0, plant);
}

TEST(TwoMassLoop, ALoadEncoderLosesStabilityAtTheRouthGainAndFrequency) {
  const double critical = routh_critical_gain();  // 8.3472 N s/m
  const control::PlantModel plant = two_mass_plant(true);
  EXPECT_TRUE(control::stability(p_velocity_loop(0.99 * critical, plant)).stable);
  EXPECT_FALSE(control::stability(p_velocity_loop(1.01 * critical, plant)).stable);
  const std::optional<control::CriticalGain> found =
      control::critical_gain(p_velocity_loop(1.0, plant));
  ASSERT_TRUE(found);
  EXPECT_NEAR(found->factor, critical, 1e-6 * critical);
  // at the critical gain the rightmost pair sits on the axis at the Routh frequency
  const control::Verdict at = control::stability(p_velocity_loop(critical, plant));
  ASSERT_FALSE(at.rightmost.roots.empty());
  const std::complex<double> root = at.rightmost.roots.front();
  EXPECT_NEAR(root.real(), 0.0, 1e-6);
  EXPECT_NEAR(std::abs(root.imag()), std::sqrt(critical * kStiffness / (kMass * kDamping)), 1e-6);
}

TEST(TwoMassLoop, AMotorEncoderIsStableForEveryGain) {
  const control::PlantModel plant = two_mass_plant(false);
  for (const double gain : {0.1, 1.0, 10.0, 100.0, 1e4})
    EXPECT_TRUE(control::stability(p_velocity_loop(gain, plant)).stable) << gain;
  EXPECT_FALSE(control::critical_gain(p_velocity_loop(1.0, plant)));
}

// c = 0: the open loop has poles on the axis at w_r = sqrt(k / m); the Nyquist contour,
// indented around them, agrees with Routh on the collocated cubic
// M m s^3 + K M_l s^2 + k M s + K k (stable, since M_l > m) and on the non-collocated
// one, M m s^3 + (M k) s + K k (a zero s^2 coefficient: two roots in the right half plane)
TEST(TwoMassLoop, AnUndampedCouplingIsIndentedAroundItsAxisPoles) {
  const control::Verdict v =
      control::stability(p_velocity_loop(4.0, two_mass_plant(false, kStiffness, 0.0)));
  const double reduced = kMotor * kLoad / kMass;
  ASSERT_EQ(v.open_loop_axis_poles.size(), 1u);
  EXPECT_NEAR(v.open_loop_axis_poles[0], std::sqrt(kStiffness / reduced), 1e-6);
  EXPECT_TRUE(v.stable);
  EXPECT_TRUE(v.nyquist_agrees);
  const control::Verdict on_load =
      control::stability(p_velocity_loop(4.0, two_mass_plant(true, kStiffness, 0.0)));
  EXPECT_EQ(on_load.unstable_roots, 2);
  EXPECT_EQ(on_load.nyquist_unstable, 2);
  EXPECT_TRUE(on_load.nyquist_agrees);
  EXPECT_TRUE(
      control::stability(p_velocity_loop(4.0, two_mass_plant(false))).open_loop_axis_poles.empty());
}

// the Smith loop of a delayed plant on a coupling 10^6 times as stiff as the rig's, with
// its damping ratio (c grows as sqrt(k); with c kept the resonance's peak, Q = 24000,
// would reach |L| = 1 however high it lies)
TEST(TwoMassLoop, AStiffCouplingIsTheRigidBody) {
  const control::TransferFunction c0v = control::FeedbackLoop::pi(2.0, 0.0);
  control::PlantModel rigid{kMass, 0.2, kMass, 0.2};
  for (const bool on_load : {false, true}) {
    control::PlantModel stiff = two_mass_plant(on_load, 1e6 * kStiffness, 1e3 * kDamping);
    stiff.delay = stiff.model_delay = 0.2;
    const control::LoopAnalysis a = control::analyze(control::smith_velocity_loop(c0v, stiff));
    const control::LoopAnalysis b = control::analyze(control::smith_velocity_loop(c0v, rigid));
    EXPECT_TRUE(a.verdict.stable);
    EXPECT_NEAR(a.margins.phase_margin, b.margins.phase_margin, 1e-4) << on_load;
    EXPECT_NEAR(a.margins.gain_crossover_omega, b.margins.gain_crossover_omega, 1e-4) << on_load;
    EXPECT_NEAR(a.margins.gain_margin, b.margins.gain_margin, 1e-3 * b.margins.gain_margin)
        << on_load;
  }
}

// the velocity over [from, from + 2) s
std::vector<double> window(const sim::RunResult& run, double from) {
  std::vector<double> v;
  for (const sim::TraceRow& row : run.trace.rows)
    if (row.t >= from && row.t < from + 2) v.push_back(row.v);
  return v;
}

double swing(const std::vector<double>& v) {
  return *std::max_element(v.begin(), v.end()) - *std::min_element(v.begin(), v.end());
}

// rad/s, from the crossings of the window's mean (two a period)
double ringing_frequency(const std::vector<double>& v) {
  double mean = 0;
  for (const double x : v) mean += x / static_cast<double>(v.size());
  int crossings = 0;
  for (size_t i = 1; i < v.size(); ++i) crossings += (v[i - 1] - mean) * (v[i] - mean) < 0;
  return 2 * M_PI * crossings / 2.0 / 2.0;
}

// the rig file's coupling, no friction, no delay: the P velocity loop of the Routh test
// at 0.8 and 1.25 of its critical gain, simulated in Bullet
TEST(TwoMassLoop, BulletRingsAtTheRightmostRootWhereTheRigidModelSeesNothing) {
  const double critical = routh_critical_gain();
  for (const double factor : {0.8, 1.25}) {
    const std::string gain = std::to_string(factor * critical);
    const scenario::Scenario s = testing::load_scenario(
        "[scenario]\nrig = " + testing::kSourceDir +
        "/models/two_mass_rig.ini\nduration = 20\n[plant]\ndelay = 0\n[friction]\nmodel = "
        "none\n[load_friction]\nmodel = none\n[load]\nencoder = load\n[controller]\ntype = "
        "p-p\nmode = velocity\n[velocity_loop]\nP = " +
        gain +
        "\nmass_normalised = false\n[observer]\nenabled = false\n[velocity_reference]\nshape = "
        "step\namplitude = 0.1\n");
    EXPECT_TRUE(control::analyze(scenario::loop_models(s).velocity).verdict.stable);
    const control::LoopAnalysis compliant =
        control::analyze(scenario::two_mass_loop_models(s)->velocity);
    EXPECT_EQ(compliant.verdict.stable, factor < 1) << factor;
    const std::complex<double> root = compliant.verdict.rightmost.roots.front();
    const sim::RunResult run = testing::run(s);
    // the envelope over 10 s grows by e^{10 Re(root)}; the ringing is at Im(root) (about
    // 41 rad/s: 13 periods in a window of 2 s, sampled at 1 kHz)
    const std::vector<double> early = window(run, 5), late = window(run, 15);
    EXPECT_NEAR(std::log(swing(late) / swing(early)) / 10, root.real(), 0.1 * std::abs(root.real()))
        << factor;
    EXPECT_NEAR(ringing_frequency(late), std::abs(root.imag()), 0.03 * std::abs(root.imag()))
        << factor;
  }
}

}  // namespace
}  // namespace sliderlab
