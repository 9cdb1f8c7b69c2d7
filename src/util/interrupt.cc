#include "util/interrupt.h"

#include <csignal>
#include <cstring>
#include <string>

namespace sliderlab::util {

namespace detail {
// sig_atomic_t is int on every platform we build for; volatile int keeps the header light.
volatile int pending_interrupt = 0;
}  // namespace detail

namespace {

void on_stop_signal(int signal_number) {
  if (detail::pending_interrupt != 0) {
    // second signal: the default action, now
    std::signal(signal_number, SIG_DFL);
    std::raise(signal_number);
    return;
  }
  detail::pending_interrupt = signal_number;
}

std::string describe(int signal_number) {
  return signal_number == SIGINT    ? "interrupted (SIGINT)"
         : signal_number == SIGTERM ? "terminated (SIGTERM)"
                                    : "stopped by signal " + std::to_string(signal_number);
}

}  // namespace

Interrupted::Interrupted(int signal_number)
    : std::runtime_error(describe(signal_number)), signal_number_(signal_number) {}

void install_interrupt_handlers() {
  struct sigaction action {};
  std::memset(&action, 0, sizeof action);
  action.sa_handler = on_stop_signal;
  sigemptyset(&action.sa_mask);
  action.sa_flags = SA_RESTART;  // I/O goes on; the loops poll the flag
  sigaction(SIGINT, &action, nullptr);
  sigaction(SIGTERM, &action, nullptr);
}

int interrupt_signal() noexcept {
  return detail::pending_interrupt;
}

void clear_interrupt() noexcept {
  detail::pending_interrupt = 0;
}

namespace detail {
void throw_interrupted() {
  throw Interrupted(pending_interrupt);
}
}  // namespace detail

}  // namespace sliderlab::util
