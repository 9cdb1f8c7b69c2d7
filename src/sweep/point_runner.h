// The points of a sweep on a pool of threads, delivered in order on the calling thread:
//
//   rows first..rows-1 → workers take the next row (at most `window` ahead of the last
//     one delivered, so finished rows waiting for a slow one stay few) → evaluate(row)
//     → ReorderBuffer → deliver(row, outcome) in row order, on the caller's thread
//
// Each point is computed by itself from its index, so the outcomes (and the file written
// from them) are the same whatever the number of threads. An exception in a point stops
// the workers taking new rows; the rows before it are still delivered, then it is
// rethrown. A stop request (util/interrupt.h) stops the pool the same way: the rows
// finished before it are delivered, then util::Interrupted is thrown.
#pragma once

#include <cstddef>
#include <functional>
#include <string>

namespace sliderlab::sweep {

struct PointOutcome {
  std::string row;  // the CSV line
  bool diverged = false;
};

struct PoolOptions {
  std::size_t jobs = 1;                  // worker threads (>= 1)
  std::size_t window = 0;                // rows a worker may run ahead; 0: 16 per job, >= 64
  double heartbeat_s = 0.2;              // heartbeat() at least this often, s
  std::function<void()> heartbeat = {};  // e.g. a progress line's redraw
};

// evaluate runs on the workers (it must touch no shared state without a lock); deliver
// and heartbeat run on the caller's thread.
void run_rows(std::size_t first, std::size_t rows, const PoolOptions& options,
              const std::function<PointOutcome(std::size_t row)>& evaluate,
              const std::function<void(std::size_t row, PointOutcome&&)>& deliver);

}  // namespace sliderlab::sweep
