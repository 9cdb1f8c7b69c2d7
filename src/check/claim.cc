#include "check/claim.h"

#include <muParser.h>

#include <algorithm>
#include <boost/algorithm/string/classification.hpp>
#include <boost/algorithm/string/split.hpp>
#include <cmath>
#include <cstdlib>
#include <memory>
#include <stdexcept>

#include "check/sweep_summary.h"
#include "report/metric_table.h"

namespace sliderlab::check {

namespace {

constexpr const char* kNameChars =
    "0123456789_abcdefghijklmnopqrstuvwxyzABCDEFGHIJKLMNOPQRSTUVWXYZ.";

double logical_not(double x) {
  return x == 0 ? 1 : 0;
}

// A parser whose unknown names become variables, noted in first-use order; muparser
// keeps their addresses, so they live in a map that never moves its nodes.
struct ClaimParser {
  explicit ClaimParser(const std::string& expression) {
    parser.DefineNameChars(kNameChars);
    parser.DefineInfixOprt("!", logical_not);
    parser.SetVarFactory(&ClaimParser::make_variable, this);
    try {
      parser.SetExpr(expression);
      parser.Eval();  // parses, so every name is known
    } catch (const mu::Parser::exception_type& e) {
      throw std::invalid_argument("'" + expression + "': " + e.GetMsg());
    }
  }
  static double* make_variable(const char* name, void* self) {
    auto* me = static_cast<ClaimParser*>(self);
    me->order.emplace_back(name);
    return &me->values[name];
  }
  double eval() {
    try {
      return parser.Eval();
    } catch (const mu::Parser::exception_type& e) {
      throw std::invalid_argument("'" + parser.GetExpr() + "': " + e.GetMsg());
    }
  }
  std::map<std::string, double> values;
  std::vector<std::string> order;
  mu::Parser parser;
};

// a top-level `a OP b` with OP one of < <= > >=, and no other operator at depth 0 that
// would bind more loosely (&&, ||, ==, !=, ?:)
struct Comparison {
  std::string left, right;
  bool less = true;  // < or <=: margin right - left; else left - right
};

std::optional<Comparison> top_comparison(const std::string& e) {
  int depth = 0;
  std::optional<size_t> at;
  size_t width = 0;
  for (size_t i = 0; i < e.size(); ++i) {
    const char c = e[i];
    const char next = i + 1 < e.size() ? e[i + 1] : '\0';
    if (c == '(') ++depth;
    if (c == ')') --depth;
    if (depth != 0) continue;
    if (c == '&' || c == '|' || c == '?' || c == ',' || (c == '=' && next == '=') ||
        (c == '!' && next == '='))
      return std::nullopt;
    if (c == '<' || c == '>') {
      if (at) return std::nullopt;  // a chain: no single margin
      at = i;
      width = next == '=' ? 2 : 1;
      i += width - 1;
    }
  }
  if (!at) return std::nullopt;
  return Comparison{e.substr(0, *at), e.substr(*at + width), e[*at] == '<'};
}

// copies the named values into the parser's variables
void bind(ClaimParser& p, const std::map<std::string, double>& values) {
  for (auto& [name, value] : p.values) {
    const auto found = values.find(name);
    if (found == values.end()) throw std::invalid_argument("no value for '" + name + "'");
    value = found->second;
  }
}

std::vector<std::string> words_of(const std::string& name) {
  std::vector<std::string> words;
  return boost::algorithm::split(words, name, boost::is_any_of("."));
}

bool among(const std::vector<std::string>& list, const std::string& word) {
  return std::find(list.begin(), list.end(), word) != list.end();
}

std::string joined(const std::vector<std::string>& list) {
  std::string text;
  for (const std::string& w : list) text += (text.empty() ? "" : ", ") + w;
  return text;
}

// what is wrong with one name, or nothing
std::optional<std::string> name_problem(const std::string& name, const ClaimScope& scope) {
  const std::vector<std::string> w = words_of(name);
  const std::string in = " in '" + name + "'";
  const auto metric = [&](const std::string& m) -> std::optional<std::string> {
    if (among(claim_metrics(), m)) return std::nullopt;
    return "unknown metric '" + m + "'" + in;
  };
  const auto import = scope.imports.find(w.front());
  const bool sweep = among(scope.sweeps, w.front());
  if (w.size() == 2 && among(scope.cases, w[0])) return metric(w[1]);
  if (w.size() == 3 && import != scope.imports.end()) {
    if (!among(import->second, w[1]))
      return "unknown case '" + w[1] + "' of import '" + w[0] + "'" + in +
             " (cases: " + joined(import->second) + ")";
    return metric(w[2]);
  }
  if (w.size() == 3 && sweep) {
    if (auto bad = metric(w[1])) return bad;
    if (among(sweep_stat_names(), w[2])) return std::nullopt;
    return "unknown statistic '" + w[2] + "'" + in + " (" + joined(sweep_stat_names()) + ")";
  }
  if (import != scope.imports.end()) return "'" + name + "' is not IMPORT.CASE.METRIC";
  if (sweep) return "'" + name + "' is not SWEEP.METRIC.STAT";
  if (w.size() == 2)
    return "unknown case '" + w[0] + "'" + in + " (cases: " + joined(scope.cases) + ")";
  if (w.size() == 3) return "unknown import or sweep '" + w[0] + "'" + in;
  return "'" + name + "' is not CASE.METRIC";
}

}  // namespace

const std::vector<std::string>& claim_metrics() {
  static const std::vector<std::string> names = report::metric_names(report::kColumns);
  return names;
}

std::map<std::string, double> metric_values(const report::Metrics& metrics) {
  std::map<std::string, double> values;
  for (const report::MetricSpec& spec : report::metric_table())
    if (spec.outputs & report::kColumns)
      values[spec.name] = report::claim_value(spec.value(metrics));
  return values;
}

double metric_value(const report::Metrics& metrics, const std::string& metric) {
  const std::map<std::string, double> values = metric_values(metrics);
  const auto found = values.find(metric);
  if (found == values.end()) throw std::invalid_argument("unknown metric '" + metric + "'");
  return found->second;
}

std::vector<std::string> claim_names(const std::string& expression) {
  return ClaimParser(expression).order;
}

std::optional<std::string> unknown_name(const std::vector<std::string>& names,
                                        const ClaimScope& scope) {
  for (const std::string& name : names)
    if (auto problem = name_problem(name, scope)) return problem;
  return std::nullopt;
}

ClaimValue evaluate_claim(const std::string& expression,
                          const std::map<std::string, double>& values) {
  ClaimParser whole(expression);
  bind(whole, values);
  ClaimValue value;
  value.holds = whole.eval() != 0;
  if (const auto comparison = top_comparison(expression)) {
    ClaimParser left(comparison->left), right(comparison->right);
    bind(left, values);
    bind(right, values);
    const double a = left.eval(), b = right.eval();
    const double margin = comparison->less ? b - a : a - b;
    if (std::isfinite(margin)) value.margin = margin;
  }
  return value;
}

ClaimValue evaluate_claim(const std::string& expression,
                          const std::map<std::string, std::map<std::string, double>>& cases) {
  ClaimScope scope;
  std::map<std::string, double> values;
  for (const auto& [name, metrics] : cases) {
    scope.cases.push_back(name);
    for (const auto& [metric, v] : metrics) values[name + "." + metric] = v;
  }
  if (const auto unknown = unknown_name(ClaimParser(expression).order, scope))
    throw std::invalid_argument(*unknown);
  return evaluate_claim(expression, values);
}

}  // namespace sliderlab::check
