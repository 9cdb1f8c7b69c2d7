#include "control/transfer_function.h"

namespace sliderlab::control {

TransferFunction TransferFunction::from_descending(const std::vector<double>& num,
                                                   const std::vector<double>& den) {
  return {Polynomial::from_descending(num), Polynomial::from_descending(den)};
}

TransferFunction TransferFunction::normalized() const {
  const double lead = den.coefficient(den.degree());
  return {num * (1.0 / lead), den * (1.0 / lead)};
}

std::string TransferFunction::to_string(int precision) const {
  return "(" + num.to_string(precision) + ") / (" + den.to_string(precision) + ")";
}

}  // namespace sliderlab::control
