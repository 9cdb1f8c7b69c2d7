// The pool: rows delivered in order on the caller's thread whatever the threads and
// however long each row takes; a failing row or a stop request ends it after the rows
// before it.
#include "sweep/point_runner.h"

#include <gtest/gtest.h>

#include <atomic>
#include <chrono>
#include <csignal>
#include <mutex>
#include <stdexcept>
#include <thread>

#include "util/interrupt.h"

namespace sliderlab::sweep {
namespace {

// a row's outcome that depends on the row alone, and a delay that mixes the finishing order
PointOutcome slow_square(size_t row) {
  std::this_thread::sleep_for(std::chrono::microseconds((row * 7919) % 5 * 300));
  return {std::to_string(row * row) + "\n", row % 5 == 0};
}

std::vector<std::string> delivered_rows(size_t first, size_t rows, size_t jobs,
                                        std::vector<size_t>* sequence = nullptr) {
  std::vector<std::string> out;
  const std::thread::id caller = std::this_thread::get_id();
  run_rows(first, rows, {.jobs = jobs}, slow_square, [&](size_t row, PointOutcome&& outcome) {
    EXPECT_EQ(std::this_thread::get_id(), caller);
    if (sequence) sequence->push_back(row);
    out.push_back(outcome.row);
  });
  return out;
}

TEST(PointRunner, RowsArriveInOrderAndTheSameForAnyNumberOfThreads) {
  std::vector<size_t> sequence;
  const std::vector<std::string> one = delivered_rows(3, 60, 1);
  const std::vector<std::string> four = delivered_rows(3, 60, 4, &sequence);
  ASSERT_EQ(one.size(), 57u);
  EXPECT_EQ(one, four);
  for (size_t i = 0; i < sequence.size(); ++i) EXPECT_EQ(sequence[i], 3 + i);
  EXPECT_EQ(four.front(), "9\n");
}

TEST(PointRunner, WorkersStayWithinTheWindowOfTheLastDeliveredRow) {
  std::atomic<size_t> delivered{0};
  std::atomic<size_t> worst{0};
  const auto evaluate = [&](size_t row) {
    // row 0 is slow: the others must not run far ahead of it
    if (row == 0) std::this_thread::sleep_for(std::chrono::milliseconds(50));
    const size_t ahead = row - delivered.load();
    for (size_t w = worst.load(); ahead > w && !worst.compare_exchange_weak(w, ahead);) {
    }
    return PointOutcome{"", false};
  };
  run_rows(0, 200, {.jobs = 3, .window = 8}, evaluate,
           [&](size_t, PointOutcome&&) { ++delivered; });
  EXPECT_EQ(delivered.load(), 200u);
  EXPECT_LE(worst.load(), 8u);
}

TEST(PointRunner, AFailingRowStopsThePoolAfterTheRowsBeforeIt) {
  std::vector<size_t> seen;
  const auto evaluate = [](size_t row) {
    if (row == 17) throw std::runtime_error("row 17 failed");
    return slow_square(row);
  };
  try {
    run_rows(0, 100, {.jobs = 3}, evaluate,
             [&](size_t row, PointOutcome&&) { seen.push_back(row); });
    FAIL() << "no exception";
  } catch (const std::runtime_error& e) {
    EXPECT_STREQ(e.what(), "row 17 failed");
  }
  ASSERT_EQ(seen.size(), 17u);
  EXPECT_EQ(seen.back(), 16u);
}

TEST(PointRunner, AStopRequestEndsThePoolWithTheFinishedRowsDelivered) {
  util::install_interrupt_handlers();
  std::vector<size_t> seen;
  const auto evaluate = [](size_t row) {
    if (row == 30) std::raise(SIGTERM);
    return slow_square(row);
  };
  try {
    run_rows(0, 10000, {.jobs = 2}, evaluate,
             [&](size_t row, PointOutcome&&) { seen.push_back(row); });
    FAIL() << "no stop";
  } catch (const util::Interrupted& e) {
    EXPECT_EQ(e.signal_number(), SIGTERM);
  }
  util::clear_interrupt();
  // a prefix in order, ending soon after the stop
  ASSERT_GE(seen.size(), 29u);
  EXPECT_LT(seen.size(), 10000u);
  for (size_t i = 0; i < seen.size(); ++i) EXPECT_EQ(seen[i], i);
}

}  // namespace
}  // namespace sliderlab::sweep
