// What a long call of the application layer tells its caller while it works: warnings, and
// the progress of its runs. The layer prints nothing itself; the command line shows these
// on stderr, another front end (Python) may log or ignore them. Every member does nothing
// by default, and a null listener is never passed: use the default-constructed one.
#pragma once

#include <cstddef>
#include <string>

namespace sliderlab::app {

struct Run;

class Listener {
 public:
  virtual ~Listener() = default;
  // one line: a key no run reads, a sweep's note on how to resume
  virtual void warning(const std::string& /*line*/) {}
  // task "sweep", unit "points"; done: items finished before this call (a resume)
  virtual void started(const std::string& /*task*/, std::size_t /*total*/,
                       const std::string& /*unit*/, std::size_t /*done*/ = 0) {}
  virtual void advanced(std::size_t /*items*/, std::size_t /*diverged*/) {}
  // called now and then while slow items run, so a progress line's clock can move
  virtual void waiting() {}
  virtual void finished() {}
  // a run of compare, with its folder written (a command prints its summary here)
  virtual void run_written(const Run& /*run*/) {}
};

// The listener of a caller that wants none of it.
inline Listener& silent() {
  static Listener none;  // stateless: one instance serves every thread
  return none;
}

}  // namespace sliderlab::app
