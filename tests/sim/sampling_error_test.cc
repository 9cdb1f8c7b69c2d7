// Friction-free, the loop against its exact continuous closed loop, and how the error
// splits between the plant's integration (scenario.dt) and the controller's sample
// (controller.sample_time). The exact response is the Smith cascade's
//
//   p = T0p T0v e^{-Td s} r + (1 - T0v e^{-Td s}) (1 - T0p T0v e^{-Td s}) d / (M s^2)
//
// evaluated term by term as impulse responses of rational functions (the step's 1/s and
// the sine's w/(s^2 + w^2) included) through the matrix exponential, each shifted by its
// whole delays: no simulation in it. For 4.1 it is checked against the closed form of
// step_response_test.cc first.
#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>
#include <unsupported/Eigen/MatrixFunctions>

#include "control/state_space.h"
#include "scenario/build.h"
#include "test_support.h"

namespace sliderlab::sim {
namespace {

using control::Polynomial;
using control::StateSpace;
using control::TransferFunction;

constexpr double kGrid = 1e-3;  // where the runs are compared, s

StateSpace chain(const std::vector<TransferFunction>& factors) {
  StateSpace out = control::realise(factors.front());
  for (size_t i = 1; i < factors.size(); ++i)
    out = control::series(out, control::realise(factors[i]));
  return out;
}

// adds scale * (impulse response of the strictly proper chain), delayed by `shift` points
void add_impulse(std::vector<double>& p, const StateSpace& g, double scale, size_t shift) {
  const Eigen::MatrixXd phi = (g.A * kGrid).exp();
  Eigen::VectorXd x = g.B;
  for (size_t k = shift; k < p.size(); ++k) {
    p[k] += scale * g.C.dot(x);
    x = phi * x;
  }
}

struct Exact {
  std::vector<double> p;
  double peak = 0;
};

Exact exact_response(const scenario::Scenario& s, size_t points) {
  const auto loops = scenario::design_loops(s);
  const TransferFunction t0v = loops.front().design.T0;
  const TransferFunction t0p = loops.back().design.T0;
  const TransferFunction integrator{Polynomial{1.0}, Polynomial::monomial(1)};
  const size_t delay = static_cast<size_t>(std::lround(s.delay / kGrid));
  Exact out{std::vector<double>(points, 0.0)};
  const double step = s.position_reference.amplitude;
  add_impulse(out.p, chain({t0p, t0v, integrator}), step, delay);
  if (s.disturbance.shape == SignalShape::sine) {
    const double w = s.disturbance.frequency;
    const TransferFunction sine{Polynomial{w}, Polynomial::from_descending({1.0, 0.0, w * w})};
    const TransferFunction plant{Polynomial{1.0 / s.mass}, Polynomial::monomial(2)};
    const double a = s.disturbance.amplitude;
    add_impulse(out.p, chain({plant, sine}), a, 0);
    add_impulse(out.p, chain({t0v, plant, sine}), -a, delay);
    add_impulse(out.p, chain({t0p, t0v, plant, sine}), -a, delay);
    add_impulse(out.p, chain({t0p, t0v, t0v, plant, sine}), a, 2 * delay);
  }
  for (double x : out.p) out.peak = std::max(out.peak, std::abs(x));
  return out;
}

// the run's p on the comparison grid
std::vector<double> run_on_grid(const std::string& file, double dt, double sample_time) {
  const auto result =
      testing::run_file(file, {"--friction.model=none", "--observer.enabled=false",
                               "--scenario.dt=" + std::to_string(dt),
                               "--controller.sample_time=" + std::to_string(sample_time)});
  EXPECT_FALSE(result.diverged);
  const size_t every = static_cast<size_t>(std::lround(kGrid / dt));
  std::vector<double> p;
  for (size_t k = 0; k < result.trace.rows.size(); k += every) p.push_back(result.trace.rows[k].p);
  return p;
}

double max_gap(const std::vector<double>& a, const std::vector<double>& b) {
  double worst = 0;
  for (size_t k = 0; k < std::min(a.size(), b.size()); ++k)
    worst = std::max(worst, std::abs(a[k] - b[k]));
  return worst;
}

TEST(SamplingError, ExactResponseOf41MatchesItsClosedForm) {
  const auto s = scenario::load(testing::kSourceDir + "/scenarios/thesis/4_1_step.ini");
  const Exact exact = exact_response(s, 20000);
  for (size_t k = 0; k < exact.p.size(); k += 7) {
    const double tau = static_cast<double>(k) * kGrid - 0.2;
    const double closed = tau < 0 ? 0.0 : 1.0 - 1.5 * std::exp(-tau) + 0.5 * std::exp(-3.0 * tau);
    ASSERT_NEAR(exact.p[k], closed, 1e-10) << k;
  }
}

struct Split {
  double total;     // physics and controller at 1 ms
  double sampling;  // physics at 0.1 ms, controller at 1 ms
  double plant;     // the two runs' difference: the plant's integration at 1 ms
  double fine;      // both at 0.1 ms
  double peak;
};

Split split_of(const std::string& file) {
  const auto s = scenario::load(testing::kSourceDir + "/" + file);
  const Exact exact = exact_response(s, static_cast<size_t>(std::lround(s.duration / kGrid)));
  const auto coarse = run_on_grid(file, 1e-3, 1e-3);
  const auto sampled = run_on_grid(file, 1e-4, 1e-3);
  const auto fine = run_on_grid(file, 1e-4, 1e-4);
  Split out{max_gap(coarse, exact.p), max_gap(sampled, exact.p), max_gap(coarse, sampled),
            max_gap(fine, exact.p), exact.peak};
  std::printf(
      "%s: |e| at dt = Ts = 1 ms %.3g m; controller at 1 ms, physics at 0.1 ms %.3g m; "
      "plant integration part %.3g m; both at 0.1 ms %.3g m (peak |p| %.4g m)\n",
      file.c_str(), out.total, out.sampling, out.plant, out.fine, out.peak);
  return out;
}

// Both parts are first order: a tenth of the tick leaves a tenth of the error, and moving
// the physics alone to 0.1 ms removes the plant's share.
TEST(SamplingError, ErrorSplitsBetweenPlantIntegrationAndControllerSampling) {
  for (const char* file :
       {"scenarios/thesis/4_1_step.ini", "scenarios/thesis/4_8_sine_disturbance.ini"}) {
    const Split e = split_of(file);
    EXPECT_LT(e.fine, 0.15 * e.total) << file;
    EXPECT_LT(e.sampling, e.total) << file;
    EXPECT_GT(e.plant, 0.1 * e.total) << file;
    EXPECT_LE(e.total, e.sampling + e.plant + 1e-12) << file;
  }
}

}  // namespace
}  // namespace sliderlab::sim
