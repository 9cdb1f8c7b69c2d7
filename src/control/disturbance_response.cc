#include "control/disturbance_response.h"

#include <Eigen/Dense>
#include <algorithm>
#include <cmath>
#include <limits>
#include <stdexcept>
#include <string>
#include <unsupported/Eigen/MatrixFunctions>
#include <utility>

#include "control/state_space.h"
#include "control/taylor_series.h"
#include "util/field_error.h"

namespace sliderlab::control {

namespace {

// Taylor coefficient treated as zero when counting the order of a zero at s = 0
constexpr double kZeroCoefficient = 1e-9;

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

StepDisturbanceResponse step_disturbance_response(const LoopDesign& velocity,
                                                  const LoopDesign& position, double mass,
                                                  double horizon, double dt) {
  const std::pair<double, const char*> given[] = {{mass, "mass"}, {horizon, "horizon"}, {dt, "dt"}};
  for (const auto& [value, field] : given)
    if (!std::isfinite(value))
      throw util::FieldError(field, std::string(field) + " must be finite");
  for (const auto& [value, field] : given)
    if (value <= 0) throw util::FieldError(field, "mass, horizon and dt must be > 0");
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
