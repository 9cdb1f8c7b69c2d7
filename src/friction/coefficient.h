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
// Evaluating costs a few tens of ns. A coefficient never changes once made: evaluation
// runs the expression in a parser the calling thread owns (compiled on its first use
// there), so one instance, const or not, can be evaluated on several threads at once, and
// copies share the text instead of compiling it again.
class Coefficient {
 public:
  Coefficient();                 // the constant 0
  Coefficient(double constant);  // NOLINT(google-explicit-constructor): a number is a coefficient

  // A number, or an expression in t. An expression without t is folded into a constant.
  // Throws std::invalid_argument with a short reason (syntax error, unknown variable or
  // function, assignment, several results, a non-finite constant).
  static Coefficient parse(const std::string& text);

  // c(t) at time t (s); reads the coefficient, writes only the calling thread's parser
  double operator()(double t) const { return program_ ? evaluate(t) : constant_; }
  bool is_constant() const { return !program_; }
  const std::string& text() const { return text_; }

  struct Program;  // an expression's text and identity, shared by copies

 private:
  double evaluate(double t) const;

  double constant_ = 0;
  std::shared_ptr<const Program> program_;  // null for a constant
  std::string text_;
};

}  // namespace sliderlab::friction
