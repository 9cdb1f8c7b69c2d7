// An interrupted sweep's partial file: whole rows in point order are kept, a torn last line
// or anything out of place is cut, so resuming redoes exactly the missing rows.
#include "sweep/resume.h"

#include <gtest/gtest.h>
#include <unistd.h>

#include <filesystem>
#include <fstream>
#include <sstream>

namespace sliderlab::sweep {
namespace {

namespace fs = std::filesystem;

const std::string kHeader = "point,k,iae,diverged\n";

class ResumeTest : public ::testing::Test {
 protected:
  void SetUp() override {
    path_ = fs::temp_directory_path() /
            ("sliderlab_resume_" +
             std::string(::testing::UnitTest::GetInstance()->current_test_info()->name()) + "_" +
             std::to_string(::getpid()) + ".csv.partial");
  }
  void TearDown() override { fs::remove(path_); }
  void write(const std::string& text) { std::ofstream(path_, std::ios::binary) << text; }
  std::string text() const {
    std::ifstream in(path_, std::ios::binary);
    std::stringstream buffer;
    buffer << in.rdbuf();
    return buffer.str();
  }
  // shard 1/3: rows hold points 1, 4, 7, ...
  size_t recover() const {
    return recover_partial(path_, kHeader, [](size_t row) { return 1 + 3 * row; });
  }
  fs::path path_;
};

TEST_F(ResumeTest, AMissingFileHasNoRowsAndStaysMissing) {
  EXPECT_EQ(recover(), 0u);
  EXPECT_FALSE(fs::exists(path_));
}

TEST_F(ResumeTest, WholeRowsAreKept) {
  write(kHeader + "1,5,2.5,false\n4,6,2.25,true\n");
  EXPECT_EQ(recover(), 2u);
  EXPECT_EQ(text(), kHeader + "1,5,2.5,false\n4,6,2.25,true\n");
}

TEST_F(ResumeTest, ATornLastLineIsCut) {
  write(kHeader + "1,5,2.5,false\n4,6,2.2");
  EXPECT_EQ(recover(), 1u);
  EXPECT_EQ(text(), kHeader + "1,5,2.5,false\n");
  // torn inside the header: nothing is kept
  write(kHeader.substr(0, 7));
  EXPECT_EQ(recover(), 0u);
  EXPECT_EQ(text(), "");
}

TEST_F(ResumeTest, ARowOutOfPlaceOrShortIsCutWithEverythingAfterIt) {
  write(kHeader + "1,5,2.5,false\n7,6,2.25,true\n4,6,2.25,true\n");
  EXPECT_EQ(recover(), 1u);
  EXPECT_EQ(text(), kHeader + "1,5,2.5,false\n");
  write(kHeader + "1,5,2.5,false\n4,6,true\n");
  EXPECT_EQ(recover(), 1u);
}

TEST_F(ResumeTest, AnotherHeaderKeepsNothing) {
  write("point,mu,iae,diverged\n1,5,2.5,false\n");
  EXPECT_EQ(recover(), 0u);
  EXPECT_EQ(text(), "");
}

}  // namespace
}  // namespace sliderlab::sweep
