// A streamed run stopped by SIGINT or SIGTERM mid-way: exit 128 + signal, and neither
// trace.csv (it is written under a temporary name until the run ends) nor the temporary
// is left: never a partial trace under its final name.
#include <gtest/gtest.h>
#include <sys/wait.h>
#include <unistd.h>

#include <chrono>
#include <csignal>
#include <filesystem>
#include <string>
#include <thread>
#include <vector>

#include "cli/cli_support.h"

namespace sliderlab {
namespace {

namespace fs = std::filesystem;

using InterruptedRun = testing::CommandTest;

// exit status of `sliderlab run` (an hour at 1 kHz) sent `signal` once its trace has begun
int interrupted_exit(const fs::path& out, int signal) {
  std::vector<std::string> args = {SLIDERLAB_BINARY,
                                   "run",
                                   SLIDERLAB_SOURCE_DIR + "/scenarios/thesis/4_1_step.ini",
                                   "--quiet",
                                   "--out",
                                   out.string(),
                                   "--scenario.duration=3600"};
  const pid_t child = testing::spawn(std::move(args));
  // wait for the staged trace to appear (the run has started ticking), at most 20 s
  const fs::path staged = out / ".trace.csv.partial";
  for (int i = 0; i < 2000 && !fs::exists(staged); ++i)
    std::this_thread::sleep_for(std::chrono::milliseconds(10));
  EXPECT_TRUE(fs::exists(staged)) << "the run never started its trace";
  ::kill(child, signal);
  int status = 0;
  ::waitpid(child, &status, 0);
  return WIFEXITED(status) ? WEXITSTATUS(status) : -1;
}

TEST_F(InterruptedRun, LeavesNoTraceAndNoTemporary) {
  for (const int signal : {SIGINT, SIGTERM}) {
    const fs::path out = dir_ / ("out_" + std::to_string(signal));
    EXPECT_EQ(interrupted_exit(out, signal), 128 + signal);
    EXPECT_FALSE(fs::exists(out / "trace.csv"));
    EXPECT_FALSE(fs::exists(out / "metrics.json"));
    if (fs::exists(out))
      for (const auto& entry : fs::recursive_directory_iterator(out))
        ADD_FAILURE() << "left behind: " << entry.path();
  }
}

}  // namespace
}  // namespace sliderlab
