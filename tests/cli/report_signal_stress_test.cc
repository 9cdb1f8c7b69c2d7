// SIGTERM against `sliderlab report --render`, again and again: a short report is stopped
// at delays spread over its whole run (scenario loading, compare and its gnuplot, the
// video with sliderlab-render and ffmpeg), and at short delays after its sliderlab-render
// child and after that one's ffmpeg appear, where children start and pipes fill; each time
// it must exit 143 by itself, promptly, with its output folder as it was and no child left
// running.
//
//   one whole report (wall time W) → kSpread stops at W * (i + 0.5) / kSpread, and one
//     stop per offset after a child appears → exit 143 within kGrace of the signal (else
//     a failure naming where it landed, and a SIGKILL), no process with the run's folder
//     on its command line
//
// Bounded: about W + kSpread * W / 2 + the child-timed runs, each at most W + kGrace.
#include <gtest/gtest.h>
#include <signal.h>
#include <sys/wait.h>
#include <unistd.h>

#include <chrono>
#include <fstream>
#include <string>
#include <thread>
#include <vector>

#include "cli/cli_support.h"
#include "process_table.h"

namespace sliderlab {
namespace {

namespace fs = std::filesystem;
using Clock = std::chrono::steady_clock;
using namespace std::chrono_literals;
using testing::processes_naming;

constexpr int kSpread = 6;
constexpr auto kGrace = 10s;  // a stop is honoured within this, or it counts as not

// the exit status, or -1 when the process was still running at `until` (then killed)
int wait_until(pid_t pid, Clock::time_point until) {
  int status = 0;
  while (::waitpid(pid, &status, WNOHANG) == 0) {
    if (Clock::now() > until) {
      ::kill(pid, SIGKILL);
      ::waitpid(pid, &status, 0);
      return -1;
    }
    std::this_thread::sleep_for(5ms);
  }
  return WIFEXITED(status) ? WEXITSTATUS(status) : 128 + WTERMSIG(status);
}

class ReportStops : public testing::CommandTest {
 protected:
  // 4.1's step (compare, its figure, its claims and a video of the cases), shortened to 1 s
  fs::path folder() {
    const fs::path scenarios = dir_ / "scenarios";
    fs::create_directories(scenarios);
    std::ofstream(scenarios / "4_1_step.ini")
        << testing::relocated_thesis_scenario("4_1_step", "1");
    return scenarios;
  }
  pid_t start(const fs::path& scenarios, const fs::path& out) {
    return testing::spawn(
        {SLIDERLAB_BINARY, "report", scenarios.string(), "--out", out.string(), "--render", "-q"});
  }
};

// waits until a process naming both words runs (true), or the report ended or time ran out
bool wait_for_child(pid_t report, const std::string& program, const std::string& folder) {
  const Clock::time_point end = Clock::now() + 60s;
  while (Clock::now() < end) {
    for (const std::string& p : processes_naming(folder))
      if (p.find(program) != std::string::npos) return true;
    int status = 0;
    if (::waitpid(report, &status, WNOHANG | WNOWAIT) == report) return false;
    std::this_thread::sleep_for(2ms);
  }
  return false;
}

TEST_F(ReportStops, EverySigtermIsHonouredWhereverItLands) {
  const fs::path scenarios = folder();
  const Clock::time_point begun = Clock::now();
  const int whole = wait_until(start(scenarios, dir_ / "whole"), begun + 300s);
  ASSERT_EQ(whole, 0) << "the report itself must succeed";
  const auto wall = Clock::now() - begun;
  if (!fs::exists(dir_ / "whole/4_1_step/render/video.mp4"))
    GTEST_SKIP() << "no video was rendered (ffmpeg or sliderlab-render missing)";
  struct Stop {
    std::string after;  // "": from the start; else a child's program name
    std::chrono::milliseconds delay;
  };
  std::vector<Stop> stops;
  for (int i = 0; i < kSpread; ++i)
    stops.push_back(
        {"", std::chrono::duration_cast<std::chrono::milliseconds>(wall * (i + 0.5) / kSpread)});
  for (const int ms : {0, 100})
    stops.push_back({"sliderlab-render", std::chrono::milliseconds(ms)});
  for (const int ms : {0, 60}) stops.push_back({"ffmpeg", std::chrono::milliseconds(ms)});
  for (size_t i = 0; i < stops.size(); ++i) {
    const fs::path out = dir_ / ("stopped_" + std::to_string(i));
    const pid_t pid = start(scenarios, out);
    const std::string where = std::to_string(stops[i].delay.count()) + " ms after " +
                              (stops[i].after.empty() ? "the start" : stops[i].after);
    if (!stops[i].after.empty() && !wait_for_child(pid, stops[i].after, out.string())) {
      ADD_FAILURE() << stops[i].after << " never ran";
      wait_until(pid, Clock::now() + 300s);
      continue;
    }
    std::this_thread::sleep_for(stops[i].delay);
    ::kill(pid, SIGTERM);
    const int status = wait_until(pid, Clock::now() + kGrace);
    // a stop may land after the report finished: then it exited 0 with its page
    if (status == 0) {
      EXPECT_TRUE(fs::exists(out / "index.html")) << where;
      continue;
    }
    EXPECT_EQ(status, 143) << "SIGTERM " << where << ": "
                           << (status < 0 ? "not honoured within the grace" : "wrong exit");
    EXPECT_FALSE(fs::exists(out)) << where << ": the new folder should be gone";
    for (const std::string& p : processes_naming(out.string())) {
      ADD_FAILURE() << where << ", still running: " << p;
      ::kill(std::stoi(p), SIGKILL);  // no stray process outlives a failed check
    }
  }
}

}  // namespace
}  // namespace sliderlab
