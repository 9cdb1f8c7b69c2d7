#include "control/state_space.h"

#include <stdexcept>

namespace sliderlab::control {

StateSpace realise(const TransferFunction& g) {
  if (g.den.is_zero()) throw std::invalid_argument("realisation: zero denominator");
  if (!g.is_proper()) throw std::invalid_argument("realisation: improper " + g.to_string());
  const TransferFunction tf = g.normalized();
  const int n = tf.den.degree();
  StateSpace ss;
  ss.D = tf.num.coefficient(n);
  ss.A = Eigen::MatrixXd::Zero(n, n);
  ss.B = Eigen::VectorXd::Zero(n);
  ss.C = Eigen::RowVectorXd::Zero(n);
  if (n == 0) return ss;
  // strictly proper part num - D den
  const Polynomial remainder = tf.num - tf.den * ss.D;
  for (int i = 0; i + 1 < n; ++i) ss.A(i, i + 1) = 1.0;
  for (int i = 0; i < n; ++i) {
    ss.A(n - 1, i) = -tf.den.coefficient(i);
    ss.C(i) = remainder.coefficient(i);
  }
  ss.B(n - 1) = 1.0;
  return ss;
}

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

}  // namespace sliderlab::control
