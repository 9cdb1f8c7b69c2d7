#include "control/design.h"

#include <Eigen/Dense>
#include <algorithm>
#include <cmath>
#include <complex>
#include <limits>
#include <sstream>
#include <stdexcept>
#include <unsupported/Eigen/MatrixFunctions>

namespace sliderlab::control {

namespace {

using Complex = std::complex<double>;

// reciprocal condition number of the equilibrated system below which conditions count as
// dependent (or conflicting)
constexpr double kMinReciprocalCondition = 1e-12;
// a solved design whose residuals exceed this (relative) is rejected rather than returned
constexpr double kMaxResidual = 1e-8;
// Taylor coefficient treated as zero when counting the order of a zero at s = 0
constexpr double kZeroCoefficient = 1e-9;

void require_finite(double x, const std::string& name) {
  if (!std::isfinite(x)) throw std::invalid_argument(name + " must be finite");
}

std::vector<double> delay_series(double delay, int terms) {
  std::vector<double> c(static_cast<size_t>(terms));
  double term = 1.0;
  for (int k = 0; k < terms; ++k) {
    c[static_cast<size_t>(k)] = term;
    term *= -delay / static_cast<double>(k + 1);
  }
  return c;
}

std::vector<double> series_product(const std::vector<double>& a, const std::vector<double>& b) {
  std::vector<double> c(std::min(a.size(), b.size()), 0.0);
  for (size_t k = 0; k < c.size(); ++k)
    for (size_t j = 0; j <= k; ++j) c[k] += a[j] * b[k - j];
  return c;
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

void validate_spec(const LoopDesignSpec& spec) {
  require_finite(spec.K, "K");
  require_finite(spec.delay, "delay");
  if (spec.K <= 0) throw std::invalid_argument("K must be > 0");
  if (spec.delay < 0) throw std::invalid_argument("delay must be >= 0");
  for (size_t i = 0; i < spec.q_denominator.size(); ++i)
    require_finite(spec.q_denominator[i], "alpha" + std::to_string(i + 4));
  if (spec.objective.reject_sine_frequency) {
    const double wd = *spec.objective.reject_sine_frequency;
    require_finite(wd, "wd");
    if (wd <= 0) throw std::invalid_argument("wd must be > 0");
  }
}

void validate_inner(const TransferFunction& inner) {
  for (double c : inner.num.ascending()) require_finite(c, "inner loop coefficient");
  for (double c : inner.den.ascending()) require_finite(c, "inner loop coefficient");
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
    throw std::invalid_argument(msg.str());
  }

  std::vector<double> den_desc{1.0};
  den_desc.insert(den_desc.end(), spec.q_denominator.begin(), spec.q_denominator.end());
  const Polynomial denQ = Polynomial::from_descending(den_desc);
  if (!denQ.is_hurwitz())
    throw std::invalid_argument("denominator of Q " + denQ.to_string() + " is not Hurwitz");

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
      throw std::invalid_argument("condition '" + conditions[static_cast<size_t>(r)].text +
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
  const Eigen::VectorXd sv = svd.singularValues();
  if (!(sv(n - 1) > kMinReciprocalCondition * sv(0)))
    throw std::invalid_argument("objective '" + spec.objective.to_string() +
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
      throw std::invalid_argument("design for objective '" + spec.objective.to_string() +
                                  "' is numerically ill-posed (residual of '" + r.condition +
                                  "' is " + std::to_string(r.residual) + ")");
  return design;
}

// Continuous state space (A, B, C) with no feedthrough, for impulse responses.
struct StateSpace {
  Eigen::MatrixXd A;
  Eigen::VectorXd B;
  Eigen::RowVectorXd C;
  double D = 0;
};

// controllable canonical form of a proper rational function
StateSpace realise(const TransferFunction& g) {
  const TransferFunction tf = g.normalized();
  const int n = tf.den.degree();
  StateSpace ss;
  ss.D = tf.num.coefficient(n);
  ss.A = Eigen::MatrixXd::Zero(n, n);
  ss.B = Eigen::VectorXd::Zero(n);
  ss.C = Eigen::RowVectorXd::Zero(n);
  if (n == 0) return ss;
  for (int i = 0; i + 1 < n; ++i) ss.A(i, i + 1) = 1.0;
  for (int i = 0; i < n; ++i) {
    ss.A(n - 1, i) = -tf.den.coefficient(i);
    // strictly proper part: num - D den
    ss.C(i) = tf.num.coefficient(i) - ss.D * tf.den.coefficient(i);
  }
  ss.B(n - 1) = 1.0;
  return ss;
}

// series connection: first, then second
StateSpace series(const StateSpace& first, const StateSpace& second) {
  const auto n1 = first.A.rows();
  const auto n2 = second.A.rows();
  StateSpace ss;
  ss.A = Eigen::MatrixXd::Zero(n1 + n2, n1 + n2);
  ss.A.topLeftCorner(n1, n1) = first.A;
  ss.A.bottomRightCorner(n2, n2) = second.A;
  ss.A.bottomLeftCorner(n2, n1) = second.B * first.C;
  ss.B.resize(n1 + n2);
  ss.B << first.B, second.B * first.D;
  ss.C.resize(n1 + n2);
  ss.C << second.D * first.C, second.C;
  ss.D = second.D * first.D;
  return ss;
}

// impulse response of (product of blocks)/s^3 at t = k dt, k = 0..steps
std::vector<double> impulse_over_s3(const std::vector<TransferFunction>& blocks, double dt,
                                    int steps) {
  const TransferFunction integrators{Polynomial{1.0}, Polynomial::monomial(3)};
  StateSpace ss = realise(integrators);
  for (const auto& b : blocks) ss = series(ss, realise(b));
  const Eigen::MatrixXd phi = (ss.A * dt).exp();
  std::vector<double> h(static_cast<size_t>(steps) + 1);
  Eigen::VectorXd x = ss.B;
  for (int k = 0; k <= steps; ++k) {
    h[static_cast<size_t>(k)] = ss.C * x;
    x = phi * x;
  }
  return h;
}

}  // namespace

DesignObjective DesignObjective::parse(const std::string& text, std::optional<double> wd) {
  DesignObjective objective;
  bool sine = false;
  if (text.empty()) throw std::invalid_argument("empty objective");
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
      throw std::invalid_argument("unknown objective term '" + term +
                                  "' (expected step, ramp, constant_disturbance, "
                                  "ramp_disturbance or sine_disturbance)");
    }
    if (end == std::string::npos) break;
    start = end + 1;
  }
  if (sine) {
    if (!wd) throw std::invalid_argument("objective term 'sine_disturbance' needs wd");
    if (!std::isfinite(*wd) || *wd <= 0)
      throw std::invalid_argument("objective term 'sine_disturbance' needs wd > 0");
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

StepDisturbanceResponse step_disturbance_response(const LoopDesign& velocity,
                                                  const LoopDesign& position, double mass,
                                                  double horizon, double dt) {
  require_finite(mass, "mass");
  require_finite(horizon, "horizon");
  require_finite(dt, "dt");
  if (mass <= 0 || horizon <= 0 || dt <= 0)
    throw std::invalid_argument("mass, horizon and dt must be > 0");
  if (std::abs(velocity.delay - position.delay) > 1e-12)
    throw std::invalid_argument("velocity and position designs must share one delay");
  const double delay = velocity.delay;
  const TransferFunction& tv = velocity.T0;
  const TransferFunction& tp = position.T0;

  // Td a whole number of steps, so the delayed terms sample the same grid
  const int m = delay > 0 ? std::max(1, static_cast<int>(std::lround(delay / dt))) : 0;
  const double step = delay > 0 ? delay / m : dt;
  const int steps = static_cast<int>(std::ceil(horizon / step));

  // (1/M) [1/s^3 - (T0v + T0p T0v) e^{-Td s}/s^3 + T0p T0v^2 e^{-2 Td s}/s^3]: the t^2
  // growth of the terms cancels because each numerator factor is 1 at s = 0
  const std::vector<double> ha = impulse_over_s3({tv}, step, steps);
  const std::vector<double> hb = impulse_over_s3({tv, tp}, step, steps);
  const std::vector<double> hc = impulse_over_s3({tv, tv, tp}, step, steps);

  StepDisturbanceResponse out;
  out.dt = step;
  out.position.resize(static_cast<size_t>(steps) + 1);
  for (int k = 0; k <= steps; ++k) {
    const double t = k * step;
    double p = 0.5 * t * t;
    if (k >= m) p -= ha[static_cast<size_t>(k - m)] + hb[static_cast<size_t>(k - m)];
    if (k >= 2 * m) p += hc[static_cast<size_t>(k - 2 * m)];
    out.position[static_cast<size_t>(k)] = p / mass;
  }
  for (int k = 0; k <= steps; ++k) {
    const double p = out.position[static_cast<size_t>(k)];
    if (std::abs(p) > out.peak) {
      out.peak = std::abs(p);
      out.peak_time = k * step;
    }
    if (k > 0) {
      const double q = out.position[static_cast<size_t>(k - 1)];
      out.iae += 0.5 * step * (std::abs(p) + std::abs(q));
      out.ise += 0.5 * step * (p * p + q * q);
    }
  }
  out.final_value = out.position.back();

  // exact integral: the s^3 coefficient of (1 - T_v)(1 - T)/M
  const std::vector<double> e = delay_series(delay, 4);
  std::vector<double> one_minus_tv = series_product(tv.taylor(4), e);
  std::vector<double> one_minus_t = series_product((tp * tv).taylor(4), e);
  for (auto* v : {&one_minus_tv, &one_minus_t}) {
    for (double& c : *v) c = -c;
    (*v)[0] += 1.0;
  }
  const std::vector<double> product = series_product(one_minus_tv, one_minus_t);
  // p decays (and its integral exists) only if the product has a zero of order >= 3
  const bool decays = std::abs(product[0]) < kZeroCoefficient &&
                      std::abs(product[1]) < kZeroCoefficient &&
                      std::abs(product[2]) < kZeroCoefficient;
  out.integral = decays ? product[3] / mass : std::numeric_limits<double>::quiet_NaN();
  out.sensitivity_zero_order = 0;
  while (out.sensitivity_zero_order < 4 &&
         std::abs(one_minus_t[static_cast<size_t>(out.sensitivity_zero_order)]) < kZeroCoefficient)
    ++out.sensitivity_zero_order;
  return out;
}

PositionDesignComparison compare_position_designs(const LoopDesignSpec& velocity,
                                                  const LoopDesignSpec& position, double mass,
                                                  double horizon, double dt) {
  PositionDesignComparison out;
  out.velocity = design_loop(velocity);
  out.ideal = design_loop(position);
  out.true_plant = design_position_loop_true_plant(position, out.velocity.T0);
  out.ideal_response = step_disturbance_response(out.velocity, out.ideal, mass, horizon, dt);
  out.true_plant_response =
      step_disturbance_response(out.velocity, out.true_plant, mass, horizon, dt);
  return out;
}

}  // namespace sliderlab::control
