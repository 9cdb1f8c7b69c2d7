// Shards joined give the whole sweep's bytes; a shard missing, twice, unfinished or from
// another grid is refused before anything is written.
#include "sweep/merge.h"

#include <gtest/gtest.h>
#include <unistd.h>

#include <fstream>
#include <sstream>

#include "cli/cli_support.h"
#include "sweep/sweep_error.h"
#include "sweep/sweep_table.h"

namespace sliderlab::sweep {
namespace {

namespace fs = std::filesystem;

using testing::slurp;

class MergeTest : public ::testing::Test {
 protected:
  void SetUp() override {
    dir_ = fs::temp_directory_path() /
           ("sliderlab_merge_" +
            std::string(::testing::UnitTest::GetInstance()->current_test_info()->name()) + "_" +
            std::to_string(::getpid()));
    fs::remove_all(dir_);
    grid_ = {{"a.x", {"1", "2", "3", "4", "5", "6", "7"}}};
    whole_ = folder("whole", {0, 1});
  }
  void TearDown() override { fs::remove_all(dir_); }

  // a finished sweep folder of the 7-point grid holding the shard's rows
  fs::path folder(const std::string& name, Shard shard, bool finished = true) {
    const fs::path dir = dir_ / name;
    fs::create_directories(dir);
    Manifest m{.version = build_version(),
               .scenario_name = "s",
               .scenario_hash = content_hash("s"),
               .resolved_ini = "[scenario]\n",
               .axes = grid_,
               .zip = false,
               .total = 7,
               .shard = shard};
    std::ofstream(dir / "sweep.json") << manifest_json(m);
    std::string csv = header_line({"a.x"});
    for (size_t r = 0; r < shard.row_count(7); ++r) {
      report::Metrics metrics;
      metrics.iae = 0.5 * double(shard.point_of_row(r));
      csv += row_line(shard.point_of_row(r), {grid_[0].values[shard.point_of_row(r)]}, metrics);
    }
    std::ofstream(dir / (finished ? "sweep.csv" : "sweep.csv.partial")) << csv;
    return dir;
  }
  void expect_refused(const std::vector<fs::path>& shards, const std::string& words) {
    try {
      merge_shards(shards, dir_ / "merged");
      ADD_FAILURE() << "merged";
    } catch (const SweepInputError& e) {
      EXPECT_NE(std::string(e.what()).find(words), std::string::npos) << e.what();
    }
    EXPECT_FALSE(fs::exists(dir_ / "merged"));
  }

  fs::path dir_;
  std::vector<Axis> grid_;
  fs::path whole_;
};

TEST_F(MergeTest, ShardsInAnyOrderJoinToTheWholeSweepsBytes) {
  const fs::path s0 = folder("s0", {0, 3}), s1 = folder("s1", {1, 3}), s2 = folder("s2", {2, 3});
  merge_shards({s2, s0, s1}, dir_ / "merged");
  EXPECT_EQ(slurp(dir_ / "merged/sweep.csv"), slurp(whole_ / "sweep.csv"));
  EXPECT_EQ(slurp(dir_ / "merged/sweep.json"), slurp(whole_ / "sweep.json"));
}

TEST_F(MergeTest, MissingDuplicatedUnfinishedOrForeignShardsAreRefused) {
  const fs::path s0 = folder("s0", {0, 3}), s1 = folder("s1", {1, 3}), s2 = folder("s2", {2, 3});
  expect_refused({s0, s2}, "shard 1/3 is missing");
  expect_refused({s0, s1, s2, folder("again", {1, 3})}, "shard 1/3 given twice");
  expect_refused({s0, s1, folder("open", {2, 3}, false)}, "unfinished");
  expect_refused({s0, s1, folder("other", {2, 4})}, "another split");
  grid_[0].values[6] = "8";
  expect_refused({s0, s1, folder("foreign", {2, 3})}, "grid differs");
  expect_refused({dir_ / "nowhere"}, "not a sweep output folder");
  try {
    merge_shards({s0, s1, s2}, s1);
    ADD_FAILURE() << "merged into a shard";
  } catch (const SweepInputError& e) {
    EXPECT_NE(std::string(e.what()).find("is one of the shards"), std::string::npos);
  }
}

TEST_F(MergeTest, ARowOutOfPlaceLeavesNothingBehind) {
  const fs::path s0 = folder("s0", {0, 2}), s1 = folder("s1", {1, 2});
  std::string csv = slurp(s1 / "sweep.csv");
  csv.replace(csv.find("\n3,"), 3, "\n9,");
  std::ofstream(s1 / "sweep.csv") << csv;
  expect_refused({s0, s1}, "no row for point 3");
}

}  // namespace
}  // namespace sliderlab::sweep
