#include "friction/coefficient.h"

#include <muParser.h>

#include <array>
#include <charconv>
#include <cmath>
#include <numbers>
#include <stdexcept>
#include <system_error>

namespace sliderlab::friction {

// A parser bound to its own t. Parsers store the address of every variable in their
// bytecode, so an Expression is never copied: a copy compiles the text anew.
struct Coefficient::Expression {
  explicit Expression(const std::string& text) {
    parser.DefineVar("t", &t);
    // muparser 2.3.3 ships _pi as 3.141592653589
    parser.DefineConst("_pi", std::numbers::pi);
    parser.SetExpr(text);
  }
  double t = 0;  // s
  mu::Parser parser;
};

namespace {

std::string shortest(double value) {
  std::array<char, 32> buffer{};
  const auto result = std::to_chars(buffer.data(), buffer.data() + buffer.size(), value);
  return std::string(buffer.data(), result.ptr);
}

// '=', '+=', '*=', ... would write to t; comparisons (==, !=, <=, >=) are fine
bool has_assignment(const std::string& text) {
  for (std::size_t i = 0; i < text.size(); ++i) {
    if (text[i] != '=') continue;
    const char before = i > 0 ? text[i - 1] : ' ';
    const char after = i + 1 < text.size() ? text[i + 1] : ' ';
    if (after == '=') {
      ++i;  // '=='
      continue;
    }
    if (before != '<' && before != '>' && before != '!') return true;
  }
  return false;
}

bool is_blank(const std::string& text) {
  return text.find_first_not_of(" \t\r\n") == std::string::npos;
}

}  // namespace

Coefficient::Coefficient(double constant) : constant_(constant), text_(shortest(constant)) {}

Coefficient::Coefficient(const Coefficient& other)
    : constant_(other.constant_),
      expression_(other.expression_ ? std::make_unique<Expression>(other.text_) : nullptr),
      text_(other.text_) {}

Coefficient& Coefficient::operator=(const Coefficient& other) {
  if (this != &other) *this = Coefficient(other);
  return *this;
}

Coefficient::Coefficient() : Coefficient(0.0) {}
Coefficient::Coefficient(Coefficient&& other) noexcept = default;
Coefficient& Coefficient::operator=(Coefficient&& other) noexcept = default;
Coefficient::~Coefficient() = default;

double Coefficient::evaluate(double t) const {
  expression_->t = t;
  return expression_->parser.Eval();
}

Coefficient Coefficient::parse(const std::string& text) {
  const auto quoted = "'" + text + "'";
  if (is_blank(text)) throw std::invalid_argument("empty value");

  // a plain number needs no parser
  double value = 0;
  const char* end = text.data() + text.size();
  const auto number = std::from_chars(text.data(), end, value);
  if (number.ec == std::errc::result_out_of_range && number.ptr == end)
    throw std::invalid_argument(quoted + " is out of the range of a double");
  if (number.ec == std::errc() && number.ptr == end) {
    if (!std::isfinite(value)) throw std::invalid_argument(quoted + " is not finite");
    Coefficient c(value);
    c.text_ = text;
    return c;
  }

  if (has_assignment(text))
    throw std::invalid_argument(quoted + ": assignment is not allowed in an expression of t");
  auto expression = std::make_unique<Expression>(text);
  try {
    // GetUsedVar() parses with unknown names collected instead of rejected
    for (const auto& [name, address] : expression->parser.GetUsedVar())
      if (name != "t")
        throw std::invalid_argument(quoted + ": unknown variable '" + name +
                                    "' (only t, the time in s, is defined)");
    value = expression->parser.Eval();
    if (expression->parser.GetNumResults() != 1)
      throw std::invalid_argument(quoted + ": one expression expected, got " +
                                  std::to_string(expression->parser.GetNumResults()) +
                                  " separated by ','");
  } catch (const mu::Parser::exception_type& error) {
    throw std::invalid_argument(quoted +
                                " is neither a number nor an expression of t: " + error.GetMsg());
  }

  Coefficient c;
  c.text_ = text;
  if (expression->parser.GetUsedVar().empty()) {
    // no t: a constant written as an expression, checked like any constant
    if (!std::isfinite(value)) throw std::invalid_argument(quoted + " is not finite");
    c.constant_ = value;
    return c;
  }
  c.expression_ = std::move(expression);
  return c;
}

}  // namespace sliderlab::friction
