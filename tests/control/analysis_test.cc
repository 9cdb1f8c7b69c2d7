// Stability analysis: quasi-polynomial algebra, margins known on paper, root counts against
// Lambert W, the thesis' Smith designs, and the verdict against simulation.
#include "control/analysis.h"

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <numbers>

#include "control/feedback_loop.h"
#include "scenario/loop_models.h"
#include "test_support.h"

namespace sliderlab {
namespace {

using control::LoopModel;
using control::PlantModel;
using control::Polynomial;
using control::QuasiPolynomial;
using control::TransferFunction;
using cd = std::complex<double>;
constexpr double kPi = std::numbers::pi;
constexpr double kMarginTolerance = 1e-6;  // the paper values, rad, s or ratio

// principal branch of Lambert W by Halley's iteration (start near the branch point)
cd lambert_w0(cd z) {
  cd w = std::abs(z) < 0.3 ? z : -1.0 + std::sqrt(2.0 * (std::exp(1.0) * z + 1.0));
  for (int i = 0; i < 100; ++i) {
    const cd e = std::exp(w);
    const cd f = w * e - z;
    const cd step = f / (e * (w + 1.0) - (w + 2.0) * f / (2.0 * w + 2.0));
    w -= step;
    if (std::abs(step) < 1e-15 * (1.0 + std::abs(w))) break;
  }
  return w;
}

// L = K e^{-Td s}/s as a loop with the integrator as its open-loop mode
LoopModel delayed_integrator(double K, double Td) {
  return {"test", QuasiPolynomial(Polynomial{K}, Td), QuasiPolynomial(Polynomial{0.0, 1.0}),
          Polynomial{1.0}, "K e^{-Td s}/s"};
}

TEST(QuasiPolynomial, MergesEqualDelaysAndEvaluates) {
  const QuasiPolynomial a(Polynomial{1.0, 1.0});        // s + 1
  const QuasiPolynomial b(Polynomial{2.0}, 0.5);        // 2 e^{-0.5 s}
  const QuasiPolynomial sum = a + b + b - b * 2.0 + b;  // s + 1 + 2 e^{-0.5 s}
  ASSERT_EQ(sum.terms().size(), 2u);
  const cd s(0.3, 1.7);
  EXPECT_NEAR(std::abs(sum(s) - (s + 1.0 + 2.0 * std::exp(-0.5 * s))), 0.0, 1e-14);
  const QuasiPolynomial product = a * b;  // (s + 1) 2 e^{-0.5 s}
  EXPECT_NEAR(std::abs(product(s) - (s + 1.0) * 2.0 * std::exp(-0.5 * s)), 0.0, 1e-14);
  // derivative against a central difference
  const cd h(1e-6, 0.0);
  const cd numeric = (sum(s + h) - sum(s - h)) / (2.0 * h);
  EXPECT_NEAR(std::abs(sum.derivative(s) - numeric), 0.0, 1e-8);
  EXPECT_TRUE((a - a).is_zero());
}

TEST(QuasiPolynomial, OrderAtOriginSeesCancellingDelays) {
  // s (1 - e^{-s}) has a double zero at 0; s^2 - 0.8 s + (4.8 s + 4)(1 - e^{-0.2 s}) too
  const QuasiPolynomial s_poly(Polynomial{0.0, 1.0});
  const QuasiPolynomial window = s_poly - s_poly.delayed(1.0);
  EXPECT_EQ(window.order_at_origin(), 2);
  const QuasiPolynomial n(Polynomial{4.0, 4.8});
  const QuasiPolynomial den = QuasiPolynomial(Polynomial{0.0, -0.8, 1.0}) + n - n.delayed(0.2);
  EXPECT_EQ(den.order_at_origin(), 2);
  EXPECT_EQ(QuasiPolynomial(Polynomial{1.0, 1.0}).order_at_origin(), 0);
}

TEST(RootCount, PolynomialsAndAxisRoots) {
  // (s - 1)(s + 2)(s^2 + s + 1): one zero on the right
  const Polynomial p = Polynomial{-1.0, 1.0} * Polynomial{2.0, 1.0} * Polynomial{1.0, 1.0, 1.0};
  EXPECT_EQ(control::count_zeros_right_of(p).right, 1);
  EXPECT_EQ(control::count_zeros_right_of(p, 1.5).right, 0);
  EXPECT_EQ(control::count_zeros_right_of(p, -1.5).right, 3);
  // (s^2 + 4)(s + 1): zeros at +-2j on the axis, none to the right
  const control::ZeroCount axis =
      control::count_zeros_right_of(Polynomial{4.0, 0.0, 1.0} * Polynomial{1.0, 1.0});
  EXPECT_EQ(axis.right, 0);
  ASSERT_EQ(axis.on_line.size(), 1u);
  EXPECT_NEAR(axis.on_line.front(), 2.0, 1e-6);
  // s (s + e^{-0.2 s}): the zero at the origin is on the axis, the rest on the left
  const QuasiPolynomial origin =
      QuasiPolynomial(Polynomial{0.0, 0.0, 1.0}) + QuasiPolynomial(Polynomial{0.0, 1.0}, 0.2);
  const control::ZeroCount at_origin = control::count_zeros_right_of(origin);
  EXPECT_EQ(at_origin.right, 0);
  ASSERT_EQ(at_origin.on_line.size(), 1u);
  EXPECT_NEAR(at_origin.on_line.front(), 0.0, 1e-9);
}

TEST(RootCount, NeutralQuasiPolynomialIsRefused) {
  const QuasiPolynomial neutral =
      QuasiPolynomial(Polynomial{1.0, 1.0}) + QuasiPolynomial(Polynomial{0.0, 0.5}, 0.1);
  EXPECT_THROW(control::count_zeros_right_of(neutral), std::invalid_argument);
}

// s + P e^{-Td s}: the rightmost root is W0(-P Td)/Td; stable iff P Td < pi/2
TEST(RootCount, DelayedIntegratorMatchesLambertW) {
  const double Td = 0.2;
  for (double P : {1.0, 4.0, 7.0, 7.8, 7.9, 9.0, 15.0}) {
    SCOPED_TRACE("P = " + std::to_string(P));
    const QuasiPolynomial q =
        QuasiPolynomial(Polynomial{0.0, 1.0}) + QuasiPolynomial(Polynomial{P}, Td);
    const cd expected = lambert_w0(cd(-P * Td, 0.0)) / Td;
    ASSERT_LT(std::abs(expected * std::exp(expected * Td) + P), 1e-9);
    const control::RightmostRoots rightmost = control::rightmost_roots(q);
    ASSERT_FALSE(rightmost.roots.empty());
    EXPECT_TRUE(rightmost.verified);
    EXPECT_NEAR(rightmost.roots.front().real(), expected.real(), 1e-8);
    EXPECT_NEAR(rightmost.roots.front().imag(), std::abs(expected.imag()), 1e-8);
    // P Td < pi/2 stable, else one conjugate pair per crossing: two zeros
    EXPECT_EQ(control::count_zeros_right_of(q).right, P * Td < kPi / 2 ? 0 : 2);
  }
}

TEST(Margins, DelayedIntegratorMatchesThePaper) {
  for (const auto& [K, Td] : {std::pair{1.0, 0.2}, {4.0, 0.2}, {2.0, 0.5}, {0.3, 1.0}}) {
    SCOPED_TRACE("K = " + std::to_string(K) + ", Td = " + std::to_string(Td));
    const control::Margins m = control::margins(delayed_integrator(K, Td).loop());
    EXPECT_NEAR(m.gain_crossover_omega, K, kMarginTolerance);
    EXPECT_NEAR(m.phase_margin, kPi / 2 - K * Td, kMarginTolerance);
    // extra delay PM/wc; the total delay the loop tolerates is Td + that = pi/(2K)
    EXPECT_NEAR(m.delay_margin, (kPi / 2 - K * Td) / K, kMarginTolerance);
    EXPECT_NEAR(Td + m.delay_margin, kPi / (2 * K), kMarginTolerance);
    EXPECT_NEAR(m.phase_crossover_omega, kPi / (2 * Td), kMarginTolerance);
    EXPECT_NEAR(m.gain_margin, kPi / (2 * K * Td), kMarginTolerance);
  }
  // without delay: no phase crossover, delay margin pi/(2K)
  const control::Margins m = control::margins(delayed_integrator(2.0, 0.0).loop());
  EXPECT_TRUE(std::isinf(m.gain_margin));
  EXPECT_NEAR(m.delay_margin, kPi / 4, kMarginTolerance);
  EXPECT_NEAR(m.phase_margin, kPi / 2, kMarginTolerance);
}

TEST(Verdict, NyquistAgreesWithTheRootCountOnBothSidesOfTheCriticalGain) {
  const double Td = 0.2, critical = kPi / (2 * Td);
  for (double factor : {0.5, 0.99, 1.01, 2.0, 4.0}) {
    SCOPED_TRACE("factor = " + std::to_string(factor));
    const control::Verdict v = control::stability(delayed_integrator(factor * critical, Td));
    EXPECT_EQ(v.stable, factor < 1);
    EXPECT_TRUE(v.nyquist_agrees);
    EXPECT_EQ(v.origin_poles, 1);
  }
}

// C0v = (4.8 s + 4)/(s - 0.8) (section 4.5) is unstable; the predictor must stabilise it
TEST(Verdict, SmithPredictorStabilisesAnUnstableInternalController) {
  const TransferFunction c0v = TransferFunction::from_descending({4.8, 4}, {1, -0.8});
  const TransferFunction t0v = TransferFunction::from_descending({4.8, 4}, {1, 4, 4});
  const TransferFunction c0p = TransferFunction::from_descending({7.8, 9}, {1, -1.8});
  const PlantModel plant{5.0, 0.2, 5.0, 0.2};
  const LoopModel velocity = control::smith_velocity_loop(c0v, plant);
  const control::Verdict v = control::stability(velocity);
  EXPECT_TRUE(v.stable);
  EXPECT_TRUE(v.nyquist_agrees);
  EXPECT_EQ(v.origin_poles, 2);  // the window term cancels C0v's pole: integral action
  // matched models: the closed loop is T0v's (s + 2)^2, delay-free
  EXPECT_FALSE(velocity.characteristic().has_delays());
  ASSERT_FALSE(v.rightmost.roots.empty());
  EXPECT_NEAR(v.rightmost.roots.front().real(), -2.0, 1e-6);
  EXPECT_EQ(v.rightmost.multiplicity.front(), 2);

  const LoopModel position = control::smith_position_loop(c0p, c0v, t0v, plant);
  const control::Verdict p = control::stability(position);
  EXPECT_TRUE(p.stable);
  EXPECT_TRUE(p.nyquist_agrees);
  EXPECT_EQ(p.open_loop_unstable, 1);  // C_p itself is unstable: one counterclockwise turn
  EXPECT_EQ(p.encirclements, -1);

  // Clearing the denominators of 1 + C_p T_v/s blindly keeps C0p's denominator s - 1.8 as a
  // factor of the "characteristic": a root at 1.8 that is no mode of the realisation.
  const control::QuasiRational one{Polynomial{1.0}, Polynomial{1.0}};
  const control::QuasiRational c0 = control::QuasiRational::from(c0p);
  const control::QuasiRational predictor{QuasiPolynomial(t0v.den) - QuasiPolynomial(t0v.num, 0.2),
                                         t0v.den * Polynomial{0.0, 1.0}};
  const control::QuasiRational inner = one + c0 * predictor;
  const control::QuasiRational naive_cp{c0.num * inner.den, c0.den * inner.num};
  const control::QuasiRational tv{QuasiPolynomial(c0v.num, 0.2), velocity.characteristic()};
  const control::QuasiRational naive_loop =
      naive_cp * tv * control::QuasiRational{Polynomial{1.0}, Polynomial{0.0, 1.0}};
  const QuasiPolynomial naive = naive_loop.den + naive_loop.num;
  EXPECT_LT(std::abs(naive(cd(1.8, 0.0))), 1e-9 * naive.magnitude(cd(1.8, 0.0)));
  EXPECT_GE(control::count_zeros_right_of(naive, 1e-6).right, 1);
}

// ---------------------------------------------------------------------------------------
// the scenario's loops, as `sliderlab analyze` builds them

using scenario::ScenarioLoops;

ScenarioLoops loops_of(const scenario::Scenario& s) {
  return scenario::loop_models(s);
}

// whole-cascade verdict: the position loop's characteristic holds the velocity loop's
bool cascade_stable(const ScenarioLoops& l) {
  return control::stability(l.position ? *l.position : l.velocity, false).stable;
}

const std::string kBaseline =
    "[scenario]\nname = pp\nduration = 40\n[friction]\nmodel = none\n[observer]\n"
    "enabled = false\n[controller]\ntype = p-p\n[limits]\nmax_velocity = 50\n";

// max |error| over [from, to) s: position error in position mode, velocity error otherwise
double envelope(const sim::RunResult& r, bool position, double from, double to) {
  double peak = 0;
  for (const auto& row : r.trace.rows)
    if (row.t >= from && row.t < to)
      peak = std::max(peak, std::abs(position ? row.r_p - row.p : row.v_ref - row.v));
  return peak;
}

// below the critical gain the run settles, above it the error grows (or the run diverges)
void expect_simulation_agrees(const scenario::Scenario& s, bool stable) {
  const sim::RunResult r = testing::run(s);
  const bool position = s.position_mode();
  const double early = envelope(r, position, 5, 15);
  const double late = envelope(r, position, s.duration - 10, s.duration);
  if (stable) {
    EXPECT_FALSE(r.diverged) << r.divergence;
    EXPECT_LT(late, 0.5 * early);
  } else {
    EXPECT_TRUE(r.diverged || late > 2.0 * early) << "early " << early << ", late " << late;
  }
}

TEST(Verdict, PvelocityCriticalGainAgreesWithSimulation) {
  const double critical = kPi / (2 * 0.2);  // mass-normalised P loop, Td = 0.2 s
  for (double factor : {0.95, 1.05}) {
    SCOPED_TRACE("factor = " + std::to_string(factor));
    const scenario::Scenario s = testing::load_scenario(
        kBaseline, {"--controller.mode=velocity", "--velocity_reference.shape=step",
                    "--velocity_loop.P=" + std::to_string(factor * critical)});
    const ScenarioLoops loops = loops_of(s);
    const control::Margins m = control::margins(loops.velocity.loop());
    // below: the first crossing above the gain; above: the one the gain must drop back to
    const double k = factor < 1 ? m.gain_margin : m.lower_gain_margin;
    EXPECT_NEAR(s.velocity_loop.P * k, critical, 1e-9);
    const bool stable = cascade_stable(loops);
    EXPECT_EQ(stable, factor < 1);
    expect_simulation_agrees(s, stable);
  }
}

TEST(Verdict, PpositionCriticalGainAgreesWithSimulation) {
  // Pv = 4 fixed; the position gain's critical value from the position loop's gain margin
  const scenario::Scenario nominal =
      testing::load_scenario(kBaseline, {"--velocity_loop.P=4", "--position_loop.P=0.75"});
  const ScenarioLoops loops = loops_of(nominal);
  const double critical = 0.75 * control::margins(loops.position->loop()).gain_margin;
  EXPECT_NEAR(critical, 3.3241, 1e-3);
  for (double factor : {0.95, 1.05}) {
    SCOPED_TRACE("factor = " + std::to_string(factor));
    const scenario::Scenario s = testing::load_scenario(
        kBaseline,
        {"--velocity_loop.P=4", "--position_loop.P=" + std::to_string(factor * critical)});
    const bool stable = cascade_stable(loops_of(s));
    EXPECT_EQ(stable, factor < 1);
    expect_simulation_agrees(s, stable);
  }
  // the velocity gain's critical value with the position loop closed (L_u), checked by the
  // verdict on both sides
  const double k = control::margins(loops.actuator->loop()).gain_margin;
  EXPECT_TRUE(control::stability(loops.actuator->with_gain(0.99 * k), false).stable);
  EXPECT_FALSE(control::stability(loops.actuator->with_gain(1.01 * k), false).stable);
  EXPECT_LT(4 * k, kPi / (2 * 0.2));  // closing the position loop lowers Pv's limit
}

TEST(Verdict, PiPiThesisGainsAreStableAndNyquistAgrees) {
  const scenario::Scenario s = testing::load_scenario(
      kBaseline, {"--controller.type=pi-pi", "--velocity_loop.P=25.212", "--velocity_loop.I=2.225",
                  "--velocity_loop.mass_normalised=false", "--position_loop.P=0.842",
                  "--position_loop.I=0.276"});
  const ScenarioLoops loops = loops_of(s);
  for (const LoopModel& m : {loops.velocity, *loops.position, *loops.actuator}) {
    SCOPED_TRACE(m.name);
    const control::Verdict v = control::stability(m);
    EXPECT_TRUE(v.stable);
    EXPECT_TRUE(v.nyquist_agrees);
  }
}

struct ThesisDesign {
  std::string section;
  std::vector<std::string> keys;
};

class ThesisSmithDesigns : public ::testing::TestWithParam<ThesisDesign> {};

TEST_P(ThesisSmithDesigns, AreStableWithMatchedModels) {
  const scenario::Scenario s = testing::load_scenario(
      "[scenario]\nname = smith\n[friction]\nmodel = none\n", GetParam().keys);
  const ScenarioLoops loops = loops_of(s);
  std::vector<LoopModel> models{loops.velocity};
  if (loops.position) models.push_back(*loops.position);
  for (const LoopModel& m : models) {
    SCOPED_TRACE(m.name);
    const control::LoopAnalysis a = control::analyze(m);
    EXPECT_TRUE(a.verdict.stable);
    EXPECT_EQ(a.verdict.unstable_roots, 0);
    EXPECT_TRUE(a.verdict.nyquist_agrees);
    EXPECT_GT(a.margins.gain_margin, 1.0);
    EXPECT_GT(a.margins.phase_margin, 0.0);
    EXPECT_GT(a.margins.delay_margin, 0.0);
    ASSERT_FALSE(a.verdict.rightmost.roots.empty());
    EXPECT_LT(a.verdict.rightmost.roots.front().real(), 0.0);
  }
}

INSTANTIATE_TEST_SUITE_P(
    Thesis, ThesisSmithDesigns,
    ::testing::Values(
        ThesisDesign{"4_1", {"--velocity_loop.K=1", "--position_loop.K=3"}},
        ThesisDesign{"4_3",
                     {"--velocity_loop.objective=ramp", "--velocity_loop.K=1",
                      "--position_loop.objective=ramp", "--position_loop.K=5"}},
        ThesisDesign{"4_5",
                     {"--velocity_loop.objective=constant_disturbance", "--velocity_loop.K=2",
                      "--position_loop.objective=constant_disturbance", "--position_loop.K=3"}},
        ThesisDesign{"4_7",
                     {"--velocity_loop.objective=constant_disturbance+ramp_disturbance",
                      "--velocity_loop.K=1", "--velocity_loop.alpha4=0.5",
                      "--position_loop.objective=constant_disturbance+ramp_disturbance",
                      "--position_loop.K=3.5", "--position_loop.alpha4=1.5"}},
        ThesisDesign{"4_8",
                     {"--velocity_loop.objective=constant_disturbance+sine_disturbance",
                      "--velocity_loop.K=1", "--velocity_loop.alpha4=2", "--velocity_loop.alpha5=3",
                      "--velocity_loop.wd=1.5",
                      "--position_loop.objective=constant_disturbance+sine_disturbance",
                      "--position_loop.K=4", "--position_loop.alpha4=3", "--position_loop.alpha5=5",
                      "--position_loop.wd=1.5"}},
        ThesisDesign{"4_9", {"--velocity_loop.K=2", "--position_loop.K=4"}},
        ThesisDesign{"4_10", {"--velocity_loop.K=1", "--position_loop.K=5"}},
        ThesisDesign{"4_11",
                     {"--controller.mode=velocity",
                      "--velocity_loop.objective=constant_disturbance", "--velocity_loop.K=1"}}),
    [](const auto& param_info) { return "section_" + param_info.param.section; });

// The predictor's model of the delay is 0: C_v = M C0v, a P loop with gain K on the delayed
// integrator; K = 10 > pi/(2 Td) must be unstable and diverge in simulation.
TEST(Verdict, MismatchedModelDelayIsUnstableAndDiverges) {
  const scenario::Scenario s = testing::load_scenario(
      "[scenario]\nname = mismatch\nduration = 20\n[friction]\nmodel = none\n[observer]\n"
      "enabled = false\n[controller]\nmode = velocity\nmodel_delay = 0\n[velocity_loop]\nK = 10\n"
      "[velocity_reference]\nshape = step\n[limits]\nmax_velocity = 50\n");
  const control::Verdict v = control::stability(loops_of(s).velocity);
  EXPECT_FALSE(v.stable);
  EXPECT_EQ(v.unstable_roots, 2);
  EXPECT_TRUE(v.nyquist_agrees);
  ASSERT_FALSE(v.rightmost.roots.empty());
  EXPECT_GT(v.rightmost.roots.front().real(), 0.5);
  EXPECT_TRUE(testing::run(s).diverged);

  // the same design with the right model is stable, and a 10 % delay error is tolerated
  EXPECT_TRUE(cascade_stable(loops_of(
      testing::load_scenario("[controller]\nmode = velocity\n[velocity_loop]\nK = 10\n"))));
  EXPECT_TRUE(cascade_stable(loops_of(testing::load_scenario(
      "[controller]\nmode = velocity\nmodel_delay = 0.18\n[velocity_loop]\nK = 2\n"))));
}

TEST(Verdict, MismatchedPositionLoopIsUnstable) {
  // thesis 4.5 designs with a predictor that ignores the delay, high position gain
  const scenario::Scenario s = testing::load_scenario(
      "[controller]\nmodel_delay = 0\n[velocity_loop]\nobjective = constant_disturbance\nK = 6\n"
      "[position_loop]\nobjective = constant_disturbance\nK = 6\n");
  const ScenarioLoops loops = loops_of(s);
  const control::Verdict v = control::stability(*loops.position);
  EXPECT_FALSE(v.stable);
  EXPECT_TRUE(v.nyquist_agrees);
}

}  // namespace
}  // namespace sliderlab
