// A proper rational transfer function as a continuous-time state-space model.
//
//   u -> [x' = A x + B u,  y = C x + D u] -> y,   C (sI - A)^{-1} B + D = num(s)/den(s)
//
// Controllable canonical form of the monic denominator s^n + a_{n-1} s^{n-1} + ... + a_0:
// ones on A's superdiagonal, -a_0 ... -a_{n-1} on its last row, B = e_n, D the numerator's
// s^n coefficient and C the strictly proper remainder num - D den, lowest power first.
// Realised once, here, so the controller blocks (lti_block.h discretises this model by
// zero-order hold) and the exact disturbance responses (disturbance_response.h) run the
// same state space.
#pragma once

#include <Eigen/Dense>

#include "control/transfer_function.h"

namespace sliderlab::control {

struct StateSpace {
  Eigen::MatrixXd A;     // n x n
  Eigen::VectorXd B;     // n
  Eigen::RowVectorXd C;  // n
  double D = 0;          // feedthrough
  int order() const { return static_cast<int>(A.rows()); }
};

// Throws std::invalid_argument for a zero denominator or an improper function.
StateSpace realise(const TransferFunction& g);

// u -> [first] -> [second] -> y, first's states first
StateSpace series(const StateSpace& first, const StateSpace& second);

}  // namespace sliderlab::control
