// --trace-every N: trace.csv keeps rows 0, N, 2N, ... and the last, while the metrics
// still see every tick (the same metrics.json bytes as the full trace's run) and a render
// replays the decimated trace to its end.
#include <gtest/gtest.h>

#include <filesystem>
#include <string>

#include "cli/cli_support.h"
#include "report/trace.h"

namespace sliderlab {
namespace {

namespace fs = std::filesystem;

using testing::slurp;
using TraceEvery = testing::CommandTest;

const std::string kScenario = "scenarios/thesis/4_1_step.ini";

TEST_F(TraceEvery, KeepsEveryNthRowAndTheLastWithTheMetricsOfEveryTick) {
  const fs::path full = dir_ / "full", every = dir_ / "every";
  ASSERT_EQ(
      sliderlab("run " + kScenario + " --quiet --no-plot --out '" + full.string() + "'").exit_code,
      0);
  const testing::CommandResult r = sliderlab(
      "run " + kScenario + " --quiet --no-plot --trace-every 7 --out '" + every.string() + "'");
  ASSERT_EQ(r.exit_code, 0) << r.err;
  EXPECT_EQ(slurp(every / "metrics.json"), slurp(full / "metrics.json"));
  const sim::Trace all = report::read_trace_csv(full / "trace.csv");
  const sim::Trace kept = report::read_trace_csv(every / "trace.csv");
  ASSERT_EQ(all.rows.size(), 20000u);  // 20 s at 1 ms
  // rows 0, 7, ..., 19999 - 19999 % 7 = 19992, then the last, 19999
  ASSERT_EQ(kept.rows.size(), 19992u / 7 + 1 + 1);
  for (size_t k = 0; k + 1 < kept.rows.size(); ++k)
    ASSERT_EQ(kept.rows[k].p, all.rows[7 * k].p) << "row " << 7 * k;
  EXPECT_EQ(kept.rows.back().t, all.rows.back().t);
  EXPECT_EQ(kept.rows.back().F_hat, all.rows.back().F_hat);
}

TEST_F(TraceEvery, CompareDecimatesEveryCaseAndTabulatesTheSame) {
  const std::string args = " --quiet --no-plot --scenario.duration=4 --out '";
  ASSERT_EQ(sliderlab("compare " + kScenario + args + (dir_ / "full").string() + "'").exit_code, 0);
  ASSERT_EQ(sliderlab("compare " + kScenario + " --trace-every 100" + args +
                      (dir_ / "every").string() + "'")
                .exit_code,
            0);
  EXPECT_EQ(slurp(dir_ / "every/comparison.csv"), slurp(dir_ / "full/comparison.csv"));
  // 4000 rows: 0, 100, ..., 3900 and 3999
  EXPECT_EQ(report::read_trace_csv(dir_ / "every/compensated/trace.csv").rows.size(), 41u);
}

TEST_F(TraceEvery, NotAPositiveWholeNumberIsBadInputAndWritesNothing) {
  for (const std::string value : {"0", "-3", "x", "1.5"}) {
    const fs::path out = dir_ / "bad";
    const testing::CommandResult r =
        sliderlab("run " + kScenario + " --trace-every " + value + " --out '" + out.string() + "'");
    EXPECT_EQ(r.exit_code, 2) << value;
    EXPECT_NE(r.err.find("trace-every"), std::string::npos) << r.err;
    EXPECT_EQ(r.err.find('\n'), r.err.size() - 1) << "one line: " << r.err;
    EXPECT_FALSE(fs::exists(out)) << value;
  }
}

#ifdef SLIDERLAB_HAVE_RENDER
TEST_F(TraceEvery, ARenderReplaysTheDecimatedTraceToItsEnd) {
  const fs::path out = dir_ / "run";
  ASSERT_EQ(sliderlab("run " + kScenario + " --quiet --no-plot --scenario.duration=1 " +
                      "--trace-every 25 --out '" + out.string() + "'")
                .exit_code,
            0);
  // the last row (t = 0.999 s) is kept, though 999 is no multiple of 25
  const testing::CommandResult r =
      sliderlab("render '" + out.string() + "' --at 0.999 --width 320 --height 180");
  ASSERT_EQ(r.exit_code, 0) << r.err;
  EXPECT_TRUE(fs::exists(out / "frame_at_0.999.png"));
}
#endif

}  // namespace
}  // namespace sliderlab
