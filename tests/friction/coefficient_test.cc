// Coefficients: constants, expressions of t (section 4.9), errors, copies and threads;
// evaluation is const (it reads the coefficient only), so threads may share one instance.
#include "friction/coefficient.h"

#include <gtest/gtest.h>

#include <cmath>
#include <numbers>
#include <stdexcept>
#include <string>
#include <thread>
#include <vector>

#include "friction/registry.h"

namespace sliderlab::friction {
namespace {

TEST(Coefficient, ConstantsStayConstants) {
  const Coefficient c = Coefficient::parse("5.5");
  EXPECT_TRUE(c.is_constant());
  EXPECT_EQ(c(0), 5.5);
  EXPECT_EQ(c(1e3), 5.5);
  EXPECT_EQ(c.text(), "5.5");
  EXPECT_EQ(Coefficient(0.1).text(), "0.1");
  EXPECT_EQ(Coefficient()(3.0), 0.0);
}

TEST(Coefficient, ExpressionWithoutTFoldsToAConstant) {
  const Coefficient c = Coefficient::parse("2 * 3 + _pi");
  EXPECT_TRUE(c.is_constant());
  EXPECT_DOUBLE_EQ(c(7.0), 6 + std::numbers::pi);
  EXPECT_EQ(c.text(), "2 * 3 + _pi");
}

TEST(Coefficient, ThesisTimeVaryingCoulombLevel) {
  const Coefficient a_c = Coefficient::parse("6 + sin(0.05*t)");
  EXPECT_FALSE(a_c.is_constant());
  EXPECT_EQ(a_c.text(), "6 + sin(0.05*t)");
  for (double t = 0; t < 300; t += 0.731) EXPECT_NEAR(a_c(t), 6 + std::sin(0.05 * t), 1e-14);
}

TEST(Coefficient, OperatorsAndConditionals) {
  const Coefficient c = Coefficient::parse("t < 10 ? 5 : 5 + 0.1*(t - 10)^2");
  EXPECT_DOUBLE_EQ(c(3), 5);
  EXPECT_DOUBLE_EQ(c(12), 5.4);
  const Coefficient m = Coefficient::parse("max(4, min(t, 6)) + abs(-1) + exp(0)");
  EXPECT_DOUBLE_EQ(m(5), 7);
}

void expect_rejected(const std::string& text, const std::string& reason) {
  try {
    Coefficient::parse(text);
    ADD_FAILURE() << "'" << text << "' was accepted";
  } catch (const std::invalid_argument& error) {
    EXPECT_NE(std::string(error.what()).find(reason), std::string::npos)
        << "'" << text << "': " << error.what();
  }
}

TEST(Coefficient, ParseErrorsSayWhy) {
  expect_rejected("", "empty");
  expect_rejected("   ", "empty");
  expect_rejected("6 + sin(0.05*x)", "unknown variable 'x' (only t");
  expect_rejected("6 + speed", "unknown variable 'speed'");
  expect_rejected("6 +", "neither a number nor an expression of t");
  expect_rejected("sin(t", "neither a number nor an expression of t");
  expect_rejected("foo(t)", "neither a number nor an expression of t");
  expect_rejected("1, t", "one expression expected");
  expect_rejected("t = 3", "assignment");
  expect_rejected("t += 1", "assignment");
  expect_rejected("1/0", "not finite");
  expect_rejected("1e999", "out of the range");
  expect_rejected("inf", "not finite");
  expect_rejected("nan", "not finite");
  // comparisons are not assignments
  EXPECT_NO_THROW(Coefficient::parse("t >= 1 ? 1 : (t == 0.5 ? 2 : 3)"));
}

// muparser refuses an expression of 20000 characters or more when it is handed the text
TEST(Coefficient, OverlongExpressionIsAParseError) {
  std::string text = "t";
  while (text.size() < 20001) text += "+t";
  // past the length limit, and past what muparser refuses on sight (20000): an error
  expect_rejected(text, "at most 4096");
  text.resize(4095);  // ends in 't', just inside the limit
  EXPECT_FALSE(Coefficient::parse(text).is_constant());
}

TEST(Coefficient, CopiesAreIndependent) {
  Coefficient a = Coefficient::parse("1 + 2*t");
  Coefficient b = a;  // shares the expression; each thread evaluates it in its own parser
  Coefficient c;
  c = b;
  Coefficient d = std::move(a);
  EXPECT_DOUBLE_EQ(b(1), 3);
  EXPECT_DOUBLE_EQ(c(2), 5);
  EXPECT_DOUBLE_EQ(d(3), 7);
  EXPECT_DOUBLE_EQ(b(4), 9);
  EXPECT_EQ(c.text(), "1 + 2*t");
  c = Coefficient(2.0);
  EXPECT_TRUE(c.is_constant());
  EXPECT_DOUBLE_EQ(b(0), 1);
  std::vector<Coefficient> many(100, b);  // copies of copies
  for (std::size_t i = 0; i < many.size(); ++i)
    EXPECT_DOUBLE_EQ(many[i](static_cast<double>(i)), 1 + 2.0 * static_cast<double>(i));
}

TEST(Coefficient, CopiesEvaluateConcurrently) {
  const Coefficient prototype = Coefficient::parse("6 + sin(0.05*t)");
  std::vector<Coefficient> copies(4, prototype);
  std::vector<int> wrong(copies.size(), 0);
  std::vector<std::thread> threads;
  for (std::size_t i = 0; i < copies.size(); ++i)
    threads.emplace_back([&, i] {
      for (int k = 0; k < 200'000; ++k) {
        const double t = 1e-3 * k + static_cast<double>(i);
        if (std::abs(copies[i](t) - (6 + std::sin(0.05 * t))) > 1e-14) ++wrong[i];
      }
    });
  for (auto& thread : threads) thread.join();
  for (int w : wrong) EXPECT_EQ(w, 0);
}

TEST(Coefficient, OneConstInstanceEvaluatesOnManyThreadsAtOnce) {
  const Coefficient shared = Coefficient::parse("6 + sin(0.05*t)");
  std::vector<int> wrong(4, 0);
  std::vector<std::thread> threads;
  for (std::size_t i = 0; i < wrong.size(); ++i)
    threads.emplace_back([&, i] {
      for (int k = 0; k < 200'000; ++k) {
        const double t = 1e-3 * k + static_cast<double>(i);
        if (std::abs(shared(t) - (6 + std::sin(0.05 * t))) > 1e-14) ++wrong[i];
      }
    });
  for (auto& thread : threads) thread.join();
  for (int w : wrong) EXPECT_EQ(w, 0);
  EXPECT_EQ(shared.text(), "6 + sin(0.05*t)");
}

TEST(Coefficient, ResultsAreBitIdenticalAcrossCopiesAndThreads) {
  const std::string text = "5 + _pi*t^2 / (1 + exp(-t)) - (t > 2 ? 0.25 : 0)";
  const Coefficient a = Coefficient::parse(text);
  const std::vector<double> times = {3.5, 0.0, 1e-3, 2.0, 2.0000001, 17.25, 0.5};
  std::vector<double> first;
  for (double t : times) first.push_back(a(t));
  const Coefficient copy = a;
  std::vector<double> on_other_thread(times.size());
  std::thread([&] {
    const Coefficient fresh = Coefficient::parse(text);
    for (std::size_t i = times.size(); i-- > 0;) on_other_thread[i] = fresh(times[i]);
  }).join();
  for (std::size_t i = 0; i < times.size(); ++i) {
    EXPECT_EQ(copy(times[i]), first[i]) << times[i];
    EXPECT_EQ(on_other_thread[i], first[i]) << times[i];
    const double t = times[i];
    const double expected =
        5 + std::numbers::pi * (t * t) / (1 + std::exp(-t)) - (t > 2 ? 0.25 : 0);
    EXPECT_NEAR(first[i], expected, 1e-12 * std::abs(expected)) << t;
  }
}

TEST(Coefficient, ManyShortLivedExpressionsNeverMixUp) {
  // coefficients made and dropped in turn reuse memory; each must still be its own expression
  for (int k = 0; k < 1000; ++k) {
    const Coefficient c = Coefficient::parse("t + " + std::to_string(k));
    EXPECT_EQ(c(0.5), 0.5 + k) << k;
  }
  const Coefficient kept = Coefficient::parse("2*t");
  for (int k = 0; k < 300; ++k) Coefficient::parse("t - " + std::to_string(k))(1.0);
  EXPECT_EQ(kept(21.0), 42.0);
}

TEST(CheckParameter, ConstantsAgainstTheMinimum) {
  const ParameterSpec spec = shared_parameter("a_c");
  EXPECT_NO_THROW(check_parameter(spec, Coefficient(0.0), 10, 1e-3));
  EXPECT_THROW(check_parameter(spec, Coefficient(-1.0), 10, 1e-3), std::invalid_argument);
}

TEST(CheckParameter, ExpressionsSampledAtEveryTick) {
  const ParameterSpec spec = shared_parameter("a_c");
  EXPECT_NO_THROW(check_parameter(spec, Coefficient::parse("6 + sin(0.05*t)"), 200, 1e-3));
  // negative only after t = 5 s: caught on a 10 s run, not on a 4 s one
  const Coefficient falling = Coefficient::parse("5 - t");
  EXPECT_NO_THROW(check_parameter(spec, falling, 4, 1e-3));
  try {
    check_parameter(spec, falling, 10, 1e-3);
    ADD_FAILURE() << "accepted";
  } catch (const std::invalid_argument& error) {
    const std::string what = error.what();
    EXPECT_NE(what.find("friction.a_c"), std::string::npos) << what;
    EXPECT_NE(what.find("below the minimum"), std::string::npos) << what;
  }
  EXPECT_THROW(check_parameter(spec, Coefficient::parse("sqrt(1 - t)"), 2, 1e-3),
               std::invalid_argument);
}

}  // namespace
}  // namespace sliderlab::friction
