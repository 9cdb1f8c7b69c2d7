// Stopping children that do not stop when asked: ffmpeg blocked reading an open, empty
// pipe notes a SIGTERM and goes on waiting for input, and a program may ignore SIGTERM
// outright. A stop (terminate_live_children, or a wait() after a stop request) must end
// them all the same, within its grace, rather than wait for a second signal.
//
//   a child that survives SIGTERM → the stop on a thread, watched for 10 s → it returned
//     within the grace (2 s) plus slack, and the child is gone (reaped)
#include <gtest/gtest.h>
#include <signal.h>

#include <chrono>
#include <functional>
#include <future>
#include <thread>

#include "util/child_process.h"
#include "util/interrupt.h"

namespace sliderlab {
namespace {

using namespace std::chrono_literals;
using Clock = std::chrono::steady_clock;

// runs stop on a thread; if it is still waiting after 10 s, kills the child so it can end
// and reports the stop as hung
bool ends_within(const std::function<void()>& stop, pid_t child, std::chrono::seconds* took) {
  const Clock::time_point begun = Clock::now();
  std::future<void> done = std::async(std::launch::async, stop);
  const bool ended = done.wait_for(10s) == std::future_status::ready;
  if (!ended) ::kill(child, SIGKILL);
  try {
    done.get();
  } catch (const util::Interrupted&) {
    // what a wait() throws once it has ended the child
  }
  *took = std::chrono::duration_cast<std::chrono::seconds>(Clock::now() - begun);
  return ended;
}

TEST(ChildStop, TerminatingEndsAnFfmpegThatWaitsOnItsInput) {
  if (!util::find_program("ffmpeg")) GTEST_SKIP() << "ffmpeg is not installed";
  util::ChildProcess ffmpeg(
      {"ffmpeg", "-hide_banner", "-loglevel", "error", "-f", "rawvideo", "-pixel_format", "rgb24",
       "-video_size", "16x16", "-i", "pipe:0", "-f", "null", "-"},
      {.stdout_path = "/dev/null", .stderr_path = "/dev/null"});
  const pid_t pid = ffmpeg.pid();
  std::this_thread::sleep_for(500ms);  // started, and blocked reading its (open) stdin
  ASSERT_EQ(::kill(pid, 0), 0) << "ffmpeg ended before the stop";
  std::chrono::seconds took{};
  EXPECT_TRUE(ends_within([] { util::terminate_live_children(SIGTERM); }, pid, &took))
      << "terminate_live_children waited on an ffmpeg that outlives SIGTERM";
  EXPECT_LE(took, 5s);
  EXPECT_NE(::kill(pid, 0), 0) << "ffmpeg is still there";
  EXPECT_EQ(util::live_child_count(), 0);
}

TEST(ChildStop, AWaitAfterAStopRequestEndsAChildThatIgnoresSigterm) {
  util::install_interrupt_handlers();
  util::ChildProcess child({"sh", "-c", "trap '' TERM; exec sleep 30"});
  const pid_t pid = child.pid();
  std::this_thread::sleep_for(200ms);  // the trap is set
  ::raise(SIGINT);                     // a stop request: the handler notes it
  ASSERT_EQ(util::interrupt_signal(), SIGINT);
  std::chrono::seconds took{};
  EXPECT_TRUE(ends_within([&] { child.wait(); }, pid, &took))
      << "wait() waited on a child that ignores SIGTERM";
  EXPECT_LE(took, 5s);
  EXPECT_NE(::kill(pid, 0), 0) << "the child is still there";
  util::clear_interrupt();
}

}  // namespace
}  // namespace sliderlab
