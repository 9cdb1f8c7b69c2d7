// LuGre (2.8)-(2.10): steady state, exact bristle update, pre-sliding stiffness, stability.
#include <gtest/gtest.h>

#include <cmath>
#include <limits>
#include <sstream>
#include <string>
#include <vector>

#include "friction/curve.h"
#include "friction/friction_test_util.h"

namespace sliderlab::friction {
namespace {

using testing::Body;
using testing::make;
using testing::tick;

constexpr double kInfinity = std::numeric_limits<double>::infinity();

struct Parameters {
  double a_c = 5, f_s = 6, v_s = 1, sigma0 = 1e5, sigma1 = 1e3, f_v = 1;
  std::map<std::string, std::string> values() const {
    const auto text = [](double x) {
      std::ostringstream out;
      out.precision(17);
      out << x;
      return out.str();
    };
    return {{"a_c", text(a_c)},       {"F_s", text(f_s)},       {"v_s", text(v_s)},
            {"sigma0", text(sigma0)}, {"sigma1", text(sigma1)}, {"F_v", text(f_v)}};
  }
  // (2.10) with sgn(v) on the Stribeck term
  double steady_state(double v) const {
    return std::copysign(a_c + (f_s - a_c) * std::exp(-(v / v_s) * (v / v_s)), v) + f_v * v;
  }
};

class LugreSteadyState : public ::testing::TestWithParam<Parameters> {};

TEST_P(LugreSteadyState, CurveIsEquation2_10) {
  const Parameters p = GetParam();
  auto model = make("lugre", p.values());
  CurveOptions options;
  options.v_max = 4 * p.v_s;
  options.points = 200;
  for (const CurvePoint& point : steady_state_curve(*model, options))
    EXPECT_NEAR(point.force, p.steady_state(point.v), 1e-6 * std::abs(p.steady_state(point.v)))
        << "v = " << point.v;
  // and at speeds far below v_s, where the bristle takes longest to settle
  for (double v : {1e-9, -1e-6, 1e-4, -3e-3})
    EXPECT_NEAR(steady_state_force(*model, v), p.steady_state(v), 1e-6 * p.f_s) << v;
}

void PrintTo(const Parameters& p, std::ostream* out) {
  *out << "a_c=" << p.a_c << " F_s=" << p.f_s << " v_s=" << p.v_s << " sigma0=" << p.sigma0
       << " sigma1=" << p.sigma1 << " F_v=" << p.f_v;
}

std::string parameters_label(const ::testing::TestParamInfo<Parameters>& info) {
  static const std::vector<std::string> names = {"thesis_levels", "classic_small_vs",
                                                 "stiff_undamped", "static_below_coulomb"};
  return names.at(info.index);
}

INSTANTIATE_TEST_SUITE_P(Parameters, LugreSteadyState,
                         ::testing::Values(Parameters{}, Parameters{1, 1.5, 0.001, 1e5, 316, 0.4},
                                           Parameters{5, 6, 0.1, 1e6, 0, 0},
                                           Parameters{5, 4, 0.5, 1e4, 50, 2}),
                         parameters_label);

TEST(Lugre, BristleUpdateIsExactForAFixedVelocity) {
  // sigma1 = 0 so F = sigma0 z + F_v v samples z itself; from z = 0 at constant v,
  // z(t) = z_ss (1 - e^{-a t}), a = sigma0 |v| / g(v), whatever the tick
  const Parameters p{5, 6, 1, 1e5, 0, 1};
  const double v = 2e-3;  // m/s
  const double g = p.a_c + (p.f_s - p.a_c) * std::exp(-(v / p.v_s) * (v / p.v_s));
  const double a = p.sigma0 * v / g;
  const double t_end = 0.2;
  const double exact = g * (1 - std::exp(-a * t_end)) + p.f_v * v;
  for (double dt : {1e-3, 1e-2, 0.05, 0.2}) {
    auto model = make("lugre", p.values());
    FrictionInput in;
    in.v = v;
    in.mass = kInfinity;
    in.dt = dt;
    double f = 0;
    for (int k = 0; k < static_cast<int>(std::lround(t_end / dt)); ++k) f = model->force(in);
    EXPECT_NEAR(f, exact, 1e-12 * exact) << "dt = " << dt;
  }
}

TEST(Lugre, PreslidingStiffnessIsSigma0) {
  for (double sigma0 : {1e4, 1e5, 1e6}) {
    Parameters p;
    p.sigma0 = sigma0;
    auto model = make("lugre", p.values());
    // displace from rest by up to 1e-4 of the pre-sliding length, slowly; the sigma1 term
    // is constant at constant v and drops out of the difference
    const double length = model->presliding_length(0);
    const double v = 1e-9;   // m/s
    const double dt = 1e-3;  // s
    FrictionInput in;
    in.v = v;
    in.mass = kInfinity;
    in.dt = dt;
    std::vector<double> x, f;
    for (int k = 1; x.empty() || x.back() < 1e-4 * length; ++k) {
      f.push_back(model->force(in));
      x.push_back(k * v * dt);
    }
    const std::size_t n = x.size() - 1;
    const double stiffness = (f[n] - f[n / 2]) / (x[n] - x[n / 2]);
    EXPECT_NEAR(stiffness, sigma0, 1e-3 * sigma0);
  }
}

TEST(Lugre, RestsAtTheElasticDeflectionOfAStaticLoad) {
  // a body under a small constant force settles at x = F/sigma0, plus the bristle slip of
  // the transient, about sigma0 z^2/(2 g) = F/(2 F_s) relative: LuGre's own, not creep
  for (double sigma0 : {1e5, 1e6}) {
    Parameters p;
    p.sigma0 = sigma0;
    auto model = make("lugre", p.values());
    Body body;
    const double force = 0.05;  // N
    for (int k = 0; k < 5000; ++k) tick(*model, body, force, 5.0, 1e-3);
    EXPECT_GT(body.x, force / sigma0);
    EXPECT_LT(body.x, force / sigma0 * (1 + 3 * force / p.f_s));  // ringing adds path
    EXPECT_LT(std::abs(body.v), 1e-15);
  }
}

TEST(Lugre, SlowRampBreaksAwayBetweenCoulombAndStaticLevel) {
  const Parameters p;
  auto model = make("lugre", p.values());
  Body body;
  double breakaway = 0;
  while (body.t < 20 && breakaway == 0) {
    const double applied = 1.0 * body.t;  // N, 1 N/s
    tick(*model, body, applied, 5.0, 1e-3);
    if (body.v > 1e-3) breakaway = applied;  // clearly sliding
  }
  RecordProperty("breakaway_N", std::to_string(breakaway));
  EXPECT_GT(breakaway, p.a_c);
  EXPECT_LT(breakaway, p.f_s * 1.02);
}

TEST(Lugre, TimeVaryingCoulombLevelMovesTheSteadyState) {
  auto model = make("lugre", {{"a_c", "5 + sin(0.05*t)"}, {"F_s", "7"}});
  for (double t : {0.0, 10.0, 40.0, 90.0}) {
    const double a_c = 5 + std::sin(0.05 * t);
    const double v = 0.5;
    const double expected = a_c + (7 - a_c) * std::exp(-v * v) + 1.0 * v;
    EXPECT_NEAR(steady_state_force(*model, v, t), expected, 1e-9 * expected) << t;
  }
}

// The explicit alternative the model avoids: z advanced with the start-of-tick velocity and
// the force taken from it, the body integrated by semi-implicit Euler. Returns the number
// of tick-scale velocity reversals over the last half of the run.
int explicit_lugre_fast_reversals(const Parameters& p, double applied, double mass, double dt,
                                  int ticks) {
  double z = 0, v = 0;
  testing::SignChanges changes;
  for (int k = 0; k < ticks; ++k) {
    const double g = p.a_c + (p.f_s - p.a_c) * std::exp(-(v / p.v_s) * (v / p.v_s));
    const double a = p.sigma0 * std::abs(v) / g;
    const double z1 = a > 0 ? z * std::exp(-a * dt) - (v / a) * std::expm1(-a * dt) : z + v * dt;
    const double f = p.sigma0 * z1 + p.sigma1 * (z1 - z) / dt + p.f_v * v;
    z = z1;
    v += dt * (applied - f) / mass;
    if (k > ticks / 2) changes.add(v);
  }
  return changes.fast();
}

TEST(Lugre, ImplicitTickStaysQuietWhereExplicitChatters) {
  // sigma0 dt^2 / M = 20: the explicit bristle spring-mass scheme is unstable (it needs
  // < 4) and only the bristle saturation at g/sigma0 keeps it bounded, as a limit cycle
  Parameters p;
  p.sigma0 = 1e6;
  p.sigma1 = 0;
  const double applied = 4.0, mass = 0.05, dt = 1e-3;
  EXPECT_GT(explicit_lugre_fast_reversals(p, applied, mass, dt, 4000), 200);
  auto model = make("lugre", p.values());
  Body body;
  testing::SignChanges changes;
  for (int k = 0; k < 4000; ++k) {
    tick(*model, body, applied, mass, dt);
    if (k > 2000) changes.add(body.v);
  }
  EXPECT_EQ(changes.fast(), 0);
  EXPECT_LT(std::abs(body.v), 1e-12);
  // held elastically (plus the transient's bristle slip), well short of sliding
  EXPECT_GT(body.x, applied / p.sigma0);
  EXPECT_LT(body.x, 2 * applied / p.sigma0);
}

}  // namespace
}  // namespace sliderlab::friction
