// A friction coefficient as given in a rig file: a constant, or an expression in the time
// t (s), e.g. "6 + sin(0.05*t)" (section 4.9), evaluated with muparser.
#pragma once

#include <memory>
#include <string>

namespace sliderlab::friction {

// A value c(t) in the unit of the parameter it stands for.
//
// Expressions know the variable t (s) only, plus muparser's functions (sin, cos, exp, abs,
// min, max, ...), constants (_pi, _e) and operators (+ - * / ^, comparisons, ?:).
// Evaluating costs a few tens of ns. Every instance owns its own compiled expression, so
// copies can be evaluated on different threads at once; one instance must not be.
class Coefficient {
 public:
  Coefficient();                 // the constant 0
  Coefficient(double constant);  // NOLINT(google-explicit-constructor): a number is a coefficient
  Coefficient(const Coefficient& other);
  Coefficient& operator=(const Coefficient& other);
  Coefficient(Coefficient&& other) noexcept;
  Coefficient& operator=(Coefficient&& other) noexcept;
  ~Coefficient();

  // A number, or an expression in t. An expression without t is folded into a constant.
  // Throws std::invalid_argument with a short reason (syntax error, unknown variable or
  // function, assignment, several results, a non-finite constant).
  static Coefficient parse(const std::string& text);

  double operator()(double t) const { return expression_ ? evaluate(t) : constant_; }
  bool is_constant() const { return !expression_; }
  const std::string& text() const { return text_; }

 private:
  struct Expression;
  double evaluate(double t) const;

  double constant_ = 0;
  std::unique_ptr<Expression> expression_;  // on the heap: the parser holds &t inside it
  std::string text_;
};

}  // namespace sliderlab::friction
