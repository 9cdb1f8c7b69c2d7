// A rational transfer function realised as a discrete-time state-space block.
//
//   u -> [num(s)/den(s)] -> y
//
// The continuous realisation (A, B, C, D) is state_space.h's controllable canonical form,
// discretised exactly for an input held over each tick (zero-order hold) through the
// matrix exponential of [[A, B], [0, 0]] dt, so the DC gain and the poles (z = e^{p dt})
// are exact. y_k = C x_k + D u_k; x_{k+1} = Ad x_k + Bd u_k. The matrices are fixed at
// construction; x is the only state.
#pragma once

#include <Eigen/Dense>

#include "control/transfer_function.h"

namespace sliderlab::control {

class LtiBlock {
 public:
  // Throws std::invalid_argument for an improper or zero-denominator function or dt <= 0.
  LtiBlock(const TransferFunction& tf, double dt);

  // output for input u at this tick, without advancing the state
  double output(double u) const { return (order() ? model_.c.dot(x_) : 0.0) + model_.d * u; }
  // advances the state by one tick with u held
  void advance(double u) {
    if (order()) x_ = model_.ad * x_ + model_.bd * u;
  }
  double step(double u) {
    const double y = output(u);
    advance(u);
    return y;
  }
  void reset() { x_.setZero(); }
  // the last advance() as if its input had been du larger (anti-windup's re-basing)
  void correct_last_advance(double du) {
    if (order()) x_ += model_.bd * du;
  }
  double feedthrough() const { return model_.d; }  // D: y's direct share of u
  bool strictly_proper() const { return model_.d == 0.0; }
  int order() const { return static_cast<int>(model_.c.size()); }

  // the zero-order-hold image of the realisation (difference_equation.h prints it)
  struct Discrete {
    Eigen::MatrixXd ad;
    Eigen::VectorXd bd;
    Eigen::VectorXd c;
    double d = 0;
  };
  static Discrete discretise(const TransferFunction& tf, double dt);

 private:
  const Discrete model_;
  Eigen::VectorXd x_;
};

}  // namespace sliderlab::control
