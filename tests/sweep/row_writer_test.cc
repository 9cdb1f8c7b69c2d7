// Rows reach the file in sequence order whatever order they finish in, appended after the
// rows already there, and the file takes its final name only at finish().
#include "sweep/row_writer.h"

#include <gtest/gtest.h>
#include <unistd.h>

#include <algorithm>
#include <filesystem>
#include <fstream>
#include <random>
#include <sstream>

#include "cli/cli_support.h"

namespace sliderlab::sweep {
namespace {

namespace fs = std::filesystem;

using testing::slurp;

TEST(ReorderBuffer, ReleasesRowsInSequenceWhateverOrderTheyArriveIn) {
  std::vector<size_t> order(50);
  for (size_t i = 0; i < order.size(); ++i) order[i] = i + 10;
  std::shuffle(order.begin(), order.end(), std::mt19937(7));
  ReorderBuffer<std::string> buffer(10);
  std::vector<std::string> released;
  for (const size_t sequence : order) {
    buffer.add(sequence, std::to_string(sequence));
    while (auto row = buffer.pop()) released.push_back(*row);
  }
  ASSERT_EQ(released.size(), order.size());
  for (size_t i = 0; i < released.size(); ++i) EXPECT_EQ(released[i], std::to_string(i + 10));
  EXPECT_EQ(buffer.waiting(), 0u);
  EXPECT_EQ(buffer.next(), 60u);
}

class RowWriterTest : public ::testing::Test {
 protected:
  void SetUp() override {
    dir_ = fs::temp_directory_path() /
           ("sliderlab_row_writer_" +
            std::string(::testing::UnitTest::GetInstance()->current_test_info()->name()) + "_" +
            std::to_string(::getpid()));
    fs::remove_all(dir_);
    fs::create_directories(dir_);
  }
  void TearDown() override { fs::remove_all(dir_); }
  fs::path dir_;
};

TEST_F(RowWriterTest, EachRowIsOnDiskWhenAppendReturnsAndTheNameIsFinalOnlyAtFinish) {
  const fs::path partial = dir_ / "sweep.csv.partial";
  RowWriter writer(partial, "point,x\n");
  writer.append("0,1\n");
  // another reader sees the row at once (it was written, not buffered)
  EXPECT_EQ(slurp(partial), "point,x\n0,1\n");
  writer.append("1,2\n");
  EXPECT_FALSE(fs::exists(dir_ / "sweep.csv"));
  writer.finish(dir_ / "sweep.csv");
  EXPECT_FALSE(fs::exists(partial));
  EXPECT_EQ(slurp(dir_ / "sweep.csv"), "point,x\n0,1\n1,2\n");
}

TEST_F(RowWriterTest, ReopeningAppendsWithoutASecondHeader) {
  const fs::path partial = dir_ / "sweep.csv.partial";
  { RowWriter(partial, "point,x\n").append("0,1\n"); }
  RowWriter again(partial, "point,x\n");
  again.append("1,2\n");
  EXPECT_EQ(slurp(partial), "point,x\n0,1\n1,2\n");
}

TEST_F(RowWriterTest, AFolderThatIsNotThereIsAnErrorNamingTheFile) {
  try {
    RowWriter writer(dir_ / "missing" / "sweep.csv.partial", "point\n");
    FAIL();
  } catch (const std::runtime_error& e) {
    EXPECT_NE(std::string(e.what()).find("missing/sweep.csv.partial"), std::string::npos);
  }
}

}  // namespace
}  // namespace sliderlab::sweep
