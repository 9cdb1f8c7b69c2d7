// What the sweep blocks throw for input a user can fix (a malformed grid, a shard that
// does not fit, a manifest that does not match): the command turns it into one line and
// exit 2. Anything else they throw is a failure (exit 1).
#pragma once

#include <stdexcept>

namespace sliderlab::sweep {

class SweepInputError : public std::runtime_error {
 public:
  using std::runtime_error::runtime_error;
};

}  // namespace sliderlab::sweep
