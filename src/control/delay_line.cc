#include "control/delay_line.h"

#include <numeric>
#include <stdexcept>

namespace sliderlab::control {

DelayLine::DelayLine(int ticks) : ticks_(ticks), buffer_(static_cast<size_t>(ticks), 0.0) {
  if (ticks < 0) throw std::invalid_argument("DelayLine: negative length");
}

double DelayLine::push(double x) {
  if (ticks_ == 0) return x;
  const double out = buffer_[static_cast<size_t>(head_)];
  buffer_[static_cast<size_t>(head_)] = x;
  head_ = head_ + 1 == ticks_ ? 0 : head_ + 1;
  sum_ += x - out;
  // a running sum drifts by rounding; re-add the window once per period
  if (++since_resum_ == ticks_) {
    since_resum_ = 0;
    sum_ = std::accumulate(buffer_.begin(), buffer_.end(), 0.0);
  }
  return out;
}

void DelayLine::replace_newest(double x) {
  if (ticks_ == 0) return;
  double& newest = buffer_[static_cast<size_t>(head_ == 0 ? ticks_ - 1 : head_ - 1)];
  sum_ += x - newest;
  newest = x;
}

void DelayLine::reset() {
  std::fill(buffer_.begin(), buffer_.end(), 0.0);
  head_ = 0;
  sum_ = 0;
  since_resum_ = 0;
}

}  // namespace sliderlab::control
