#include "control/difference_equation.h"

#include <cmath>
#include <sstream>
#include <utility>

#include "control/lti_block.h"

namespace sliderlab::control {

DifferenceEquation difference_equation(const TransferFunction& tf, double sample_time) {
  const LtiBlock::Discrete zoh = LtiBlock::discretise(tf, sample_time);
  const int n = static_cast<int>(zoh.c.size());
  DifferenceEquation out;
  out.a.assign(static_cast<size_t>(n) + 1, 0.0);
  out.b.assign(static_cast<size_t>(n) + 1, 0.0);
  out.a[0] = 1.0;
  out.b[0] = zoh.d;
  // Faddeev-LeVerrier: adj(zI - A) = sum_k M_k z^(n-k), det = z^n + c_1 z^(n-1) + ... + c_n
  Eigen::MatrixXd m = Eigen::MatrixXd::Identity(n, n);
  for (int k = 1; k <= n; ++k) {
    const auto index = static_cast<size_t>(k);
    out.b[index] += zoh.c.dot(m * zoh.bd);  // C M_k B, the z^(n-k) term of C adj B
    const Eigen::MatrixXd am = zoh.ad * m;
    out.a[index] = -am.trace() / k;
    m = am + out.a[index] * Eigen::MatrixXd::Identity(n, n);
  }
  // + D det(zI - A)
  for (int k = 1; k <= n; ++k)
    out.b[static_cast<size_t>(k)] += zoh.d * out.a[static_cast<size_t>(k)];
  return out;
}

std::string DifferenceEquation::to_string(const std::string& y, const std::string& u) const {
  std::vector<std::pair<double, std::string>> terms;
  const auto lagged = [](const std::string& name, size_t lag) {
    return name + "[k" + (lag ? "-" + std::to_string(lag) : "") + "]";
  };
  for (size_t i = 0; i < b.size(); ++i)
    if (b[i] != 0.0) terms.emplace_back(b[i], lagged(u, i));
  for (size_t i = 1; i < a.size(); ++i)
    if (a[i] != 0.0) terms.emplace_back(-a[i], lagged(y, i));
  std::ostringstream out;
  out.precision(12);
  out << y << "[k] =";
  if (terms.empty()) out << " 0";
  for (size_t i = 0; i < terms.size(); ++i) {
    const double c = terms[i].first;
    out << (i == 0 ? (c < 0 ? " -" : " ") : (c < 0 ? " - " : " + "));
    out << std::abs(c) << " " << terms[i].second;
  }
  return out.str();
}

}  // namespace sliderlab::control
