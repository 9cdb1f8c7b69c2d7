#include "sweep/point_runner.h"

#include <algorithm>
#include <chrono>
#include <condition_variable>
#include <exception>
#include <mutex>
#include <thread>
#include <vector>

#include "sweep/row_writer.h"
#include "util/interrupt.h"

namespace sliderlab::sweep {
namespace {

// what the workers and the caller share, under one lock
struct Shared {
  std::mutex mutex;
  std::condition_variable finished;  // a worker finished a row (or failed)
  std::condition_variable advanced;  // the caller delivered rows (or asked to stop)
  std::size_t next_row = 0;          // the next row a worker takes
  std::size_t end_row = 0;           // one past the last row to take
  std::size_t delivered = 0;         // rows before this one are delivered
  bool stop = false;
  ReorderBuffer<PointOutcome> done;
  std::size_t failed_row = SIZE_MAX;  // the first row that threw
  std::exception_ptr failure;
  explicit Shared(std::size_t first) : done(first) {}
};

void work(Shared& s, std::size_t window, const std::function<PointOutcome(std::size_t)>& evaluate) {
  std::unique_lock lock(s.mutex);
  while (true) {
    s.advanced.wait(lock, [&] {
      return s.stop || s.next_row >= s.end_row || s.next_row < s.delivered + window;
    });
    if (s.stop || s.next_row >= s.end_row) return;
    const std::size_t row = s.next_row++;
    lock.unlock();
    PointOutcome outcome;
    std::exception_ptr failure;
    try {
      outcome = evaluate(row);
    } catch (...) {
      failure = std::current_exception();
    }
    lock.lock();
    if (failure) {
      if (row < s.failed_row) {
        s.failed_row = row;
        s.failure = failure;
      }
      s.end_row = std::min(s.end_row, row);  // no row after it is started
    } else {
      s.done.add(row, std::move(outcome));
    }
    s.finished.notify_all();
  }
}

// joins the workers however the caller leaves
struct Pool {
  Shared& shared;
  std::vector<std::thread> threads;
  explicit Pool(Shared& s) : shared(s) {}
  Pool(const Pool&) = delete;
  Pool& operator=(const Pool&) = delete;
  ~Pool() {
    {
      std::lock_guard lock(shared.mutex);
      shared.stop = true;
    }
    shared.advanced.notify_all();
    for (std::thread& t : threads) t.join();
  }
};

}  // namespace

void run_rows(std::size_t first, std::size_t rows, const PoolOptions& options,
              const std::function<PointOutcome(std::size_t)>& evaluate,
              const std::function<void(std::size_t, PointOutcome&&)>& deliver) {
  if (first >= rows) return;
  const std::size_t jobs = std::clamp<std::size_t>(options.jobs, 1, rows - first);
  const std::size_t window =
      options.window ? options.window : std::max<std::size_t>(64, 16 * options.jobs);
  Shared s(first);
  s.next_row = first;
  s.end_row = rows;
  s.delivered = first;
  std::vector<PointOutcome> ready;
  {
    Pool pool{s};
    for (std::size_t j = 0; j < jobs; ++j)
      pool.threads.emplace_back(work, std::ref(s), window, std::cref(evaluate));
    const auto beat = std::chrono::duration<double>(options.heartbeat_s);
    std::unique_lock lock(s.mutex);
    // until every row up to the end (or the first failure) is delivered, or a stop request
    const auto stop_asked = [] { return util::interrupt_signal() != 0; };
    while (s.delivered < std::min(s.end_row, s.failed_row) && !stop_asked()) {
      s.finished.wait_for(lock, beat, [&] {
        return s.done.ready() || s.delivered >= std::min(s.end_row, s.failed_row) || stop_asked();
      });
      while (std::optional<PointOutcome> outcome = s.done.pop())
        ready.push_back(std::move(*outcome));
      lock.unlock();
      // delivered counts only rows handed on, so the window bounds what waits in memory
      for (std::size_t i = 0; i < ready.size(); ++i) deliver(s.delivered + i, std::move(ready[i]));
      if (options.heartbeat) options.heartbeat();
      lock.lock();
      s.delivered += ready.size();
      ready.clear();
      s.advanced.notify_all();
    }
  }
  // the workers are joined: deliver the rows finished in order before the stop
  while (std::optional<PointOutcome> outcome = s.done.pop()) {
    if (s.delivered >= s.failed_row) break;
    deliver(s.delivered++, std::move(*outcome));
  }
  util::throw_if_interrupted();
  if (s.failure) std::rethrow_exception(s.failure);
}

}  // namespace sliderlab::sweep
