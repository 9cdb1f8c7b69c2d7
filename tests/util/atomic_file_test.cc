// Atomic outputs: the final name holds the old bytes or the new ones, never part of them,
// and no temporary survives, whether the write commits, is abandoned or fails.
#include "util/atomic_file.h"

#include <gtest/gtest.h>
#include <unistd.h>

#include <filesystem>
#include <fstream>
#include <sstream>
#include <stdexcept>
#include <string>

namespace sliderlab::util {
namespace {

namespace fs = std::filesystem;

class AtomicFileTest : public ::testing::Test {
 protected:
  void SetUp() override {
    dir_ = fs::temp_directory_path() /
           ("sliderlab_atomic_" + std::to_string(::getpid()) + "_" +
            ::testing::UnitTest::GetInstance()->current_test_info()->name());
    fs::remove_all(dir_);
    fs::create_directories(dir_);
  }
  void TearDown() override { fs::remove_all(dir_); }

  static std::string read(const fs::path& path) {
    std::ifstream in(path, std::ios::binary);
    std::stringstream text;
    text << in.rdbuf();
    return text.str();
  }
  int entries() const {
    int count = 0;
    for ([[maybe_unused]] const auto& entry : fs::directory_iterator(dir_)) ++count;
    return count;
  }

  fs::path dir_;
};

TEST_F(AtomicFileTest, TheFinalNameAppearsOnlyOnCommit) {
  const fs::path target = dir_ / "out.csv";
  AtomicFile file(target);
  file.stream() << "a,b\n" << std::flush;
  EXPECT_FALSE(fs::exists(target));  // written so far: only under the temporary name
  file.stream() << "1,2\n";
  file.commit();
  EXPECT_EQ(read(target), "a,b\n1,2\n");
  EXPECT_EQ(entries(), 1);
}

TEST_F(AtomicFileTest, AnAbandonedWriteKeepsTheOldFileAndLeavesNoTemporary) {
  const fs::path target = dir_ / "out.csv";
  write_file_atomically(target, "old\n");
  try {
    AtomicFile file(target);
    file.stream() << "half of the new";
    throw std::runtime_error("the writer fails mid-way");
  } catch (const std::runtime_error&) {
  }
  EXPECT_EQ(read(target), "old\n");
  EXPECT_EQ(entries(), 1);
}

TEST_F(AtomicFileTest, ReplacesAWholeFile) {
  const fs::path target = dir_ / "out.csv";
  write_file_atomically(target, std::string(100'000, 'x'));
  write_file_atomically(target, "short\n");
  EXPECT_EQ(read(target), "short\n");
  EXPECT_EQ(entries(), 1);
}

TEST_F(AtomicFileTest, AMissingFolderIsAnErrorNamingTheTarget) {
  const fs::path target = dir_ / "missing" / "out.csv";
  try {
    write_file_atomically(target, "x");
    FAIL() << "wrote into a missing folder";
  } catch (const std::runtime_error& e) {
    EXPECT_NE(std::string(e.what()).find(target.string()), std::string::npos) << e.what();
  }
  EXPECT_EQ(entries(), 0);
}

TEST_F(AtomicFileTest, AFailedRenameCleansItsTemporary) {
  // a non-empty folder under the final name: the rename must fail
  const fs::path target = dir_ / "taken";
  fs::create_directories(target / "inside");
  EXPECT_THROW(write_file_atomically(target, "x"), std::runtime_error);
  EXPECT_TRUE(fs::is_directory(target / "inside"));
  EXPECT_EQ(entries(), 1);  // the folder alone
}

TEST_F(AtomicFileTest, AStagedPathIsRemovedUnlessCommitted) {
  const fs::path target = dir_ / "plot.png";
  {
    StagedPath staged(target);
    EXPECT_EQ(staged.temporary().parent_path(), dir_);
    std::ofstream(staged.temporary()) << "drawn by another program";
  }
  EXPECT_EQ(entries(), 0);
  StagedPath staged(target);
  std::ofstream(staged.temporary()) << "drawn";
  staged.commit();
  EXPECT_EQ(read(target), "drawn");
  EXPECT_EQ(entries(), 1);
}

TEST_F(AtomicFileTest, CommittingWhatWasNeverWrittenFails) {
  StagedPath staged(dir_ / "plot.png");
  EXPECT_THROW(staged.commit(), std::runtime_error);
  EXPECT_EQ(entries(), 0);
}

}  // namespace
}  // namespace sliderlab::util
