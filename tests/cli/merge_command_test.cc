// `sliderlab merge`: the shards of a sweep joined give the files of the unsharded sweep,
// byte for byte; a shard missing or given twice is one line, exit 2, nothing written.
#include <gtest/gtest.h>

#include "cli/cli_support.h"
#include "cli/sweep_support.h"
#include "report/plot.h"

namespace sliderlab {
namespace {

using testing::slurp;
namespace fs = std::filesystem;

class MergeCommand : public testing::CommandTest {
 protected:
  // 10 points of 4.1 at 1 s, whole or one shard
  testing::CommandResult sweep(const fs::path& out, const std::string& shard = "") {
    return sliderlab(
        "sweep scenarios/thesis/4_1_step.ini --grid observer.k=1:20:5 --grid observer.mu=1,1.5 "
        "--scenario.duration=1 -q --out '" +
        out.string() + "'" + (shard.empty() ? "" : " --shard " + shard));
  }
  std::string shard_dirs(const std::vector<int>& shards) {
    std::string dirs;
    for (const int i : shards) dirs += " '" + (dir_ / ("shard" + std::to_string(i))).string() + "'";
    return dirs;
  }
};

TEST_F(MergeCommand, ShardsMergedEqualTheWholeSweep) {
  ASSERT_EQ(sweep(dir_ / "whole").exit_code, 0);
  for (int i = 0; i < 4; ++i)
    ASSERT_EQ(sweep(dir_ / ("shard" + std::to_string(i)), std::to_string(i) + "/4").exit_code, 0);
  // shard 1/4 holds points 1, 5 and 9; point 5 is k = 1 + 2 (19/4), mu = 1.5
  EXPECT_EQ(testing::line_count(dir_ / "shard1/sweep.csv"), 4u);
  EXPECT_NE(slurp(dir_ / "shard1/sweep.csv").find("\n5,10.5,1.5,"), std::string::npos);
  const testing::CommandResult merged =
      sliderlab("merge" + shard_dirs({3, 1, 0, 2}) + " --out '" + (dir_ / "merged").string() + "'");
  ASSERT_EQ(merged.exit_code, 0) << merged.err;
  std::vector<std::string> files = {"sweep.csv", "sweep.json", "sweep.md"};
  if (report::plotting_available()) files.push_back("sweep.png");
  for (const std::string& file : files) {
    ASSERT_TRUE(fs::exists(dir_ / "whole" / file)) << file;
    EXPECT_EQ(slurp(dir_ / "merged" / file), slurp(dir_ / "whole" / file)) << file;
  }
}

TEST_F(MergeCommand, ShardsGivenTheScenarioByAnotherPathStillMerge) {
  // a cluster task may name the scenario by its absolute path, another by a relative one
  ASSERT_EQ(sweep(dir_ / "shard0", "0/2").exit_code, 0);
  ASSERT_EQ(sliderlab("sweep '" + SLIDERLAB_SOURCE_DIR +
                      "/scenarios/thesis/4_1_step.ini' --grid observer.k=1:20:5 --grid "
                      "observer.mu=1,1.5 --scenario.duration=1 -q --no-plot --shard 1/2 --out '" +
                      (dir_ / "shard1").string() + "'")
                .exit_code,
            0);
  const testing::CommandResult merged = sliderlab(
      "merge" + shard_dirs({0, 1}) + " --no-plot --out '" + (dir_ / "merged").string() + "'");
  ASSERT_EQ(merged.exit_code, 0) << merged.err;
  EXPECT_EQ(testing::line_count(dir_ / "merged/sweep.csv"), 11u);
}

TEST_F(MergeCommand, AMissingOrDuplicatedShardIsAnErrorAndWritesNothing) {
  for (int i = 0; i < 3; ++i)
    ASSERT_EQ(sweep(dir_ / ("shard" + std::to_string(i)), std::to_string(i) + "/3").exit_code, 0);
  const fs::path out = dir_ / "merged";
  const testing::CommandResult missing =
      sliderlab("merge" + shard_dirs({0, 2}) + " --out '" + out.string() + "'");
  EXPECT_EQ(missing.exit_code, 2);
  EXPECT_EQ(missing.err, "sliderlab merge: shard 1/3 is missing\n");
  EXPECT_FALSE(fs::exists(out));
  const testing::CommandResult twice =
      sliderlab("merge" + shard_dirs({0, 1, 2, 1}) + " --out '" + out.string() + "'");
  EXPECT_EQ(twice.exit_code, 2);
  EXPECT_NE(twice.err.find("shard 1/3 given twice"), std::string::npos) << twice.err;
  EXPECT_EQ(std::count(twice.err.begin(), twice.err.end(), '\n'), 1) << twice.err;
  EXPECT_FALSE(fs::exists(out));
}

// merge writes only where any command may: a folder of the user's is refused and untouched
TEST_F(MergeCommand, AFolderNotWrittenBySliderlabIsRefusedAndUntouched) {
  for (int i = 0; i < 2; ++i)
    ASSERT_EQ(sweep(dir_ / ("shard" + std::to_string(i)), std::to_string(i) + "/2").exit_code, 0);
  const fs::path mine = dir_ / "mine";
  fs::create_directories(mine);
  std::ofstream(mine / "notes.txt") << "keep me\n";
  const testing::CommandResult refused =
      sliderlab("merge" + shard_dirs({0, 1}) + " --out '" + mine.string() + "'");
  EXPECT_EQ(refused.exit_code, 2);
  EXPECT_NE(refused.err.find("--out"), std::string::npos) << refused.err;
  EXPECT_EQ(testing::slurp(mine / "notes.txt"), "keep me\n");
  EXPECT_FALSE(fs::exists(mine / "sweep.csv"));
  EXPECT_EQ(sliderlab("merge" + shard_dirs({0, 1}) + " --out /").exit_code, 2);
}

}  // namespace
}  // namespace sliderlab
