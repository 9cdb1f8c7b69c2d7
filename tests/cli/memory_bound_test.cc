// Peak memory of a run does not grow with its length: `sliderlab run` of scenario 4.1 at
// 1 kHz for 20 s and for 200 s (trace, metrics and plot; the trace also decimated), each
// in a child whose peak RSS getrusage reports (wait4).
//
// Bound, on paper: the long run holds 180 000 more rows than the short one; streamed, the
// only part of them kept is the tail's error samples (10 % of the rows, 8 B each: 160 kB)
// and the frequency's FFT over them padded to 2^15 (x, spectrum and work, some 1.3 MB).
// Held in memory as before, the rows alone (13 doubles, 104 B each) and their CSV text
// (some 190 B each) would add about 50 MB. So 8 MB is the margin.
#include <gtest/gtest.h>
#include <sys/resource.h>
#include <sys/wait.h>
#include <unistd.h>

#include <filesystem>
#include <string>
#include <vector>

#include "cli/cli_support.h"

namespace sliderlab {
namespace {

namespace fs = std::filesystem;

constexpr long kMarginKb = 8 * 1024;

class MemoryBound : public testing::CommandTest {
 protected:
  void SetUp() override {
    testing::CommandTest::SetUp();
    if (!testing::kPeakRssMeasurable) GTEST_SKIP() << "peak RSS is not the run's under ASan";
  }
  // peak RSS, kB, of `sliderlab run` for duration s; the run must succeed
  long peak_kb(double duration, long trace_every) {
    const fs::path out =
        dir_ / ("run_" + std::to_string(duration) + "_" + std::to_string(trace_every));
    std::vector<std::string> args = {SLIDERLAB_BINARY,
                                     "run",
                                     SLIDERLAB_SOURCE_DIR + "/scenarios/thesis/4_1_step.ini",
                                     "--quiet",
                                     "--out",
                                     out.string(),
                                     "--trace-every",
                                     std::to_string(trace_every),
                                     "--scenario.duration=" + std::to_string(duration),
                                     "--scenario.dt=1e-3"};
    const pid_t child = testing::spawn(std::move(args));
    int status = 0;
    rusage usage{};
    EXPECT_EQ(::wait4(child, &status, 0, &usage), child);
    EXPECT_TRUE(WIFEXITED(status) && WEXITSTATUS(status) == 0) << "sliderlab run " << duration;
    EXPECT_TRUE(fs::exists(out / "metrics.json"));
    fs::remove_all(out);
    return usage.ru_maxrss;
  }
};

TEST_F(MemoryBound, TenTimesLongerRunPeaksWithinAFewMegabytes) {
  const long short_run = peak_kb(20, 1);
  const long long_run = peak_kb(200, 1);
  RecordProperty("peak_20s_kB", std::to_string(short_run));
  RecordProperty("peak_200s_kB", std::to_string(long_run));
  EXPECT_LT(long_run, short_run + kMarginKb) << short_run << " kB at 20 s";
}

TEST_F(MemoryBound, ADecimatedTraceDoesNotCostMoreMemory) {
  const long full = peak_kb(200, 1);
  const long decimated = peak_kb(200, 10);
  EXPECT_LT(decimated, full + kMarginKb);
  EXPECT_LT(decimated, peak_kb(20, 10) + kMarginKb);
}

}  // namespace
}  // namespace sliderlab
