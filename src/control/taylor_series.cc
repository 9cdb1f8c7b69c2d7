#include "control/taylor_series.h"

#include <algorithm>

namespace sliderlab::control {

std::vector<double> delay_series(double delay, int terms) {
  std::vector<double> c(static_cast<size_t>(terms));
  double term = 1.0;
  for (int k = 0; k < terms; ++k) {
    c[static_cast<size_t>(k)] = term;
    term *= -delay / static_cast<double>(k + 1);
  }
  return c;
}

std::vector<double> series_product(const std::vector<double>& a, const std::vector<double>& b) {
  std::vector<double> c(std::min(a.size(), b.size()), 0.0);
  for (size_t k = 0; k < c.size(); ++k)
    for (size_t j = 0; j <= k; ++j) c[k] += a[j] * b[k - j];
  return c;
}

}  // namespace sliderlab::control
