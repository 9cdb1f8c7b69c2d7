#include "control/transfer_function.h"

#include <algorithm>
#include <stdexcept>

namespace sliderlab::control {

TransferFunction TransferFunction::from_descending(const std::vector<double>& num,
                                                   const std::vector<double>& den) {
  return {Polynomial::from_descending(num), Polynomial::from_descending(den)};
}

TransferFunction TransferFunction::normalized() const {
  const double lead = den.coefficient(den.degree());
  return {num * (1.0 / lead), den * (1.0 / lead)};
}

std::vector<double> TransferFunction::taylor(int terms) const {
  const double b0 = den.coefficient(0);
  if (b0 == 0.0) throw std::domain_error("TransferFunction::taylor: pole at s = 0");
  // num = den * c, solved term by term
  std::vector<double> c(static_cast<size_t>(std::max(terms, 0)), 0.0);
  for (int k = 0; k < terms; ++k) {
    double a = num.coefficient(k);
    for (int j = 1; j <= k; ++j) a -= den.coefficient(j) * c[static_cast<size_t>(k - j)];
    c[static_cast<size_t>(k)] = a / b0;
  }
  return c;
}

std::string TransferFunction::to_string(int precision) const {
  return "(" + num.to_string(precision) + ") / (" + den.to_string(precision) + ")";
}

}  // namespace sliderlab::control
