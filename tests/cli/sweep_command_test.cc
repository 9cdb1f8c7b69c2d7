// `sliderlab sweep` as a user and a cluster meet it: the same CSV bytes for any --jobs; a
// sweep killed at any moment (SIGINT, SIGTERM, SIGKILL) and resumed ends with the bytes of
// a straight run; memory that does not grow with the points; a diverging point that does
// not stop the others; and bad grids refused before anything is written.
#include <gtest/gtest.h>

#include <csignal>
#include <cstdio>

#include "cli/cli_support.h"
#include "cli/sweep_support.h"

namespace sliderlab {
namespace {

using testing::Child;
using testing::slurp;
namespace fs = std::filesystem;

const std::string kScenario = "scenarios/thesis/4_1_step.ini";

class SweepCommand : public testing::CommandTest {
 protected:
  // a k x mu grid of 4.1 shortened to `duration` seconds, as words, then `more`
  static std::vector<std::string> words(const fs::path& out, const std::string& k,
                                        const std::string& mu, const std::string& duration,
                                        const std::vector<std::string>& more = {}) {
    std::vector<std::string> w = {"sweep",
                                  kScenario,
                                  "--grid",
                                  "observer.k=" + k,
                                  "--grid",
                                  "observer.mu=" + mu,
                                  "--scenario.duration=" + duration,
                                  "--no-plot",
                                  "-q",
                                  "--out",
                                  out.string()};
    w.insert(w.end(), more.begin(), more.end());
    return w;
  }
  static int run(const std::vector<std::string>& words) { return Child::start(words).wait(); }

  // 200 points of 2 s: long enough to be stopped mid-run
  static std::vector<std::string> long_sweep(const fs::path& out,
                                             const std::vector<std::string>& more) {
    return words(out, "1:20:10", "1:2:20", "2", more);
  }

  // the long sweep run through, its CSV
  std::string straight_run() {
    EXPECT_EQ(run(long_sweep(dir_ / "straight", {"-j", "2"})), 0);
    EXPECT_EQ(testing::line_count(dir_ / "straight/sweep.csv"), 201u);
    return slurp(dir_ / "straight/sweep.csv");
  }

  // killed with `signal` once rows are on disk, then resumed: the straight run's bytes
  void expect_resume_after(int signal, const std::string& straight) {
    SCOPED_TRACE("signal " + std::to_string(signal));
    const fs::path out = dir_ / ("killed_" + std::to_string(signal));
    Child child = Child::start(long_sweep(out, {"-j", "2"}));
    ASSERT_TRUE(testing::wait_for_lines(out / "sweep.csv.partial", 25, std::chrono::seconds(30)));
    kill(child.pid, signal);
    const int code = child.wait();
    if (signal == SIGKILL)
      EXPECT_TRUE(child.killed_by_signal());
    else
      EXPECT_EQ(code, 128 + signal);
    // stopped mid-run: the rows kept, nothing under the final name
    ASSERT_FALSE(fs::exists(out / "sweep.csv")) << "the sweep ended before the signal";
    EXPECT_GE(testing::line_count(out / "sweep.csv.partial"), 25u);
    EXPECT_LT(testing::line_count(out / "sweep.csv.partial"), 201u);
    // a kill can tear the last line: resume must drop it and redo that point
    if (signal == SIGKILL) std::ofstream(out / "sweep.csv.partial", std::ios::app) << "91,4.5,1.";
    ASSERT_EQ(run(long_sweep(out, {"--resume", "-j", "1"})), 0);
    EXPECT_EQ(slurp(out / "sweep.csv"), straight);
    EXPECT_FALSE(fs::exists(out / "sweep.csv.partial"));
  }
};

TEST_F(SweepCommand, CsvBytesAreTheSameForOneAndTwoJobs) {
  ASSERT_EQ(run(words(dir_ / "one", "1:20:6", "1:1.5:5", "3", {"-j", "1"})), 0);
  ASSERT_EQ(run(words(dir_ / "two", "1:20:6", "1:1.5:5", "3", {"-j", "2"})), 0);
  const std::string one = slurp(dir_ / "one/sweep.csv");
  EXPECT_EQ(testing::line_count(dir_ / "one/sweep.csv"), 31u);
  EXPECT_EQ(one, slurp(dir_ / "two/sweep.csv"));
  EXPECT_EQ(slurp(dir_ / "one/sweep.md"), slurp(dir_ / "two/sweep.md"));
  EXPECT_FALSE(fs::exists(dir_ / "two/sweep.csv.partial"));
}

TEST_F(SweepCommand, StoppedBySigintAndResumedEqualsAStraightRun) {
  expect_resume_after(SIGINT, straight_run());
}

TEST_F(SweepCommand, StoppedBySigtermAndResumedEqualsAStraightRun) {
  expect_resume_after(SIGTERM, straight_run());
}

TEST_F(SweepCommand, KilledBySigkillWithATornLineAndResumedEqualsAStraightRun) {
  const std::string straight = straight_run();
  expect_resume_after(SIGKILL, straight);
  // resuming a finished sweep runs nothing and changes nothing
  const fs::path done = dir_ / "straight";
  const auto before = fs::last_write_time(done / "sweep.csv");
  ASSERT_EQ(run(long_sweep(done, {"--resume"})), 0);
  EXPECT_EQ(fs::last_write_time(done / "sweep.csv"), before);
  EXPECT_EQ(slurp(done / "sweep.csv"), straight);
}

TEST_F(SweepCommand, TracesAreWrittenAsEachPointFinishes) {
  const fs::path out = dir_ / "traces";
  Child child = Child::start(long_sweep(out, {"-j", "2", "--traces"}));
  ASSERT_TRUE(testing::wait_for_lines(out / "sweep.csv.partial", 11, std::chrono::seconds(30)));
  kill(child.pid, SIGKILL);
  child.wait();
  ASSERT_FALSE(fs::exists(out / "sweep.csv")) << "the sweep ended before the kill";
  // every row on disk has its point's folder: the header and rows 0..9 at least
  for (int point = 0; point < 10; ++point) {
    char name[32];
    std::snprintf(name, sizeof name, "point_%03d", point);
    EXPECT_TRUE(fs::exists(out / name / "metrics.json")) << name;
  }
}

TEST_F(SweepCommand, ZippedLogAndLinearAxesGiveTheHandComputedPoints) {
  const fs::path out = dir_ / "zip";
  ASSERT_EQ(
      run({"sweep", kScenario, "--grid", "observer.k=log:1:100:3", "--grid", "observer.mu=1:2:3",
           "--zip", "--scenario.duration=0.5", "-q", "--no-plot", "--out", out.string()}),
      0);
  const std::string csv = slurp(out / "sweep.csv");
  ASSERT_EQ(testing::line_count(out / "sweep.csv"), 4u) << csv;
  // pairs (1, 1), (10, 1.5), (100, 2)
  EXPECT_NE(csv.find("\n0,1,1,"), std::string::npos) << csv;
  EXPECT_NE(csv.find("\n1,10,1.5,"), std::string::npos) << csv;
  EXPECT_NE(csv.find("\n2,100,2,"), std::string::npos) << csv;
}

TEST_F(SweepCommand, ResumeRefusesAnotherCommandAndLeavesTheFolderAlone) {
  const fs::path out = dir_ / "sweep";
  ASSERT_EQ(run(words(out, "1,5", "1.2", "1")), 0);
  const std::string csv = slurp(out / "sweep.csv");
  const std::string manifest = slurp(out / "sweep.json");
  const testing::CommandResult other =
      sliderlab("sweep " + kScenario +
                " --grid observer.k=1,6 --grid observer.mu=1.2 --no-plot -q "
                "--scenario.duration=1 --resume --out '" +
                out.string() + "'");
  EXPECT_EQ(other.exit_code, 2);
  EXPECT_NE(other.err.find("--resume"), std::string::npos) << other.err;
  EXPECT_NE(other.err.find("grid"), std::string::npos) << other.err;
  EXPECT_EQ(std::count(other.err.begin(), other.err.end(), '\n'), 1) << other.err;
  EXPECT_EQ(slurp(out / "sweep.csv"), csv);
  EXPECT_EQ(slurp(out / "sweep.json"), manifest);
}

TEST_F(SweepCommand, PeakMemoryDoesNotGrowWithThePoints) {
  if (!testing::kPeakRssMeasurable) GTEST_SKIP() << "peak RSS is not the sweep's under ASan";
  Child few = Child::start(words(dir_ / "few", "1,5", "1,1.2", "0.5", {"-j", "2"}));
  ASSERT_EQ(few.wait(), 0);
  Child many = Child::start(words(dir_ / "many", "1:20:20", "1:2:20", "0.5", {"-j", "2"}));
  ASSERT_EQ(many.wait(), 0);
  ASSERT_EQ(testing::line_count(dir_ / "many/sweep.csv"), 401u);
  EXPECT_LE(double(many.max_rss_kb), 1.2 * double(few.max_rss_kb))
      << few.max_rss_kb << " kB for 4 points, " << many.max_rss_kb << " kB for 400";
}

TEST_F(SweepCommand, ADivergingPointDoesNotStopTheOthersAndTheSweepExitsZero) {
  // P-P without the observer diverges above the critical velocity gain (7.3 in the cascade)
  const fs::path out = dir_ / "pp";
  const testing::CommandResult r = sliderlab(
      "sweep scenarios/thesis/4_2_pp.ini --grid velocity_loop.P=1,9,2 "
      "--observer.enabled=false --no-plot --out '" +
      out.string() + "'");
  ASSERT_EQ(r.exit_code, 0) << r.err;
  const std::string csv = slurp(out / "sweep.csv");
  ASSERT_EQ(testing::line_count(out / "sweep.csv"), 4u) << csv;
  // each row's last cell, diverged: only P = 9, and the point after it ran all the same
  std::vector<std::string> diverged;
  for (size_t end = csv.find('\n'); end + 1 < csv.size(); end = csv.find('\n', end + 1)) {
    const size_t next = csv.find('\n', end + 1);
    const std::string line = csv.substr(end + 1, next - end - 1);
    diverged.push_back(line.substr(0, line.find(',')) + ":" + line.substr(line.rfind(',') + 1));
  }
  EXPECT_EQ(diverged, (std::vector<std::string>{"0:false", "1:true", "2:false"})) << csv;
  EXPECT_NE(r.out.find("3 points, 1 diverged"), std::string::npos) << r.out;
}

TEST_F(SweepCommand, BadGridsAreOneLineExitTwoAndWriteNothing) {
  const std::vector<std::string> bad = {
      "--grid observer.k=1:20",                                 // range without N
      "--grid observer.k=log:0:1:3",                            // log from 0
      "--grid observer.k=1,2 --grid observer.mu=1,2,3 --zip",   // zip of unequal axes
      "--grid observer.k=1:10:400 --grid observer.mu=1:2:300",  // 120000 points
      "--grid observer.k=1,abc",                                // a value the scenario refuses
      "--grid observer.k=1 --rank speed",                       // no such metric
      "--grid observer.k=1 --shard 4/4",                        // I counts from 0
  };
  for (const std::string& args : bad) {
    const testing::CommandResult r =
        sliderlab("sweep " + kScenario + " " + args + " --out '" + (dir_ / "bad").string() + "'");
    EXPECT_EQ(r.exit_code, 2) << args << ": " << r.err;
    EXPECT_EQ(std::count(r.err.begin(), r.err.end(), '\n'), 1) << args << ": " << r.err;
    EXPECT_EQ(r.err.rfind("sliderlab sweep: ", 0), 0u) << r.err;
    EXPECT_FALSE(fs::exists(dir_ / "bad")) << args;
  }
  // the limit is stated and --force lifts it (checked here without running 120000 points)
  const testing::CommandResult limit = sliderlab(
      "sweep " + kScenario + " --grid observer.k=1:10:400 --grid observer.mu=1:2:300 --out x");
  EXPECT_NE(limit.err.find("more than the limit of 100000 (add --force"), std::string::npos)
      << limit.err;
}

TEST_F(SweepCommand, RankPrintsTheBestPointsLowestFirst) {
  const fs::path out = dir_ / "ranked";
  const testing::CommandResult r =
      sliderlab("sweep " + kScenario + " --grid observer.k=1,5,20 --no-plot -q --rank iae --out '" +
                out.string() + "'");
  ASSERT_EQ(r.exit_code, 0) << r.err;
  // for mu = 1.2 a larger k settles faster (README, Figs. 4.6-4.12): k = 20 has the least IAE
  EXPECT_EQ(r.out.rfind("best 3 of 3 points by iae (lowest first", 0), 0u) << r.out;
  EXPECT_NE(r.out.find("1. point 2: observer.k=20"), std::string::npos) << r.out;
  EXPECT_NE(r.out.find("3. point 0: observer.k=1"), std::string::npos) << r.out;
}

}  // namespace
}  // namespace sliderlab
