#include "control/design.h"

#include <Eigen/Dense>
#include <algorithm>
#include <cmath>
#include <complex>
#include <sstream>
#include <stdexcept>

#include "control/taylor_series.h"
#include "util/decimal.h"
#include "util/field_error.h"

namespace sliderlab::control {

namespace {

using Complex = std::complex<double>;

// reciprocal condition number of the equilibrated system below which conditions count as
// dependent (or conflicting)
constexpr double kMinReciprocalCondition = 1e-12;
// a solved design whose residuals exceed this (relative) is rejected rather than returned
constexpr double kMaxResidual = 1e-8;
// the range of K (1/s) and wd (rad/s) the design's polynomial arithmetic stays exact in
constexpr double kMinPole = 1e-6;
constexpr double kMaxPole = 1e6;
// e^{-K Td} is still a normal double
constexpr double kMaxDelayPoles = 700;
// the largest |alpha_i| of Q's denominator
constexpr double kMaxFreeCoefficient = 1e12;

using util::FieldError;

// field: the parameter's short name, which is also how the message names it
void require_finite(double x, const std::string& field) {
  if (!std::isfinite(x)) throw FieldError(field, field + " must be finite");
}

double factorial(int k) {
  double f = 1.0;
  for (int i = 2; i <= k; ++i) f *= static_cast<double>(i);
  return f;
}

// One scalar equation: row . numQ_coefficients = rhs, plus how to report it.
struct Condition {
  enum class Kind { ramp_tracking, derivative, sine_real, sine_imag } kind;
  int order = 0;  // derivative order at s = 0
  std::string text;
};

std::vector<Condition> conditions_of(const DesignObjective& objective) {
  std::vector<Condition> out;
  if (objective.ramp_tracking) out.push_back({Condition::Kind::ramp_tracking, 1, "d/ds T0(0) = 0"});
  if (objective.reject_constant || objective.reject_ramp)
    out.push_back({Condition::Kind::derivative, 1, "d/ds T(0) = 0"});
  if (objective.reject_ramp) out.push_back({Condition::Kind::derivative, 2, "d^2/ds^2 T(0) = 0"});
  if (objective.reject_sine_frequency) {
    out.push_back({Condition::Kind::sine_real, 0, "Re T(j wd) = 1"});
    out.push_back({Condition::Kind::sine_imag, 0, "Im T(j wd) = 0"});
  }
  return out;
}

// Evaluates every condition (and T(0) = 1) on the full delay-free loop `total`.
std::vector<InterpolationResidual> evaluate_residuals(const DesignObjective& objective,
                                                      const TransferFunction& total, double delay) {
  std::vector<InterpolationResidual> out;
  out.push_back({"T(0) = 1", total.dc_gain() - 1.0});
  const std::vector<double> t0 = total.taylor(3);
  const std::vector<double> t = series_product(t0, delay_series(delay, 3));
  for (const Condition& c : conditions_of(objective)) {
    double r = 0;
    switch (c.kind) {
      case Condition::Kind::ramp_tracking:
        r = t0[1];
        break;
      case Condition::Kind::derivative:
        r = factorial(c.order) * t[static_cast<size_t>(c.order)];
        break;
      case Condition::Kind::sine_real:
      case Condition::Kind::sine_imag: {
        const double wd = *objective.reject_sine_frequency;
        // exact delay factor, not its series
        const Complex value = total(Complex(0.0, wd)) * std::exp(Complex(0.0, -wd * delay));
        r = c.kind == Condition::Kind::sine_real ? value.real() - 1.0 : value.imag();
        break;
      }
    }
    out.push_back({c.text, r});
  }
  return out;
}

// alpha4 is the first free coefficient of Q's denominator (the thesis' numbering)
std::string free_pole_name(size_t index) {
  return "alpha" + std::to_string(index + 4);
}

// Which coefficient of denQ = s^n + alpha[0] s^{n-1} + ... + alpha[n-1] to blame for its
// instability: the first that is not positive (for n <= 2 positive coefficients are
// also sufficient), else the last one.
size_t unstable_free_pole(const std::vector<double>& alpha) {
  for (size_t i = 0; i < alpha.size(); ++i)
    if (!(alpha[i] > 0)) return i;
  return alpha.empty() ? 0 : alpha.size() - 1;
}

void validate_spec(const LoopDesignSpec& spec) {
  require_finite(spec.K, "K");
  require_finite(spec.delay, "delay");
  if (spec.K <= 0) throw FieldError("K", "K must be > 0");
  // outside these the polynomial arithmetic underflows or overflows a double
  if (spec.K < kMinPole || spec.K > kMaxPole)
    throw FieldError("K", "K = " + util::shortest_decimal(spec.K) + " 1/s is outside [" +
                              util::shortest_decimal(kMinPole) + ", " +
                              util::shortest_decimal(kMaxPole) + "] 1/s");
  if (spec.delay < 0) throw FieldError("delay", "delay must be >= 0");
  if (spec.delay * spec.K > kMaxDelayPoles)
    throw FieldError("K", "K = " + util::shortest_decimal(spec.K) + " 1/s is too fast for Td = " +
                              util::shortest_decimal(spec.delay) + " s: K Td must be at most " +
                              util::shortest_decimal(kMaxDelayPoles) + " (e^{-K Td} underflows)");
  for (size_t i = 0; i < spec.q_denominator.size(); ++i) {
    const std::string name = free_pole_name(i);
    require_finite(spec.q_denominator[i], name);
    // beyond this Q's denominator has roots a double cannot tell apart from 0 or infinity
    if (std::abs(spec.q_denominator[i]) > kMaxFreeCoefficient)
      throw FieldError(name, name + " = " + util::shortest_decimal(spec.q_denominator[i]) +
                                 " is beyond +-" + util::shortest_decimal(kMaxFreeCoefficient));
  }
  if (spec.objective.reject_sine_frequency) {
    const double wd = *spec.objective.reject_sine_frequency;
    require_finite(wd, "wd");
    if (wd <= 0) throw FieldError("wd", "wd must be > 0");
    if (wd < kMinPole || wd > kMaxPole)
      throw FieldError("wd", "wd = " + util::shortest_decimal(wd) + " rad/s is outside [" +
                                 util::shortest_decimal(kMinPole) + ", " +
                                 util::shortest_decimal(kMaxPole) + "] rad/s");
  }
}

void validate_inner(const TransferFunction& inner) {
  // T0v is designed, not given: its errors blame no field
  for (const Polynomial* p : {&inner.num, &inner.den})
    for (double c : p->ascending())
      if (!std::isfinite(c)) throw std::invalid_argument("inner loop coefficient must be finite");
  if (inner.den.is_zero() || !inner.is_proper())
    throw std::invalid_argument("inner loop must be a proper transfer function");
  if (!inner.den.is_hurwitz()) throw std::invalid_argument("inner loop must be stable");
  if (std::abs(inner.dc_gain() - 1.0) > 1e-9)
    throw std::invalid_argument("inner loop must have unit DC gain (T0v(0) = 1)");
}

// The engine: conditions imposed on T = inner * T0 * e^{-Td s}.
LoopDesign solve_design(const LoopDesignSpec& spec, const TransferFunction& inner) {
  validate_spec(spec);
  validate_inner(inner);
  const std::vector<Condition> conditions = conditions_of(spec.objective);
  const int n = static_cast<int>(conditions.size());
  const size_t free_poles = n > 0 ? static_cast<size_t>(n - 1) : 0;
  if (spec.q_denominator.size() != free_poles) {
    std::ostringstream msg;
    msg << "objective '" << spec.objective.to_string() << "' needs " << free_poles
        << " free pole parameter(s) of Q (alpha4, alpha5, ...), got " << spec.q_denominator.size();
    // blame the first missing or the first superfluous parameter
    const size_t blamed = std::min(spec.q_denominator.size(), free_poles);
    throw FieldError(free_pole_name(blamed), msg.str());
  }

  std::vector<double> den_desc{1.0};
  den_desc.insert(den_desc.end(), spec.q_denominator.begin(), spec.q_denominator.end());
  const Polynomial denQ = Polynomial::from_descending(den_desc);
  if (!denQ.is_hurwitz())
    throw FieldError(free_pole_name(unstable_free_pole(spec.q_denominator)),
                     "denominator of Q " + denQ.to_string() + " is not Hurwitz");

  const double K = spec.K;
  const Polynomial s_plus_k{K, 1.0};
  const Polynomial den_t0 = s_plus_k * s_plus_k * denQ;

  LoopDesign design;
  design.delay = spec.delay;
  design.inner = inner;

  if (n == 0) {
    // Q = 0: the common factor s + K cancels, T0 = K/(s+K), C0 = K
    design.Q = TransferFunction::gain(0.0);
    design.T0 = {Polynomial{K}, s_plus_k};
    design.C0 = TransferFunction::gain(K);
    design.residuals = evaluate_residuals(spec.objective, inner * design.T0, spec.delay);
    return design;
  }

  // T0 = A + sum_i c_i B_i with A = K/(s+K), B_i = s^{i+1}/((s+K)^2 denQ), c_i of numQ
  const TransferFunction A{Polynomial{K}, s_plus_k};
  std::vector<TransferFunction> B;
  B.reserve(static_cast<size_t>(n));
  for (int i = 0; i < n; ++i) B.push_back({Polynomial::monomial(i + 1), den_t0});

  const int terms = 3;
  const std::vector<double> e = delay_series(spec.delay, terms);
  const std::vector<double> a0 = (inner * A).taylor(terms);
  const std::vector<double> a = series_product(a0, e);
  std::vector<std::vector<double>> b0, b;
  for (const auto& basis : B) {
    b0.push_back((inner * basis).taylor(terms));
    b.push_back(series_product(b0.back(), e));
  }

  Eigen::MatrixXd M(n, n);
  Eigen::VectorXd rhs(n);
  for (int r = 0; r < n; ++r) {
    const Condition& c = conditions[static_cast<size_t>(r)];
    const auto k = static_cast<size_t>(c.order);
    switch (c.kind) {
      case Condition::Kind::ramp_tracking:
        for (int i = 0; i < n; ++i) M(r, i) = b0[static_cast<size_t>(i)][k];
        rhs(r) = -a0[k];
        break;
      case Condition::Kind::derivative:
        for (int i = 0; i < n; ++i) M(r, i) = b[static_cast<size_t>(i)][k];
        rhs(r) = -a[k];
        break;
      case Condition::Kind::sine_real:
      case Condition::Kind::sine_imag: {
        // inner (A + sum c_i B_i) = e^{j wd Td} at s = j wd
        const double wd = *spec.objective.reject_sine_frequency;
        const Complex jw(0.0, wd);
        const Complex g = inner(jw);
        const Complex target = std::exp(Complex(0.0, wd * spec.delay)) - g * A(jw);
        const bool re = c.kind == Condition::Kind::sine_real;
        for (int i = 0; i < n; ++i) {
          const Complex v = g * B[static_cast<size_t>(i)](jw);
          M(r, i) = re ? v.real() : v.imag();
        }
        rhs(r) = re ? target.real() : target.imag();
        break;
      }
    }
  }

  // equilibrate rows and columns so the conditioning test does not depend on units or K
  Eigen::VectorXd row_scale(n), col_scale(n);
  for (int r = 0; r < n; ++r) {
    const double m = M.row(r).cwiseAbs().maxCoeff();
    if (!(m > 0) || !std::isfinite(m))
      throw FieldError("objective", "condition '" + conditions[static_cast<size_t>(r)].text +
                                        "' does not depend on Q: ill-posed objective");
    row_scale(r) = 1.0 / m;
  }
  Eigen::MatrixXd S = row_scale.asDiagonal() * M;
  for (int i = 0; i < n; ++i) {
    const double m = S.col(i).cwiseAbs().maxCoeff();
    col_scale(i) = m > 0 ? 1.0 / m : 1.0;
  }
  S = S * col_scale.asDiagonal();
  const Eigen::JacobiSVD<Eigen::MatrixXd> svd(S);
  const Eigen::VectorXd& sv = svd.singularValues();
  if (!(sv(n - 1) > kMinReciprocalCondition * sv(0)))
    throw FieldError("objective", "objective '" + spec.objective.to_string() +
                                      "' gives dependent or conflicting conditions for this K and "
                                      "delay (singular interpolation system)");
  const Eigen::VectorXd y = S.fullPivLu().solve(row_scale.asDiagonal() * rhs);
  const Eigen::VectorXd x = col_scale.asDiagonal() * y;

  std::vector<double> numq(static_cast<size_t>(n));
  for (int i = 0; i < n; ++i) numq[static_cast<size_t>(i)] = x(i);
  const Polynomial numQ(numq);
  design.Q = {numQ, denQ};
  design.T0 = {K * s_plus_k * denQ + Polynomial::monomial(1) * numQ, den_t0};
  // (den_t0 - num_t0)/s written out, so the root s = 0 cancels exactly
  design.C0 = {design.T0.num, s_plus_k * denQ - numQ};
  design.residuals = evaluate_residuals(spec.objective, inner * design.T0, spec.delay);
  for (const auto& r : design.residuals)
    if (!(std::abs(r.residual) <= kMaxResidual * std::max(1.0, x.cwiseAbs().maxCoeff())))
      throw FieldError("objective", "design for objective '" + spec.objective.to_string() +
                                        "' is numerically ill-posed (residual of '" + r.condition +
                                        "' is " + std::to_string(r.residual) + ")");
  return design;
}

}  // namespace

DesignObjective DesignObjective::parse(const std::string& text, std::optional<double> wd) {
  DesignObjective objective;
  bool sine = false;
  if (text.empty()) throw FieldError("objective", "empty objective");
  std::string::size_type start = 0;
  while (true) {
    const auto end = text.find('+', start);
    std::string term = text.substr(start, end == std::string::npos ? end : end - start);
    // tolerate spaces around '+'
    const auto first = term.find_first_not_of(" \t");
    const auto last = term.find_last_not_of(" \t");
    term = first == std::string::npos ? "" : term.substr(first, last - first + 1);
    if (term == "step") {
    } else if (term == "ramp") {
      objective.ramp_tracking = true;
    } else if (term == "constant_disturbance") {
      objective.reject_constant = true;
    } else if (term == "ramp_disturbance") {
      objective.reject_constant = true;
      objective.reject_ramp = true;
    } else if (term == "sine_disturbance") {
      sine = true;
    } else {
      throw FieldError("objective", "unknown objective term '" + term +
                                        "' (expected step, ramp, constant_disturbance, "
                                        "ramp_disturbance or sine_disturbance)");
    }
    if (end == std::string::npos) break;
    start = end + 1;
  }
  if (sine) {
    if (!wd) throw FieldError("wd", "objective term 'sine_disturbance' needs wd");
    if (!std::isfinite(*wd) || *wd <= 0)
      throw FieldError("wd", "objective term 'sine_disturbance' needs wd > 0");
    objective.reject_sine_frequency = *wd;
  }
  return objective;
}

std::string DesignObjective::to_string() const {
  std::vector<std::string> terms;
  if (ramp_tracking) terms.emplace_back("ramp");
  if (reject_constant || reject_ramp) terms.emplace_back("constant_disturbance");
  if (reject_ramp) terms.emplace_back("ramp_disturbance");
  if (reject_sine_frequency) terms.emplace_back("sine_disturbance");
  if (terms.empty()) return "step";
  std::string out = terms.front();
  for (size_t i = 1; i < terms.size(); ++i) out += "+" + terms[i];
  return out;
}

int DesignObjective::condition_count() const {
  return static_cast<int>(conditions_of(*this).size());
}

LoopDesign design_loop(const LoopDesignSpec& spec) {
  return solve_design(spec, TransferFunction::gain(1.0));
}

LoopDesign design_position_loop_true_plant(const LoopDesignSpec& spec,
                                           const TransferFunction& T0v) {
  return solve_design(spec, T0v);
}

}  // namespace sliderlab::control
