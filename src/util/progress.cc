#include "util/progress.h"

#include <unistd.h>

#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <iostream>

namespace sliderlab::util {
namespace {

double steady_seconds() {
  using namespace std::chrono;
  return duration<double>(steady_clock::now().time_since_epoch()).count();
}

// "33 s", "12 min 5 s", "3 h 20 min"
std::string duration_text(double seconds) {
  const long s = std::lround(seconds);
  char text[48];
  if (s < 60)
    std::snprintf(text, sizeof text, "%ld s", s);
  else if (s < 3600)
    std::snprintf(text, sizeof text, "%ld min %ld s", s / 60, s % 60);
  else
    std::snprintf(text, sizeof text, "%ld h %ld min", s / 3600, s % 3600 / 60);
  return text;
}

}  // namespace

Progress::Progress(std::string what, std::size_t total, std::string unit, ProgressOptions options,
                   std::size_t already)
    : what_(std::move(what)),
      total_(total),
      unit_(std::move(unit)),
      options_(std::move(options)),
      terminal_(options_.terminal < 0 ? ::isatty(STDERR_FILENO) == 1 : options_.terminal == 1),
      already_(already),
      done_(already) {
  if (!options_.clock) options_.clock = steady_seconds;
  if (!options_.out) options_.out = &std::cerr;
  start_s_ = options_.clock();
}

Progress::~Progress() {
  finish();
}

void Progress::advance(std::size_t items, std::size_t diverged) {
  done_ += items;
  diverged_ += diverged;
  update();
}

void Progress::set_diverged(std::size_t diverged) {
  diverged_ = diverged;
}

void Progress::update() {
  if (options_.quiet || finished_) return;
  const double now = options_.clock();
  // whole lines wait a full period, so a log gets no line for a short run
  const double first =
      terminal_ ? options_.first_after_s : std::max(options_.first_after_s, options_.line_every_s);
  const double every = terminal_ ? options_.redraw_every_s : options_.line_every_s;
  if (now - start_s_ < first || (shown_ && now - last_shown_s_ < every)) return;
  last_shown_s_ = now;
  show(false);
}

void Progress::finish() {
  if (finished_) return;
  finished_ = true;
  if (shown_ && !options_.quiet) show(true);
}

std::string Progress::line() const {
  const double elapsed = options_.clock() - start_s_;
  const std::size_t fresh = done_ - already_;
  const double rate = elapsed > 0 ? double(fresh) / elapsed : 0;
  char text[200];
  int n = std::snprintf(text, sizeof text, "%s: %zu/%zu %s", what_.c_str(), done_, total_,
                        unit_.c_str());
  const auto add = [&](const char* format, auto... values) {
    if (n >= 0 && static_cast<std::size_t>(n) < sizeof text)
      n += std::snprintf(text + n, sizeof text - static_cast<std::size_t>(n), format, values...);
  };
  if (total_ > 0) add(" (%.1f %%)", 100.0 * double(done_) / double(total_));
  if (rate > 0) {
    add(rate >= 10 ? ", %.0f/s" : ", %.2g/s", rate);
    if (done_ < total_) add(", ETA %s", duration_text(double(total_ - done_) / rate).c_str());
  }
  if (done_ >= total_ && finished_) add(", %s", duration_text(elapsed).c_str());
  if (diverged_ > 0) add(", %zu diverged", diverged_);
  return text;
}

void Progress::show(bool final) {
  std::ostream& out = *options_.out;
  if (terminal_)
    out << "\r" << line() << "\x1b[K" << (final ? "\n" : "") << std::flush;
  else
    out << line() << "\n" << std::flush;
  shown_ = true;
}

}  // namespace sliderlab::util
