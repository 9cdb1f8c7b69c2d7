// Stick, slip and zero-speed behaviour of every model against an independent integration of
// M v' = F_applied - F(v), parameterised over models.
#include "friction/friction_model.h"

#include <gtest/gtest.h>

#include <cmath>
#include <numbers>
#include <sstream>
#include <string>
#include <vector>

#include "friction/friction_test_util.h"

namespace sliderlab::friction {
namespace {

using testing::Body;
using testing::make;
using testing::SignChanges;
using testing::tick;

constexpr double kMass = 5.0;       // kg, the thesis rig
constexpr double kDt = 1e-3;        // s
constexpr double kMaxDrift = 1e-9;  // m

struct Case {
  std::string label;
  std::string model;
  std::map<std::string, std::string> values;
  bool dynamic = false;
};

std::string label(const ::testing::TestParamInfo<Case>& info) {
  return info.param.label;
}
void PrintTo(const Case& c, std::ostream* out) {
  *out << c.label;
}

// static laws (defaults: break-away 5 or 6 N) and dynamic models at both ends of sigma0
const std::vector<Case> kStatic = {
    {"coulomb", "coulomb", {}},
    {"coulomb_viscous", "coulomb_viscous", {}},
    {"stiction", "stiction", {}},
    {"stribeck", "stribeck", {}},
    {"stribeck_gauss_slow", "stribeck", {{"delta", "2"}, {"v_s", "0.01"}}},
    {"thesis", "thesis", {}},
};
const std::vector<Case> kDynamic = {
    {"dahl", "dahl", {}, true},
    {"dahl_stiff", "dahl", {{"sigma0", "1e6"}}, true},
    {"dahl_general_i2", "dahl_general", {{"i", "2"}}, true},
    {"dahl_general_i05", "dahl_general", {{"i", "0.5"}, {"sigma0", "1e6"}}, true},
    {"lugre", "lugre", {}, true},
    {"lugre_stiff", "lugre", {{"sigma0", "1e6"}}, true},
    {"lugre_stiff_undamped", "lugre", {{"sigma0", "1e6"}, {"sigma1", "0"}}, true},
};

std::vector<Case> all_cases() {
  std::vector<Case> cases = kStatic;
  cases.insert(cases.end(), kDynamic.begin(), kDynamic.end());
  return cases;
}

// --- stick: at rest under a constant force below break-away the body stays put ---

class Stick : public ::testing::TestWithParam<Case> {};

TEST_P(Stick, NoDriftUnderConstantForceBelowBreakaway) {
  const Case& c = GetParam();
  auto model = make(c.model, c.values, ZeroSpeedMode::stick);
  const double applied = 4.0;  // N, below every break-away here (>= 5 N)
  Body body;
  // A dynamic contact first deflects elastically, by about applied/sigma0: pre-sliding
  // displacement, not drift. A step of force would also ring the contact (Dahl has no
  // damping but the scheme's), so it is loaded smoothly over 2 s and left 3 s to settle;
  // a static law takes the full force at once.
  const double load = c.dynamic ? 2.0 : 0.0;    // s
  const double settle = c.dynamic ? 5.0 : 0.0;  // s
  const auto force_at = [&](double t) {
    return t >= load ? applied : applied * 0.5 * (1 - std::cos(std::numbers::pi * t / load));
  };
  while (body.t < settle - 0.5 * kDt) tick(*model, body, force_at(body.t), kMass, kDt);
  const double x0 = body.x;
  double drift = 0;
  for (long k = 0; k < 100'000; ++k) {
    tick(*model, body, applied, kMass, kDt);
    drift = std::max(drift, std::abs(body.x - x0));
  }
  std::ostringstream text;
  text << drift;
  RecordProperty("drift_m", text.str());
  EXPECT_LT(drift, kMaxDrift);
  if (c.dynamic) {
    EXPECT_GT(x0, 0.0);
    EXPECT_LT(x0, 10 * model->presliding_length(0));
  } else {
    EXPECT_EQ(x0, 0.0);
  }
}

TEST_P(Stick, LightBodyStaysStable) {
  // sigma0 dt^2 / M = 20 at sigma0 = 1e6: an explicit bristle force diverges here
  const Case& c = GetParam();
  auto model = make(c.model, c.values, ZeroSpeedMode::stick);
  const double mass = 0.05;  // kg
  Body body;
  for (long k = 0; k < 1000; ++k) tick(*model, body, 4.0, mass, kDt);
  const double x0 = body.x;
  for (long k = 0; k < 20'000; ++k) {
    tick(*model, body, 4.0, mass, kDt);
    ASSERT_TRUE(std::isfinite(body.x));
  }
  EXPECT_LT(std::abs(body.x - x0), kMaxDrift);
}

INSTANTIATE_TEST_SUITE_P(Models, Stick, ::testing::ValuesIn(all_cases()), label);

// --- break-away: a slowly ramped force starts motion within one tick's increment ---

class Breakaway : public ::testing::TestWithParam<Case> {};

TEST_P(Breakaway, RampStartsMotionAtBreakawayForce) {
  const Case& c = GetParam();
  auto model = make(c.model, c.values, ZeroSpeedMode::stick);
  const auto& law = dynamic_cast<const StaticFriction&>(*model).law();
  const double rate = 1.0;              // N/s
  const double increment = rate * kDt;  // N per tick
  Body body;
  double start = -1;
  for (long k = 0; k < 20'000 && start < 0; ++k) {
    const double applied = rate * body.t;
    tick(*model, body, applied, kMass, kDt);
    if (body.v != 0.0) start = applied;
  }
  ASSERT_GT(start, 0.0) << "never moved";
  const double breakaway = law.breakaway(0);
  EXPECT_GT(start, breakaway - 1e-12);
  EXPECT_LE(start, breakaway + increment + 1e-12);
}

INSTANTIATE_TEST_SUITE_P(StaticLaws, Breakaway, ::testing::ValuesIn(kStatic), label);

// --- slip: against pure Coulomb friction the body stops at M v0/a_c, M v0^2/(2 a_c) ---

struct SlipCase {
  std::string label;
  std::string model;
  std::map<std::string, std::string> values;  // each reduces to a_c = 5 N while sliding
  ZeroSpeedMode mode;
};

class Slip : public ::testing::TestWithParam<SlipCase> {};

TEST_P(Slip, StopsWhereCoulombSays) {
  const SlipCase& c = GetParam();
  const double v0 = 1.0, a_c = 5.0;
  const double t_stop = kMass * v0 / a_c;             // 1 s
  const double x_stop = kMass * v0 * v0 / (2 * a_c);  // 0.5 m
  double previous_error = 0;
  for (double dt : {1e-3, 1e-4}) {
    auto model = make(c.model, c.values, c.mode);
    Body body;
    body.v = v0;
    while (body.v > 0 && body.t < 2 * t_stop) tick(*model, body, 0.0, kMass, dt);
    EXPECT_NEAR(body.t, t_stop, 2 * dt) << "dt = " << dt;
    EXPECT_NEAR(body.x, x_stop, v0 * dt) << "dt = " << dt;
    // first order: the error shrinks with dt
    const double error = std::abs(body.x - x_stop);
    if (previous_error > 0) {
      EXPECT_LT(error, 0.2 * previous_error);
    }
    previous_error = error;
  }
}

void PrintTo(const SlipCase& c, std::ostream* out) {
  *out << c.label;
}

std::string slip_label(const ::testing::TestParamInfo<SlipCase>& info) {
  return info.param.label + "_" + std::string(util::enum_name(info.param.mode));
}

std::vector<SlipCase> slip_cases() {
  const std::vector<std::pair<std::string, SlipCase>> base = {
      {"coulomb", {"coulomb", "coulomb", {{"a_c", "5"}}, {}}},
      {"coulomb_viscous", {"coulomb_viscous", "coulomb_viscous", {{"F_v", "0"}}, {}}},
      {"stiction", {"stiction", "stiction", {{"F_s", "6"}}, {}}},
      {"stribeck", {"stribeck", "stribeck", {{"F_s", "5"}, {"F_v", "0"}}, {}}},
      {"thesis", {"thesis", "thesis", {{"b2", "0"}, {"b3", "0"}}, {}}},
  };
  std::vector<SlipCase> cases;
  for (ZeroSpeedMode mode : {ZeroSpeedMode::stick, ZeroSpeedMode::naive})
    for (auto [name, c] : base) {
      c.mode = mode;
      cases.push_back(c);
    }
  return cases;
}

INSTANTIATE_TEST_SUITE_P(PureCoulomb, Slip, ::testing::ValuesIn(slip_cases()), slip_label);

// --- zero speed: naive chatters at rest, stick does not ---

class ZeroSpeed : public ::testing::TestWithParam<Case> {};

struct Chatter {
  int sign_changes = 0;       // while at rest, after 2 s
  int fast_sign_changes = 0;  // of those, within 3 ticks of the previous one
  double max_speed = 0;       // m/s, after 2 s
  double late_max_speed = 0;  // m/s, after 2.5 s
};

// a body sliding at 0.5 m/s, decelerated under a constant 2 N push below break-away
Chatter after_decelerating_slide(FrictionModel& model) {
  Body body;
  body.v = 0.5;
  Chatter out;
  SignChanges changes;
  while (body.t < 3.0) {
    tick(model, body, 2.0, kMass, kDt);
    if (body.t > 2.0) {  // the slide is over after ~0.8 s
      changes.add(body.v);
      out.max_speed = std::max(out.max_speed, std::abs(body.v));
      if (body.t > 2.5) out.late_max_speed = std::max(out.late_max_speed, std::abs(body.v));
    }
  }
  out.sign_changes = changes.count();
  out.fast_sign_changes = changes.fast();
  return out;
}

// a P velocity controller on r_v = 0, force = M Kv (0 - v), Kv = 4 1/s
Chatter under_velocity_controller(FrictionModel& model) {
  Body body;
  body.v = 0.5;
  Chatter out;
  SignChanges changes;
  while (body.t < 3.0) {
    tick(model, body, -kMass * 4.0 * body.v, kMass, kDt);
    if (body.t > 2.0) {
      changes.add(body.v);
      out.max_speed = std::max(out.max_speed, std::abs(body.v));
      if (body.t > 2.5) out.late_max_speed = std::max(out.late_max_speed, std::abs(body.v));
    }
  }
  out.sign_changes = changes.count();
  out.fast_sign_changes = changes.fast();
  return out;
}

TEST_P(ZeroSpeed, NaiveChattersStickDoesNot) {
  const Case& c = GetParam();
  for (auto* run : {&after_decelerating_slide, &under_velocity_controller}) {
    const std::string setting = run == &after_decelerating_slide ? "slide_" : "controller_";
    auto naive = make(c.model, c.values, ZeroSpeedMode::naive);
    auto stick = make(c.model, c.values, ZeroSpeedMode::stick);
    const Chatter n = run(*naive);
    const Chatter s = run(*stick);
    RecordProperty(setting + "naive_sign_changes", n.sign_changes);
    RecordProperty(setting + "stick_sign_changes", s.sign_changes);
    // naive: sgn(v) flips friction every tick or two, by about dt a_c/M
    EXPECT_GT(n.fast_sign_changes, 300) << c.label;
    EXPECT_GT(n.max_speed, 1e-4) << c.label;
    EXPECT_EQ(s.sign_changes, 0) << c.label;
    // at most a rounding residue: M v/dt vanishes against F_applied below ~1e-19 m/s
    EXPECT_LT(s.max_speed, 1e-15) << c.label;
  }
}

INSTANTIATE_TEST_SUITE_P(StaticLaws, ZeroSpeed, ::testing::ValuesIn(kStatic), label);

class DynamicRest : public ::testing::TestWithParam<Case> {};

TEST_P(DynamicRest, NoChatterAtRest) {
  const Case& c = GetParam();
  for (auto* run : {&after_decelerating_slide, &under_velocity_controller}) {
    auto model = make(c.model, c.values);
    const Chatter out = run(*model);
    RecordProperty("sign_changes", out.sign_changes);
    // the contact may ring at its own frequency (tens of ticks per period) and decay, but
    // never flips tick by tick
    EXPECT_EQ(out.fast_sign_changes, 0) << c.label;
    EXPECT_LT(out.max_speed, 1e-6) << c.label;
    EXPECT_LE(out.late_max_speed, out.max_speed) << c.label;
  }
}

TEST_P(DynamicRest, ResetRestoresState) {
  const Case& c = GetParam();
  auto model = make(c.model, c.values);
  const auto run = [&] {
    Body body;
    std::vector<double> forces;
    for (int k = 0; k < 500; ++k) forces.push_back(tick(*model, body, 7.0, kMass, kDt));
    return forces;
  };
  const std::vector<double> first = run();
  model->reset();
  EXPECT_EQ(run(), first);
}

INSTANTIATE_TEST_SUITE_P(DynamicModels, DynamicRest, ::testing::ValuesIn(kDynamic), label);

// --- a delayed position loop (P-P of section 4.2, Td = 0.2 s) stays bounded and quiet ---

class DelayedLoop : public ::testing::TestWithParam<Case> {};

TEST_P(DelayedLoop, StaysBoundedWithoutTickChatter) {
  const Case& c = GetParam();
  auto model = make(c.model, c.values);
  const double pv = 4.0, pp = 0.75;                  // 1/s, mass-normalised
  const auto delay = static_cast<std::size_t>(200);  // ticks of 1 ms
  std::vector<double> line(delay, 0.0);
  Body body;
  std::size_t head = 0;
  int fast_reversals = 0;  // v reversing on consecutive ticks: numerical chatter
  double v_prev = 0, dv_prev = 0;
  for (long k = 0; k < 30'000; ++k) {
    const double command = kMass * pv * (pp * (1.0 - body.x) - body.v);
    const double applied = line[head];
    line[head] = command;
    head = (head + 1) % delay;
    tick(*model, body, applied, kMass, kDt);
    ASSERT_TRUE(std::isfinite(body.x));
    const double dv = body.v - v_prev;
    if (k > 100 && dv * dv_prev < 0 && std::abs(dv) > 1e-6) ++fast_reversals;
    v_prev = body.v;
    dv_prev = dv;
  }
  EXPECT_LT(std::abs(body.x - 1.0), 0.5);
  // the bristle mode may ring for a few periods after each stop, never persistently
  EXPECT_LT(fast_reversals, 2000) << c.label;
}

INSTANTIATE_TEST_SUITE_P(Models, DelayedLoop, ::testing::ValuesIn(all_cases()), label);

}  // namespace
}  // namespace sliderlab::friction
