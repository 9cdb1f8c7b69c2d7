#include "friction/coefficient.h"

#include <muParser.h>

#include <algorithm>
#include <atomic>
#include <charconv>
#include <cmath>
#include <cstdint>
#include <numbers>
#include <stdexcept>
#include <system_error>
#include <unordered_map>

#include "util/decimal.h"

namespace sliderlab::friction {

struct Coefficient::Program {
  std::string text;
  std::uint64_t id = 0;  // never reused, unlike an address
};

namespace {

// A parser bound to its own t (s). Parsers store the address of every variable in their
// bytecode, so an Expression stays where it was made, on the heap.
struct Expression {
  explicit Expression(const std::string& text) {
    parser.DefineVar("t", &t);
    // muparser 2.3.3 ships _pi as 3.141592653589
    parser.DefineConst("_pi", std::numbers::pi);
    parser.SetExpr(text);
  }
  double t = 0;  // s
  mu::Parser parser;
};

// The calling thread's compiled expressions, by program id. Entries whose coefficient is
// gone are dropped whenever the table has doubled since the last sweep.
class ThreadExpressions {
 public:
  Expression& of(const std::shared_ptr<const Coefficient::Program>& program) {
    const auto found = entries_.find(program->id);
    if (found != entries_.end()) return *found->second.expression;
    return adopt(program, std::make_unique<Expression>(program->text));
  }

  Expression& adopt(const std::shared_ptr<const Coefficient::Program>& program,
                    std::unique_ptr<Expression> expression) {
    if (entries_.size() >= sweep_at_) {
      std::erase_if(entries_, [](const auto& entry) { return entry.second.owner.expired(); });
      sweep_at_ = std::max(kFirstSweep, 2 * entries_.size());
    }
    Entry& entry = entries_[program->id];
    entry = {program, std::move(expression)};
    return *entry.expression;
  }

 private:
  static constexpr std::size_t kFirstSweep = 64;
  struct Entry {
    std::weak_ptr<const Coefficient::Program> owner;
    std::unique_ptr<Expression> expression;
  };
  std::unordered_map<std::uint64_t, Entry> entries_;
  std::size_t sweep_at_ = kFirstSweep;
};

ThreadExpressions& thread_expressions() {
  thread_local ThreadExpressions expressions;
  return expressions;
}

std::shared_ptr<const Coefficient::Program> new_program(const std::string& text) {
  static std::atomic<std::uint64_t> next_id{1};
  return std::make_shared<const Coefficient::Program>(Coefficient::Program{text, next_id++});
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

// muparser's stack grows with the nesting and its bytecode with the length: a coefficient
// far beyond any formula a person writes is refused before it reaches the parser
constexpr std::size_t kMaxExpressionLength = 4096;
constexpr int kMaxExpressionDepth = 64;

int nesting_depth(const std::string& text) {
  int depth = 0, deepest = 0;
  for (const char c : text) {
    depth += c == '(' ? 1 : c == ')' ? -1 : 0;
    deepest = std::max(deepest, depth);
  }
  return deepest;
}

bool is_blank(const std::string& text) {
  return text.find_first_not_of(" \t\r\n") == std::string::npos;
}

}  // namespace

Coefficient::Coefficient(double constant)
    : constant_(constant), text_(util::shortest_decimal(constant)) {}

Coefficient::Coefficient() : Coefficient(0.0) {}

double Coefficient::evaluate(double t) const {
  Expression& expression = thread_expressions().of(program_);
  expression.t = t;
  return expression.parser.Eval();
}

Coefficient Coefficient::parse(const std::string& text) {
  if (is_blank(text)) throw std::invalid_argument("empty value");
  if (text.size() > kMaxExpressionLength)
    throw std::invalid_argument("an expression of " + std::to_string(text.size()) +
                                " characters; at most " + std::to_string(kMaxExpressionLength));
  if (nesting_depth(text) > kMaxExpressionDepth)
    throw std::invalid_argument("an expression nested " + std::to_string(nesting_depth(text)) +
                                " parentheses deep; at most " +
                                std::to_string(kMaxExpressionDepth));
  const auto quoted = "'" + text + "'";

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
  std::unique_ptr<Expression> expression;
  try {
    // muparser refuses some texts (over 20000 characters) as soon as it is given them
    expression = std::make_unique<Expression>(text);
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
  // the parser compiled for checking serves this thread's evaluations
  c.program_ = new_program(text);
  thread_expressions().adopt(c.program_, std::move(expression));
  return c;
}

}  // namespace sliderlab::friction
