// Transport delay of N ticks with the sum of the samples it holds.
//
//   x_k -> [z^{-N}] -> x_{k-N},   sum() = x_{k-N} + ... + x_{k-1}
//
// For a signal held over each tick, dt * sum() is exactly the integral over the last
// N dt, i.e. (1 - e^{-N dt s})/s applied to x. Starts filled with zeros.
#pragma once

#include <vector>

namespace sliderlab::control {

class DelayLine {
 public:
  explicit DelayLine(int ticks = 0);

  // pushes x_k, returns x_{k-N} (x_k itself when N = 0)
  double push(double x);
  // x_{k-N} that the next push() returns, i.e. the oldest sample held
  double oldest() const { return ticks_ ? buffer_[head_] : 0.0; }
  // sum of the N samples held (the N previous pushes)
  double sum() const { return sum_; }
  int ticks() const { return ticks_; }
  // replaces the newest sample held (the last push) by x
  void replace_newest(double x);
  void reset();

 private:
  const int ticks_;
  std::vector<double> buffer_;  // ticks_ samples, the oldest at head_
  int head_ = 0;
  double sum_ = 0;
  int since_resum_ = 0;
};

}  // namespace sliderlab::control
