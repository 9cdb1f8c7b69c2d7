// How far a long loop has got, on stderr, for a person watching it:
//
//   advance() per item (a sweep point, a compare case, a video frame) → [due?] →
//     on a terminal: one live line redrawn in place ("\r...", at most 10 times a second)
//     otherwise (a log, a Slurm output file): one whole line every few seconds
//   "sweep: 120/1600 points (7.5 %), 45.2/s, ETA 33 s, 2 diverged"
//
// Nothing shows for a loop that ends within the first second, nor with quiet. The rate
// counts the items done since the start (a resumed sweep's earlier rows do not speed it
// up). Calls come from one thread; advance() only reads a clock unless a line is due.
#pragma once

#include <cstddef>
#include <functional>
#include <iosfwd>
#include <string>

namespace sliderlab::util {

struct ProgressOptions {
  bool quiet = false;
  int terminal = -1;                   // 1: a live line, 0: whole lines, -1: ask isatty(stderr)
  double first_after_s = 1.0;          // nothing shows before this, s
  double line_every_s = 5.0;           // whole lines this far apart, s
  double redraw_every_s = 0.1;         // the live line at most this often, s
  std::ostream* out = nullptr;         // null: std::cerr
  std::function<double()> clock = {};  // seconds; empty: a steady clock
};

class Progress {
 public:
  // what: "sweep"; unit: "points"; already: items done before this process started
  Progress(std::string what, std::size_t total, std::string unit, ProgressOptions options = {},
           std::size_t already = 0);
  ~Progress();  // finish()
  Progress(const Progress&) = delete;
  Progress& operator=(const Progress&) = delete;

  void advance(std::size_t items = 1, std::size_t diverged = 0);
  void set_diverged(std::size_t diverged);
  // redraws when a line is due: for a loop waiting on slow items
  void update();
  // The final line, once, when any line showed (the live line is ended by a newline).
  void finish();

  // the current line, without '\r' or '\n'
  std::string line() const;

 private:
  void show(bool final);

  std::string what_;
  std::size_t total_;
  std::string unit_;
  ProgressOptions options_;
  bool terminal_;
  double start_s_;
  double last_shown_s_ = -1;
  std::size_t already_;
  std::size_t done_;
  std::size_t diverged_ = 0;
  bool shown_ = false;
  bool finished_ = false;
};

}  // namespace sliderlab::util
