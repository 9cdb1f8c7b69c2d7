// The friction-literature benchmarks (scenarios/benchmarks/, after Canudas de Wit, Olsson,
// Astrom, Lischinsky, IEEE TAC 40(3) 1995) against an independent reference: the same
// equations, written out here and integrated by classical RK4 at h = 1e-5 s,
//
//   x' = v,  M v' = u(t) + k (x_a(t) - x) - F,  z' = v - sigma0 |v| z / g(v),
//   g(v) = F_c + (F_s - F_c) e^{-(v/v_s)^2},  F = sigma0 z + sigma1 z' + sigma2 v,
//
// its quantities found by code of this file (slip starts, peaks, crossings). The rig
// (Bullet, the implicit LuGre tick) is first order in dt: each quantity must be within
// a bound linear in dt of the reference (the constant read off at dt = 1e-4 s with a
// factor 2 to spare), and the error must shrink when dt is halved. Hand estimates bound
// them too (the scenario files derive them): stick-slip period 7.6 s and peak speed
// 0.47 m/s with Coulomb friction and no viscous term are upper bounds, the minimum
// friction lies above 2 F_c - F_s = 0.5 N; with the viscous term the slip is a damped
// swing solved in closed form (period and peak speed within 3 %); break-away between F_c
// and F_s, at F/rate; pre-sliding stiffness 0.9925 sigma0.
#include <gtest/gtest.h>
#include <unistd.h>

#include <cmath>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <nlohmann/json.hpp>
#include <optional>
#include <sstream>
#include <vector>

#include "scenario/build.h"
#include "scenario/load.h"
#include "sim/benchmark_quantities.h"
#include "sim/simulation.h"
#include "test_support.h"

namespace sliderlab {
namespace {

// the paper's parameters
constexpr double kMass = 1, kSigma0 = 1e5, kSigma2 = 0.4, kFc = 1, kFs = 1.5, kVs = 1e-3;
const double kSigma1 = std::sqrt(1e5);
constexpr double kSlipSpeed = 0.01;  // m/s, as the scenarios

struct Experiment {
  double spring = 0, anchor_speed = 0;                   // N/m, m/s
  double ramp_rate = 0, sine_amplitude = 0, sine_w = 0;  // N/s; N, rad/s
  double duration = 0;                                   // s
  double h = 1e-5;                                       // RK4 step, s
  long every = 10;                                       // steps between samples
};

struct Reference {
  long slips = 0;
  std::optional<double> period, min_friction, breakaway_force, breakaway_time, stiffness;
  double peak_friction = -INFINITY, peak_speed = -INFINITY;
  double friction_work = 0, displacement_range = 0;  // J, m
};

struct State {
  double x, v, z;
};

// the quantities of the RK4 solution, sampled every 1e-4 s
Reference reference(const Experiment& e) {
  const auto friction = [](const State& s, double* z_rate) {
    const double r = s.v / kVs;
    const double g = kFc + (kFs - kFc) * std::exp(-r * r);
    *z_rate = s.v - kSigma0 * std::abs(s.v) * s.z / g;
    return kSigma0 * s.z + kSigma1 * *z_rate + kSigma2 * s.v;
  };
  const auto rate = [&](double t, const State& s) {
    double z_rate = 0;
    const double f = friction(s, &z_rate);
    const double u = e.ramp_rate * t + e.sine_amplitude * std::sin(e.sine_w * t);
    return State{s.v, (u + e.spring * (e.anchor_speed * t - s.x) - f) / kMass, z_rate};
  };
  const auto axpy = [](const State& s, double h, const State& d) {
    return State{s.x + h * d.x, s.v + h * d.v, s.z + h * d.z};
  };
  Reference ref;
  const double h = e.h;
  const long steps = std::lround(e.duration / h), every = e.every;
  double x_min = 0, x_max = 0;
  State s{0, 0, 0};
  double previous_t = 0, previous_v = 0, previous_f = 0, previous_x = 0, first = 0, last = 0;
  double peak_abs = 0, peak_abs_t = 0;
  std::optional<double> x_low;
  bool slipping = false;
  for (long k = 0; k <= steps; ++k) {
    const double t = static_cast<double>(k) * h;
    if (k % every == 0) {
      double z_rate = 0;
      const double f = friction(s, &z_rate);
      if (k > 0 && !slipping && s.v > kSlipSpeed && previous_v <= kSlipSpeed) {
        const double crossing =
            previous_t + (t - previous_t) * (kSlipSpeed - previous_v) / (s.v - previous_v);
        if (ref.slips == 0) {
          first = crossing;
          ref.breakaway_force = peak_abs;
          ref.breakaway_time = peak_abs_t;
        }
        last = crossing;
        ++ref.slips;
        slipping = true;
      } else if (slipping && s.v <= kSlipSpeed) {
        slipping = false;
      }
      if (ref.slips == 0 && std::abs(f) > peak_abs) peak_abs = std::abs(f), peak_abs_t = t;
      if (ref.slips > 0) ref.min_friction = std::min(ref.min_friction.value_or(f), f);
      ref.peak_friction = std::max(ref.peak_friction, f);
      ref.peak_speed = std::max(ref.peak_speed, s.v);
      // the first loading's secant between 0.5 % and 1 % of F_s
      for (const double level : {0.005 * kFs, 0.01 * kFs}) {
        if (!(k > 0 && std::abs(previous_f) < level && std::abs(f) >= level)) continue;
        const double x = previous_x + (s.x - previous_x) * (level - std::abs(previous_f)) /
                                          (std::abs(f) - std::abs(previous_f));
        if (!x_low)
          x_low = x;
        else if (!ref.stiffness)
          ref.stiffness = 0.005 * kFs / (x - *x_low);
      }
      if (k > 0) ref.friction_work += previous_f * (s.x - previous_x);
      x_min = std::min(x_min, s.x), x_max = std::max(x_max, s.x);
      previous_t = t, previous_v = s.v, previous_f = f, previous_x = s.x;
    }
    const State k1 = rate(t, s);
    const State k2 = rate(t + h / 2, axpy(s, h / 2, k1));
    const State k3 = rate(t + h / 2, axpy(s, h / 2, k2));
    const State k4 = rate(t + h, axpy(s, h, k3));
    s = State{s.x + h / 6 * (k1.x + 2 * k2.x + 2 * k3.x + k4.x),
              s.v + h / 6 * (k1.v + 2 * k2.v + 2 * k3.v + k4.v),
              s.z + h / 6 * (k1.z + 2 * k2.z + 2 * k3.z + k4.z)};
  }
  ref.displacement_range = x_max - x_min;
  if (ref.slips >= 2) ref.period = (last - first) / static_cast<double>(ref.slips - 1);
  return ref;
}

// the benchmark scenario's quantities at tick dt, s
sim::BenchmarkQuantities simulated(const std::string& file, double dt) {
  scenario::LoadOptions options;
  options.command_line = {"--scenario.dt=" + std::to_string(dt)};
  const scenario::Scenario s =
      scenario::load(testing::kSourceDir + "/scenarios/benchmarks/" + file, options);
  sim::BenchmarkWatch watch(s.benchmark, s.spring_with_anchor(), s.dt);
  sim::Simulation(scenario::build_simulation(s)).run(watch);
  return watch.quantities();
}

// |simulated - reference| within relative, and smaller by a quarter at least when dt halves
void expect_first_order(const char* what, double at_dt, double at_half_dt, double reference,
                        double relative) {
  const double error = std::abs(at_dt - reference), error_half = std::abs(at_half_dt - reference);
  EXPECT_LT(error, relative * std::abs(reference)) << what << ": " << at_dt << " vs " << reference;
  EXPECT_LT(error_half, 0.75 * error) << what << ": " << at_half_dt << " vs " << reference;
}

// The stick-slip cycle in closed form with friction F_c + sigma2 v while slipping (the
// Stribeck drop and the bristles left out): in the anchor's frame y = x - x_a the slip is
// a damped oscillation, M y'' + sigma2 y' + k y = -F_c - sigma2 v_a, from the break-away
// y = -F_s/k, y' = -v_a until the body stops (y' = -v_a again); the stick that follows
// lasts until the spring force is back at F_s, (F_s - F_end)/(k v_a).
struct StickSlipEstimate {
  double period, peak_speed, slip_end_force;
};
StickSlipEstimate closed_form_stick_slip(double k, double v_a) {
  const double y_eq = -(kFc + kSigma2 * v_a) / k, a = kSigma2 / (2 * kMass);
  const double wd = std::sqrt(k / kMass - a * a);
  const double A = -kFs / k - y_eq, B = (-v_a + a * A) / wd;
  const auto y = [&](double t) {
    return y_eq + std::exp(-a * t) * (A * std::cos(wd * t) + B * std::sin(wd * t));
  };
  const auto speed = [&](double t) {  // x' = y' + v_a
    return v_a + std::exp(-a * t) *
                     ((wd * B - a * A) * std::cos(wd * t) - (a * B + wd * A) * std::sin(wd * t));
  };
  // the speed rises from 0 and falls back through 0 between a quarter and three quarters
  // of the period 2 pi/wd (positive at the one, negative at the other): bisect there
  double lo = 0.5 * M_PI / wd, hi = 1.5 * M_PI / wd, peak = 0;
  if (!(speed(lo) > 0 && speed(hi) < 0)) return {NAN, NAN, NAN};
  for (int i = 0; i <= 1000; ++i) peak = std::max(peak, speed(hi * i / 1000));
  for (int i = 0; i < 100; ++i) (speed(0.5 * (lo + hi)) > 0 ? lo : hi) = 0.5 * (lo + hi);
  const double slip_end_force = -k * y(lo);
  return {lo + (kFs - slip_end_force) / (k * v_a), peak, slip_end_force};
}

TEST(Benchmarks, StickSlipMatchesAnRk4ReferenceAndTheHandEstimates) {
  const Reference ref = reference({.spring = 2, .anchor_speed = 0.1, .duration = 30});
  const sim::BenchmarkQuantities q = simulated("lugre_stick_slip.ini", 1e-4);
  const sim::BenchmarkQuantities half = simulated("lugre_stick_slip.ini", 5e-5);
  ASSERT_EQ(q.slips, ref.slips);
  ASSERT_GE(q.slips, 3);
  ASSERT_TRUE(q.period && half.period && q.min_friction && half.min_friction);
  // first order in dt; at dt = 1e-4 s the errors are 6e-5, 4e-6, 4e-3 and 9e-5 of the values
  expect_first_order("period", *q.period, *half.period, *ref.period, 2e-4);
  expect_first_order("peak friction", q.peak_friction, half.peak_friction, ref.peak_friction, 2e-5);
  expect_first_order("minimum friction", *q.min_friction, *half.min_friction, *ref.min_friction,
                     1e-2);
  expect_first_order("peak slip speed", q.peak_slip_speed, half.peak_slip_speed, ref.peak_speed,
                     2e-4);
  // hand estimates: Coulomb friction without the viscous term slips longer and faster
  EXPECT_LT(*q.period, 7.6);
  EXPECT_LT(q.peak_slip_speed, 0.47);
  EXPECT_GT(*q.min_friction, 2 * kFc - kFs);
  // with it, in closed form (6.45 s, 0.377 m/s): LuGre's Stribeck drop and bristles move
  // the cycle by 1.5 % and 2 %
  const StickSlipEstimate estimate = closed_form_stick_slip(2, 0.1);
  EXPECT_NEAR(*q.period / estimate.period, 1, 0.03);
  EXPECT_NEAR(q.peak_slip_speed / estimate.peak_speed, 1, 0.03);
  EXPECT_NEAR(*q.min_friction / estimate.slip_end_force, 1, 0.1);
  EXPECT_GT(q.peak_friction, kFc);
  EXPECT_LE(q.peak_friction, kFs);
}

TEST(Benchmarks, BreakawayMatchesAnRk4ReferenceBetweenFcAndFs) {
  const double rate = 0.1;
  const Reference ref = reference({.ramp_rate = rate, .duration = 17});
  const sim::BenchmarkQuantities q = simulated("lugre_breakaway.ini", 1e-4);
  ASSERT_TRUE(q.breakaway_force && q.breakaway_time && ref.breakaway_force);
  EXPECT_NEAR(*q.breakaway_force, *ref.breakaway_force, 1e-4);
  EXPECT_NEAR(*q.breakaway_time, *ref.breakaway_time, 2e-4);  // two rows
  // a slow ramp: friction follows the force until it breaks away, between F_c and F_s
  EXPECT_GT(*q.breakaway_force, kFc);
  EXPECT_LT(*q.breakaway_force, kFs);
  EXPECT_GT(*q.breakaway_time, *q.breakaway_force / rate);
  EXPECT_LT(*q.breakaway_time, kFs / rate);
}

TEST(Benchmarks, PreslidingLoopHasTheBristleStiffnessAndDissipates) {
  const Reference ref = reference(
      {.sine_amplitude = 1.2, .sine_w = 0.1, .duration = 4 * M_PI / 0.1, .h = 1e-4, .every = 10});
  const sim::BenchmarkQuantities q = simulated("lugre_presliding.ini", 1e-3);
  ASSERT_TRUE(q.presliding_stiffness && ref.stiffness);
  EXPECT_EQ(q.slips, 0);  // never slides
  EXPECT_NEAR(*q.presliding_stiffness / *ref.stiffness, 1, 1e-3);
  // hand: dz/dx = 1 - z/z_ss, the secant from 0.5 % to 1 % of F_s is 0.9925 sigma0
  const double secant = 0.005 / (std::log(1 - 0.005) - std::log(1 - 0.01));
  EXPECT_NEAR(secant, 0.9925, 1e-4);
  EXPECT_NEAR(*q.presliding_stiffness / kSigma0, secant, 1e-3);
  // the loop: a pre-sliding range of a few F_s/sigma0 and positive work, as the reference
  EXPECT_NEAR(q.displacement_range / ref.displacement_range, 1, 1e-3);
  EXPECT_GT(ref.friction_work, 0);
  EXPECT_NEAR(q.friction_work / ref.friction_work, 1, 1e-2);
  EXPECT_LT(q.displacement_range, 4 * kFs / kSigma0);
}

TEST(Benchmarks, RunPrintsTheQuantitiesAndMetricsJsonHoldsThem) {
  namespace fs = std::filesystem;
  const fs::path out =
      fs::temp_directory_path() / ("sliderlab_benchmarks_" + std::to_string(getpid()));
  fs::remove_all(out);
  const std::string command = std::string(SLIDERLAB_BINARY) + " run '" + testing::kSourceDir +
                              "/scenarios/benchmarks/lugre_breakaway.ini' --no-plot --out '" +
                              out.string() + "'";
  FILE* pipe = popen(command.c_str(), "r");
  ASSERT_NE(pipe, nullptr);
  std::string printed;
  char buffer[512];
  while (std::fgets(buffer, sizeof buffer, pipe)) printed += buffer;
  ASSERT_EQ(pclose(pipe), 0) << printed;
  const sim::BenchmarkQuantities q = simulated("lugre_breakaway.ini", 1e-4);
  char expected[96];
  std::snprintf(expected, sizeof expected, "break-away: force %.5g N at t = %.5g s",
                *q.breakaway_force, *q.breakaway_time);
  EXPECT_NE(printed.find(expected), std::string::npos) << printed;
  std::ifstream in(out / "metrics.json");
  const nlohmann::json metrics = nlohmann::json::parse(in);
  EXPECT_EQ(metrics["benchmark"]["kind"], "breakaway");
  EXPECT_EQ(metrics["benchmark"]["breakaway_force"].get<double>(), *q.breakaway_force);
  EXPECT_EQ(metrics["benchmark"]["breakaway_time"].get<double>(), *q.breakaway_time);
  fs::remove_all(out);
}

}  // namespace
}  // namespace sliderlab
