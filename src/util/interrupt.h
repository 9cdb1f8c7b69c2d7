// SIGINT and SIGTERM as a request to stop, not a kill:
//
//   signal -> [handler sets a flag] -> the next poll (a tick, a frame, a sweep point)
//     -> throw Interrupted -> destructors remove temporaries and reap children
//     -> the guarded entry exits 128 + signal (130 for SIGINT, 143 for SIGTERM)
//
// A second signal while the first is being honoured ends the process at once, the way
// the default action would, so a stuck clean-up can always be cut short.
#pragma once

#include <stdexcept>

namespace sliderlab::util {

// Installs the handlers (idempotent). Until then, polls never throw.
void install_interrupt_handlers();

// The signal that asked to stop (SIGINT or SIGTERM), or 0.
int interrupt_signal() noexcept;

// What a poll throws once a stop was asked for.
class Interrupted : public std::runtime_error {
 public:
  explicit Interrupted(int signal_number);
  int signal_number() const noexcept { return signal_number_; }

 private:
  int signal_number_;
};

// Throws Interrupted when a stop was asked for; cheap enough to call every tick.
inline void throw_if_interrupted();

// For tests: forget a caught stop request.
void clear_interrupt() noexcept;

namespace detail {
[[noreturn]] void throw_interrupted();
extern volatile int pending_interrupt;
}  // namespace detail

inline void throw_if_interrupted() {
  if (detail::pending_interrupt != 0) detail::throw_interrupted();
}

}  // namespace sliderlab::util
