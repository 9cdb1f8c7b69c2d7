#include "control/lti_block.h"

#include <stdexcept>
#include <unsupported/Eigen/MatrixFunctions>

namespace sliderlab::control {

LtiBlock::LtiBlock(const TransferFunction& tf, double dt) {
  if (!(dt > 0)) throw std::invalid_argument("LtiBlock: dt must be > 0");
  if (tf.den.is_zero()) throw std::invalid_argument("LtiBlock: zero denominator");
  if (!tf.is_proper()) throw std::invalid_argument("LtiBlock: improper " + tf.to_string());
  const TransferFunction monic = tf.normalized();
  n_ = monic.den.degree();
  d_ = monic.num.coefficient(n_);
  // strictly proper remainder num - D den, realised in controllable canonical form
  const Polynomial remainder = monic.num - monic.den * d_;
  if (n_ == 0) return;
  Eigen::MatrixXd a = Eigen::MatrixXd::Zero(n_, n_);
  for (int i = 0; i + 1 < n_; ++i) a(i, i + 1) = 1.0;
  for (int j = 0; j < n_; ++j) a(n_ - 1, j) = -monic.den.coefficient(j);
  c_ = Eigen::VectorXd(n_);
  for (int j = 0; j < n_; ++j) c_(j) = remainder.coefficient(j);
  // ZOH: exp([[A, B], [0, 0]] dt) = [[Ad, Bd], [0, 1]]
  Eigen::MatrixXd augmented = Eigen::MatrixXd::Zero(n_ + 1, n_ + 1);
  augmented.topLeftCorner(n_, n_) = a * dt;
  augmented(n_ - 1, n_) = dt;
  const Eigen::MatrixXd phi = augmented.exp();
  ad_ = phi.topLeftCorner(n_, n_);
  bd_ = phi.topRightCorner(n_, 1);
  x_ = Eigen::VectorXd::Zero(n_);
}

}  // namespace sliderlab::control
