// A friction coefficient as given in a rig file: a constant, or a function of time t (s).
#pragma once

#include <functional>
#include <string>

namespace sliderlab::friction {

class Coefficient {
 public:
  Coefficient() = default;
  Coefficient(double constant);  // NOLINT(google-explicit-constructor): a number is a coefficient
  // Throws std::invalid_argument with a short reason when text is not a finite number.
  static Coefficient parse(const std::string& text);

  double operator()(double t) const { return function_ ? function_(t) : constant_; }
  bool is_constant() const { return !function_; }
  const std::string& text() const { return text_; }

 private:
  double constant_ = 0;
  std::function<double(double)> function_;
  std::string text_;
};

}  // namespace sliderlab::friction
