// Design engine: the thesis' printed controllers, interpolation residuals, placed poles,
// objective parsing, error cases (and the field each blames) and the true-plant position
// design.
#include "control/design.h"

#include <gtest/gtest.h>

#include <cmath>
#include <complex>
#include <optional>
#include <stdexcept>
#include <string>
#include <vector>

#include "control/design_spec.h"
#include "util/field_error.h"

namespace sliderlab::control {
namespace {

using Complex = std::complex<double>;

// every interpolation residual of an exact design
constexpr double kResidual = 1e-9;
// closed forms the engine must hit up to rounding
constexpr double kExact = 1e-12;
// double roots split by ~sqrt(eps) in a root finder
constexpr double kDoubleRoot = 1e-6;

using testing::spec;

// A coefficient printed as `text` stands for every value that rounds to it: half a unit of
// its last printed digit. The slack covers exact ties, which the thesis rounds up
// (26.425 -> 26.43, 18.375 -> 18.38, -4.9175 -> -4.918).
double printed_tolerance(const std::string& text) {
  const auto point = text.find('.');
  const int decimals = point == std::string::npos ? 0 : static_cast<int>(text.size() - point - 1);
  return 0.5 * std::pow(10.0, -decimals) * (1.0 + 1e-9);
}

void expect_printed(const Polynomial& actual, const std::vector<std::string>& printed,
                    const std::string& what) {
  const std::vector<double> d = actual.descending();
  ASSERT_EQ(d.size(), printed.size()) << what << ": " << actual.to_string();
  for (size_t i = 0; i < d.size(); ++i)
    EXPECT_NEAR(d[i], std::stod(printed[i]), printed_tolerance(printed[i]))
        << what << " coefficient " << i << " (highest power first) of " << actual.to_string();
}

void expect_exact(const Polynomial& actual, const std::vector<double>& descending,
                  const std::string& what) {
  const std::vector<double> d = actual.descending();
  ASSERT_EQ(d.size(), descending.size()) << what << ": " << actual.to_string();
  for (size_t i = 0; i < d.size(); ++i)
    EXPECT_NEAR(d[i], descending[i], kExact * std::max(1.0, std::abs(descending[i])))
        << what << " coefficient " << i << " of " << actual.to_string();
}

void expect_residuals_small(const LoopDesign& d, size_t conditions) {
  ASSERT_EQ(d.residuals.size(), conditions + 1);  // + T(0) = 1
  EXPECT_EQ(d.residuals.front().condition, "T(0) = 1");
  for (const auto& r : d.residuals) EXPECT_LT(std::abs(r.residual), kResidual) << r.condition;
}

// C0 = s T0 / (1 - T0) at a few points off the axes
void expect_c0_consistent(const LoopDesign& d) {
  for (const Complex s : {Complex(0.3, 0.7), Complex(-0.2, 2.0), Complex(1.5, -0.4)}) {
    const Complex t0 = d.T0(s);
    const Complex expected = s * t0 / (1.0 - t0);
    EXPECT_LT(std::abs(d.C0(s) - expected), 1e-10 * std::max(1.0, std::abs(expected)));
  }
}

// T0's poles: the double pole at -K and the roots of denQ. Checked by evaluating the
// denominator, since a root finder splits clustered roots by eps^(1/multiplicity).
void expect_poles_placed(const LoopDesign& d, double K) {
  const Polynomial s_plus_k{K, 1.0};
  expect_exact(d.T0.den, (s_plus_k * s_plus_k * d.Q.den).descending(), "T0 denominator");
  const Polynomial den = d.T0.den;
  EXPECT_NEAR(den(-K), 0.0, kExact);
  EXPECT_NEAR(den.derivative()(-K), 0.0, kExact);
  double scale = 0;
  for (double c : den.ascending()) scale += std::abs(c);
  for (const Complex r : d.Q.den.roots())
    EXPECT_LT(std::abs(den(r)), 1e-9 * scale * std::pow(1 + std::abs(r), den.degree()))
        << "root of denQ " << r;
  EXPECT_TRUE(d.Q.den.is_hurwitz());
}

struct Printed {
  std::string name;
  LoopDesignSpec spec;
  std::vector<std::string> c0_num, c0_den, t0_den;
};

class ThesisController : public ::testing::TestWithParam<Printed> {};

TEST_P(ThesisController, ReproducedWithinPrintedRounding) {
  const Printed& p = GetParam();
  const LoopDesign d = design_loop(p.spec);
  expect_printed(d.C0.num, p.c0_num, p.name + " C0 numerator");
  expect_printed(d.C0.den, p.c0_den, p.name + " C0 denominator");
  expect_printed(d.T0.den, p.t0_den, p.name + " T denominator");
  // T prints C0's numerator over (s+K)^2 denQ
  expect_exact(d.T0.num, d.C0.num.descending(), p.name + " T numerator");
  expect_residuals_small(d, static_cast<size_t>(p.spec.objective.condition_count()));
  EXPECT_NEAR(d.T0.dc_gain(), 1.0, kExact);
  EXPECT_DOUBLE_EQ(d.delay, p.spec.delay);
  expect_c0_consistent(d);
}

INSTANTIATE_TEST_SUITE_P(
    Chapter4, ThesisController,
    ::testing::Values(
        Printed{"4.1 velocity", spec(1, 0.2, "step"), {"1"}, {"1"}, {"1", "1"}},
        Printed{"4.1 position", spec(3, 0.2, "step"), {"3"}, {"1"}, {"1", "3"}},
        Printed{"4.3 velocity", spec(1, 0.2, "ramp"), {"2", "1"}, {"1", "0"}, {"1", "2", "1"}},
        Printed{"4.3 position", spec(5, 0.2, "ramp"), {"10", "25"}, {"1", "0"}, {"1", "10", "25"}},
        Printed{"4.5 velocity",
                spec(2, 0.2, "constant_disturbance"),
                {"4.8", "4"},
                {"1", "-0.8"},
                {"1", "4", "4"}},
        Printed{"4.5 position",
                spec(3, 0.2, "constant_disturbance"),
                {"7.8", "9"},
                {"1", "-1.8"},
                {"1", "6", "9"}},
        Printed{"4.7 velocity",
                spec(1, 0.2, "constant_disturbance+ramp_disturbance", {0.5}),
                {"2.91", "2.1", "0.5"},
                {"1", "-0.41", "-0.1"},
                {"1", "2.5", "2", "0.5"}},
        Printed{"4.7 position",
                spec(3.5, 0.2, "constant_disturbance+ramp_disturbance", {1.5}),
                {"13.42", "26.43", "18.38"},
                {"1", "-4.918", "-3.675"},
                {"1", "8.5", "22.75", "18.375"}},
        Printed{"4.8 velocity",
                spec(1, 0.2, "constant_disturbance+sine_disturbance", {2, 3}, 1.5),
                {"5.117", "5.356", "8.6", "3"},
                {"1", "-1.117", "2.644", "-0.6"},
                {"1", "4", "8", "8", "3"}},
        Printed{"4.8 position",
                spec(4, 0.2, "constant_disturbance+sine_disturbance", {3, 5}, 1.5),
                {"20.78", "54.89", "104", "80"},
                {"1", "-9.78", "-9.89", "-16"},
                {"1", "11", "45", "88", "80"}}),
    [](const ::testing::TestParamInfo<Printed>& p) {
      std::string n = p.param.name;
      for (char& c : n)
        if (c == ' ' || c == '.') c = '_';
      return n;
    });

// The closed forms of section 3.3 for K and Td other than the thesis' numbers.
TEST(ClosedForms, StepTracking326) {
  for (const double K : {0.5, 2.0, 7.0}) {
    const LoopDesign d = design_loop(spec(K, 0.3, "step"));
    expect_exact(d.C0.num, {K}, "C0 num");
    expect_exact(d.C0.den, {1.0}, "C0 den");
    expect_exact(d.T0.num, {K}, "T0 num");
    expect_exact(d.T0.den, {1.0, K}, "T0 den");  // (3.27): the s + K factor cancels
    expect_residuals_small(d, 0);
  }
}

TEST(ClosedForms, RampTracking328) {
  for (const double K : {0.5, 2.0, 7.0}) {
    const LoopDesign d = design_loop(spec(K, 0.3, "ramp"));
    expect_exact(d.C0.num, {2 * K, K * K}, "C0 num");
    expect_exact(d.C0.den, {1.0, 0.0}, "C0 den");
    expect_exact(d.Q.num, {K}, "Q = K");
    expect_residuals_small(d, 1);
    expect_poles_placed(d, K);
  }
}

TEST(ClosedForms, ConstantDisturbance330) {
  for (const double K : {0.5, 2.0, 7.0})
    for (const double Td : {0.0, 0.2, 1.3}) {
      const LoopDesign d = design_loop(spec(K, Td, "constant_disturbance"));
      expect_exact(d.C0.num, {2 * K + K * K * Td, K * K}, "C0 num");
      expect_exact(d.C0.den, {1.0, -K * K * Td}, "C0 den");
      expect_exact(d.Q.num, {K * (1 + K * Td)}, "Q = K(1 + K Td)");
      expect_residuals_small(d, 1);
      expect_poles_placed(d, K);
    }
}

// (3.32)-(3.34) with the errata: alpha1 = Q'(0) alpha4 + alpha2/alpha4, constant "a l2" = K l2
TEST(ClosedForms, ConstantAndRampDisturbance333) {
  const double K = 1.7, a4 = 0.9, Td = 0.25;
  const LoopDesign d = design_loop(spec(K, Td, "ramp_disturbance", {a4}));
  const double a1 = d.Q.num.coefficient(1), a2 = d.Q.num.coefficient(0);
  const std::vector<double> q = d.Q.taylor(2);
  EXPECT_NEAR(a2, q[0] * a4, kExact);
  EXPECT_NEAR(a1, q[1] * a4 + a2 / a4, kExact);
  EXPECT_NEAR(q[0], K * (1 + K * Td), kExact);  // Q(0) as in (3.30)
  const double l1 = K + a4, l2 = K * a4;
  expect_exact(d.C0.num, {K + a1, K * l1 + a2, K * l2}, "(3.33) numerator");
  expect_exact(d.C0.den, {1.0, l1 - a1, l2 - a2}, "(3.33) denominator");
  expect_residuals_small(d, 2);
  expect_poles_placed(d, K);
}

// (3.35)-(3.36) with the errata: (j wd + K)^2 as first term, -alpha3 for -alpha4, the
// denominator constant l3 - alpha3; alpha3 from T'(0) = 0 is K alpha5 (1 + K Td)
TEST(ClosedForms, ConstantAndSineDisturbance336) {
  const double K = 2.5, a4 = 1.2, a5 = 4.0, Td = 0.3, wd = 0.8;
  const LoopDesign d =
      design_loop(spec(K, Td, "constant_disturbance+sine_disturbance", {a4, a5}, wd));
  const Complex jw(0.0, wd);
  const Complex e = std::exp(-jw * Td);
  const Complex x = ((jw + K) * (jw + K) - K * e * (jw + K)) / (jw * e) * (a5 + jw * a4 - wd * wd);
  const double a3 = K * a5 * (1 + K * Td);
  const double a1 = (x.real() - a3) / (-wd * wd);
  const double a2 = x.imag() / wd;
  expect_exact(d.Q.num, {a1, a2, a3}, "alpha1..alpha3");
  const double l1 = K + a4, l2 = a5 + K * a4, l3 = K * a5;
  expect_exact(d.C0.num, {K + a1, K * l1 + a2, K * l2 + a3, K * l3}, "(3.36) numerator");
  expect_exact(d.C0.den, {1.0, l1 - a1, l2 - a2, l3 - a3}, "(3.36) denominator");
  expect_residuals_small(d, 3);
  expect_poles_placed(d, K);
}

// Combinations the thesis does not print still solve to residuals below 1e-9.
TEST(Engine, GeneralCombinationsSatisfyEveryCondition) {
  struct Case {
    std::string objective;
    std::vector<double> alphas;
  };
  const std::vector<Case> cases = {
      {"ramp+sine_disturbance", {2.0, 2.0}},
      {"sine_disturbance", {1.0}},
      {"ramp_disturbance+sine_disturbance", {6.0, 11.0, 6.0}},
      {"ramp+constant_disturbance", {}},  // conflicting for Td > 0, tested below
  };
  for (const double K : {0.3, 1.0, 4.0, 20.0})
    for (const auto& c : cases) {
      if (c.objective == "ramp+constant_disturbance") continue;
      const LoopDesign d = design_loop(spec(K, 0.2, c.objective, c.alphas, 1.5));
      SCOPED_TRACE(c.objective + " K=" + std::to_string(K));
      expect_residuals_small(d, c.alphas.size() + 1);
      expect_poles_placed(d, K);
      expect_c0_consistent(d);
      EXPECT_TRUE(d.Q.is_proper());
      EXPECT_TRUE(d.C0.is_proper());
    }
}

TEST(Engine, SineResidualUsesTheExactDelay) {
  const LoopDesign d =
      design_loop(spec(1, 0.2, "constant_disturbance+sine_disturbance", {2, 3}, 1.5));
  const Complex jw(0.0, 1.5);
  const Complex t = d.T0(jw) * std::exp(-jw * 0.2);
  EXPECT_NEAR(t.real(), 1.0, kResidual);
  EXPECT_NEAR(t.imag(), 0.0, kResidual);
  ASSERT_EQ(d.residuals.size(), 4u);
  EXPECT_EQ(d.residuals[2].condition, "Re T(j wd) = 1");
  EXPECT_EQ(d.residuals[3].condition, "Im T(j wd) = 0");
}

TEST(Objective, ParseTermsAndCounts) {
  EXPECT_EQ(DesignObjective::parse("step", {}).condition_count(), 0);
  const auto ramp = DesignObjective::parse("ramp", {});
  EXPECT_TRUE(ramp.ramp_tracking);
  EXPECT_FALSE(ramp.reject_constant || ramp.reject_ramp || ramp.reject_sine_frequency);
  EXPECT_EQ(ramp.condition_count(), 1);
  EXPECT_EQ(DesignObjective::parse("constant_disturbance", {}).condition_count(), 1);
  const auto rd = DesignObjective::parse("ramp_disturbance", {});
  EXPECT_TRUE(rd.reject_constant && rd.reject_ramp);
  EXPECT_EQ(rd.condition_count(), 2);
  EXPECT_EQ(DesignObjective::parse("constant_disturbance+ramp_disturbance", {}).condition_count(),
            2);
  const auto sine = DesignObjective::parse("step+constant_disturbance+sine_disturbance", 1.5);
  ASSERT_TRUE(sine.reject_sine_frequency);
  EXPECT_DOUBLE_EQ(*sine.reject_sine_frequency, 1.5);
  EXPECT_EQ(sine.condition_count(), 3);
  EXPECT_FALSE(DesignObjective::parse("step", 1.5).reject_sine_frequency);  // wd unused
  // a hand-built ramp rejection still implies the constant one
  DesignObjective manual;
  manual.reject_ramp = true;
  EXPECT_EQ(manual.condition_count(), 2);
}

TEST(Objective, ToStringRoundTrips) {
  for (const std::string text :
       {"step", "ramp", "constant_disturbance", "constant_disturbance+ramp_disturbance",
        "constant_disturbance+sine_disturbance", "ramp+sine_disturbance"}) {
    const auto o = DesignObjective::parse(text, 2.0);
    EXPECT_EQ(o.to_string(), text);
    EXPECT_EQ(DesignObjective::parse(o.to_string(), 2.0).condition_count(), o.condition_count());
  }
  EXPECT_EQ(DesignObjective::parse("ramp_disturbance", {}).to_string(),
            "constant_disturbance+ramp_disturbance");
}

TEST(Objective, RejectsBadText) {
  try {
    DesignObjective::parse("step+sinus", {});
    FAIL() << "expected std::invalid_argument";
  } catch (const std::invalid_argument& e) {
    EXPECT_NE(std::string(e.what()).find("'sinus'"), std::string::npos) << e.what();
  }
  EXPECT_THROW(DesignObjective::parse("", {}), std::invalid_argument);
  EXPECT_THROW(DesignObjective::parse("step+", {}), std::invalid_argument);
  EXPECT_THROW(DesignObjective::parse("sine_disturbance", {}), std::invalid_argument);
  EXPECT_THROW(DesignObjective::parse("sine_disturbance", 0.0), std::invalid_argument);
  EXPECT_THROW(DesignObjective::parse("sine_disturbance", -1.0), std::invalid_argument);
  EXPECT_THROW(DesignObjective::parse("sine_disturbance", NAN), std::invalid_argument);
}

TEST(Engine, RejectsIllPosedSpecs) {
  EXPECT_THROW(design_loop(spec(0.0, 0.2, "step")), std::invalid_argument);
  EXPECT_THROW(design_loop(spec(-1.0, 0.2, "step")), std::invalid_argument);
  EXPECT_THROW(design_loop(spec(NAN, 0.2, "step")), std::invalid_argument);
  EXPECT_THROW(design_loop(spec(INFINITY, 0.2, "step")), std::invalid_argument);
  EXPECT_THROW(design_loop(spec(1.0, -0.1, "step")), std::invalid_argument);
  EXPECT_THROW(design_loop(spec(1.0, NAN, "step")), std::invalid_argument);
  // wrong number of free poles
  EXPECT_THROW(design_loop(spec(1.0, 0.2, "step", {1.0})), std::invalid_argument);
  EXPECT_THROW(design_loop(spec(1.0, 0.2, "ramp_disturbance")), std::invalid_argument);
  EXPECT_THROW(design_loop(spec(1.0, 0.2, "ramp_disturbance", {1.0, 2.0})), std::invalid_argument);
  // denQ not Hurwitz: s - 1, s, s^2 + 1, non-finite
  EXPECT_THROW(design_loop(spec(1.0, 0.2, "ramp_disturbance", {-1.0})), std::invalid_argument);
  EXPECT_THROW(design_loop(spec(1.0, 0.2, "ramp_disturbance", {0.0})), std::invalid_argument);
  EXPECT_THROW(
      design_loop(spec(1.0, 0.2, "constant_disturbance+sine_disturbance", {0.0, 1.0}, 1.5)),
      std::invalid_argument);
  EXPECT_THROW(design_loop(spec(1.0, 0.2, "ramp_disturbance", {NAN})), std::invalid_argument);
  // ramp tracking wants T0'(0) = 0, constant rejection T0'(0) = Td: conflicting for Td > 0,
  // the same equation twice for Td = 0
  EXPECT_THROW(design_loop(spec(1.0, 0.2, "ramp+constant_disturbance", {1.0})),
               std::invalid_argument);
  EXPECT_THROW(design_loop(spec(1.0, 0.0, "ramp+constant_disturbance", {1.0})),
               std::invalid_argument);
  // a hand-built sine objective with a bad frequency
  LoopDesignSpec bad = spec(1.0, 0.2, "constant_disturbance+sine_disturbance", {2, 3}, 1.5);
  bad.objective.reject_sine_frequency = -1.5;
  EXPECT_THROW(design_loop(bad), std::invalid_argument);
}

// The field a failing call blames; "" when it throws no FieldError.
template <typename Call>
std::string blamed(Call call) {
  try {
    call();
  } catch (const util::FieldError& e) {
    return e.field();
  }
  return "";
}

// Each rejection names the parameter to fix, as the CLI flag or scenario key knows it.
TEST(Engine, ErrorsNameTheirField) {
  const auto objective = [](const std::string& text, std::optional<double> wd) {
    return [=] { DesignObjective::parse(text, wd); };
  };
  EXPECT_EQ(blamed(objective("step+sinus", {})), "objective");
  EXPECT_EQ(blamed(objective("", {})), "objective");
  EXPECT_EQ(blamed(objective("sine_disturbance", {})), "wd");
  EXPECT_EQ(blamed(objective("sine_disturbance", -1.0)), "wd");
  EXPECT_EQ(blamed(objective("constant_disturbance", {})), "");

  const auto design = [](LoopDesignSpec s) { return [s] { design_loop(s); }; };
  EXPECT_EQ(blamed(design(spec(0.0, 0.2, "step"))), "K");
  EXPECT_EQ(blamed(design(spec(NAN, 0.2, "step"))), "K");
  EXPECT_EQ(blamed(design(spec(1.0, -0.1, "step"))), "delay");
  // a missing free pole, then a superfluous one
  EXPECT_EQ(blamed(design(spec(1.0, 0.2, "ramp_disturbance"))), "alpha4");
  EXPECT_EQ(blamed(design(spec(1.0, 0.2, "constant_disturbance+sine_disturbance", {1}, 1.5))),
            "alpha5");
  EXPECT_EQ(blamed(design(spec(1.0, 0.2, "ramp_disturbance", {1.0, 2.0}))), "alpha5");
  EXPECT_EQ(blamed(design(spec(1.0, 0.2, "step", {1.0}))), "alpha4");
  // s^2 + alpha4 s + alpha5 is Hurwitz exactly when both are positive
  const std::string sine = "constant_disturbance+sine_disturbance";
  EXPECT_EQ(blamed(design(spec(1.0, 0.2, sine, {-1.0, 1.0}, 1.5))), "alpha4");
  EXPECT_EQ(blamed(design(spec(1.0, 0.2, sine, {1.0, 0.0}, 1.5))), "alpha5");
  EXPECT_EQ(blamed(design(spec(1.0, 0.2, "ramp_disturbance", {-1.0}))), "alpha4");
  EXPECT_EQ(blamed(design(spec(1.0, 0.2, "ramp_disturbance", {NAN}))), "alpha4");
  // conflicting conditions are the objective's fault
  EXPECT_EQ(blamed(design(spec(1.0, 0.2, "ramp+constant_disturbance", {1.0}))), "objective");
  LoopDesignSpec bad = spec(1.0, 0.2, sine, {2, 3}, 1.5);
  bad.objective.reject_sine_frequency = -1.5;
  EXPECT_EQ(blamed(design(bad)), "wd");
  EXPECT_EQ(blamed(design(spec(1.0, 0.2, sine, {2, 3}, 1.5))), "");
}

// ---- position loop against its true plant T0v e^{-Td s}/s ------------------------------

const TransferFunction kUnit = TransferFunction::gain(1.0);

TEST(TruePlant, IdealInnerLoopGivesTheThesisDesign) {
  for (const auto& s :
       {spec(3, 0.2, "constant_disturbance"), spec(3.5, 0.2, "ramp_disturbance", {1.5}),
        spec(4, 0.2, "constant_disturbance+sine_disturbance", {3, 5}, 1.5)}) {
    const LoopDesign a = design_loop(s);
    const LoopDesign b = design_position_loop_true_plant(s, kUnit);
    expect_exact(b.C0.num, a.C0.num.descending(), "C0 num");
    expect_exact(b.C0.den, a.C0.den.descending(), "C0 den");
  }
}

TEST(TruePlant, StepAndRampDesignsCoincideWithTheThesis) {
  // Q = 0: nothing to choose
  const LoopDesign v1 = design_loop(spec(1, 0.2, "step"));
  const LoopDesign p1 = design_position_loop_true_plant(spec(3, 0.2, "step"), v1.T0);
  expect_exact(p1.C0.num, {3.0}, "4.1 C0p");
  expect_exact(p1.C0.den, {1.0}, "4.1 C0p");
  // a ramp-designed velocity loop has T0v'(0) = 0, so the ramp condition is unchanged
  const LoopDesign v3 = design_loop(spec(1, 0.2, "ramp"));
  const LoopDesign p3 = design_position_loop_true_plant(spec(5, 0.2, "ramp"), v3.T0);
  expect_exact(p3.C0.num, {10.0, 25.0}, "4.3 C0p num");
  expect_exact(p3.C0.den, {1.0, 0.0}, "4.3 C0p den");
}

// Section 4.5: the thesis' C0p misses the double zero of 1 - T on the real loop
// T0p T0v e^{-Td s}; the true-plant design meets it, and is (3.28) for K = 3.
TEST(TruePlant, ConstantDisturbanceBecomesTheRampDesign) {
  const LoopDesign v = design_loop(spec(2, 0.2, "constant_disturbance"));
  const LoopDesign ideal = design_loop(spec(3, 0.2, "constant_disturbance"));
  const LoopDesign real =
      design_position_loop_true_plant(spec(3, 0.2, "constant_disturbance"), v.T0);
  // T'(0) of the real loop = T0v'(0) + T0p'(0) - Td
  const auto slope = [&](const LoopDesign& p) { return (p.T0 * v.T0).taylor(2)[1] - 0.2; };
  EXPECT_NEAR(slope(ideal), 0.2, kExact);  // = T0v'(0) = Td
  EXPECT_NEAR(slope(real), 0.0, kResidual);
  expect_residuals_small(real, 1);
  expect_exact(real.C0.num, {6.0, 9.0}, "true-plant C0p num");
  EXPECT_NEAR(real.C0.den.coefficient(1), 1.0, kExact);
  EXPECT_NEAR(real.C0.den.coefficient(0), 0.0, 1e-12);  // an integrator, up to rounding
  expect_poles_placed(real, 3.0);
}

// With the velocity loop meeting the same conditions, C0p carries the internal model.
TEST(TruePlant, InternalModelAppearsInC0) {
  const LoopDesign v7 = design_loop(spec(1, 0.2, "ramp_disturbance", {0.5}));
  const LoopDesign p7 =
      design_position_loop_true_plant(spec(3.5, 0.2, "ramp_disturbance", {1.5}), v7.T0);
  expect_residuals_small(p7, 2);
  EXPECT_NEAR(p7.C0.den.coefficient(0), 0.0, 1e-12);  // double pole at 0
  EXPECT_NEAR(p7.C0.den.coefficient(1), 0.0, 1e-12);
  const LoopDesign v8 =
      design_loop(spec(1, 0.2, "constant_disturbance+sine_disturbance", {2, 3}, 1.5));
  const LoopDesign p8 = design_position_loop_true_plant(
      spec(4, 0.2, "constant_disturbance+sine_disturbance", {3, 5}, 1.5), v8.T0);
  expect_residuals_small(p8, 3);
  // s (s^2 + wd^2)
  EXPECT_NEAR(std::abs(p8.C0.den(Complex(0.0, 0.0))), 0.0, 1e-12);
  EXPECT_LT(std::abs(p8.C0.den(Complex(0.0, 1.5))), 1e-12);
}

// The returned C0 in C_p = C0/(1 + C0 (1 - T0v e)/s) and the classical Smith predictor
// with model T0v/s and C0' = s T0/(1 - T0v T0) are the same controller.
TEST(TruePlant, BothSmithStructuresAgree) {
  const double Td = 0.2;
  const LoopDesign v = design_loop(spec(2, Td, "constant_disturbance"));
  const LoopDesign p = design_position_loop_true_plant(spec(3, Td, "constant_disturbance"), v.T0);
  for (const Complex s : {Complex(0.1, 0.5), Complex(-0.3, 3.0), Complex(2.0, -1.0)}) {
    const Complex e = std::exp(-s * Td);
    const Complex tv = v.T0(s), t0 = p.T0(s), c0 = p.C0(s);
    const Complex thesis_form = c0 / (1.0 + c0 * (1.0 - tv * e) / s);
    const Complex c0_smith = s * t0 / (1.0 - tv * t0);
    const Complex smith_form = c0_smith / (1.0 + c0_smith * tv * (1.0 - e) / s);
    EXPECT_LT(std::abs(thesis_form - smith_form), 1e-10 * std::abs(smith_form));
    // and the closed loop is T0 T0v e^{-Td s}
    const Complex plant = tv * e / s;
    const Complex loop = thesis_form * plant / (1.0 + thesis_form * plant);
    EXPECT_LT(std::abs(loop - t0 * tv * e), 1e-10);
  }
}

TEST(TruePlant, RejectsBadInnerLoops) {
  const auto s = spec(3, 0.2, "constant_disturbance");
  EXPECT_THROW(design_position_loop_true_plant(s, TransferFunction::gain(2.0)),
               std::invalid_argument);  // T0v(0) != 1
  EXPECT_THROW(
      design_position_loop_true_plant(s, TransferFunction::from_descending({1.0}, {1.0, -1.0})),
      std::invalid_argument);  // unstable
  EXPECT_THROW(
      design_position_loop_true_plant(s, TransferFunction::from_descending({1.0, 1.0}, {1.0})),
      std::invalid_argument);  // improper
}

}  // namespace
}  // namespace sliderlab::control
