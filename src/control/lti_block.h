// A rational transfer function realised as a discrete-time state-space block.
//
//   u -> [num(s)/den(s)] -> y
//
// Discretised exactly for an input held over each tick (zero-order hold) through the
// matrix exponential of [[A, B], [0, 0]] dt, so the DC gain and the poles (z = e^{p dt})
// are exact. y_k = C x_k + D u_k; x_{k+1} = Ad x_k + Bd u_k.
#pragma once

#include <Eigen/Dense>

#include "control/transfer_function.h"

namespace sliderlab::control {

class LtiBlock {
 public:
  // Throws std::invalid_argument for an improper or zero-denominator function or dt <= 0.
  LtiBlock(const TransferFunction& tf, double dt);

  // output for input u at this tick, without advancing the state
  double output(double u) const { return (n_ ? c_.dot(x_) : 0.0) + d_ * u; }
  // advances the state by one tick with u held
  void advance(double u) {
    if (n_) x_ = ad_ * x_ + bd_ * u;
  }
  double step(double u) {
    const double y = output(u);
    advance(u);
    return y;
  }
  void reset() { x_.setZero(); }
  bool strictly_proper() const { return d_ == 0.0; }
  int order() const { return n_; }

 private:
  int n_ = 0;
  Eigen::MatrixXd ad_;
  Eigen::VectorXd bd_;
  Eigen::VectorXd c_;
  double d_ = 0;
  Eigen::VectorXd x_;
};

}  // namespace sliderlab::control
