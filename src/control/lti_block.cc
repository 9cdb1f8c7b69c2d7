#include "control/lti_block.h"

#include <stdexcept>
#include <unsupported/Eigen/MatrixFunctions>

#include "control/state_space.h"

namespace sliderlab::control {

LtiBlock::Discrete LtiBlock::discretise(const TransferFunction& tf, double dt) {
  if (!(dt > 0)) throw std::invalid_argument("LtiBlock: dt must be > 0");
  const StateSpace ss = realise(tf);
  const int n = ss.order();
  Discrete out;
  out.d = ss.D;
  if (n == 0) return out;
  out.c = ss.C.transpose();
  // ZOH: exp([[A, B], [0, 0]] dt) = [[Ad, Bd], [0, 1]]
  Eigen::MatrixXd augmented = Eigen::MatrixXd::Zero(n + 1, n + 1);
  augmented.topLeftCorner(n, n) = ss.A * dt;
  augmented.topRightCorner(n, 1) = ss.B * dt;
  const Eigen::MatrixXd phi = augmented.exp();
  out.ad = phi.topLeftCorner(n, n);
  out.bd = phi.topRightCorner(n, 1);
  return out;
}

LtiBlock::LtiBlock(const TransferFunction& tf, double dt)
    : model_(discretise(tf, dt)), x_(Eigen::VectorXd::Zero(model_.c.size())) {}

}  // namespace sliderlab::control
