// Output folders: a sanitised default under out/, the new-empty-or-marked rule, and a
// failed command leaving the folder byte for byte as it was.
#include "app/output_folder.h"

#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>
#include <map>

#include "app/input_error.h"

namespace sliderlab::app {
namespace {

namespace fs = std::filesystem;

std::map<std::string, std::string> contents(const fs::path& root) {
  std::map<std::string, std::string> files;
  if (!fs::exists(root)) return files;
  for (const fs::directory_entry& e : fs::recursive_directory_iterator(root)) {
    std::ifstream in(e.path());
    files[fs::relative(e.path(), root).string()] =
        e.is_regular_file() ? std::string(std::istreambuf_iterator<char>(in), {}) : "/";
  }
  return files;
}

void write(const fs::path& path, const std::string& text) {
  fs::create_directories(path.parent_path());
  std::ofstream(path) << text;
}

class OutputFolderTest : public ::testing::Test {
 protected:
  void SetUp() override {
    dir_ = fs::temp_directory_path() /
           ("sliderlab_output_folder_" +
            std::string(::testing::UnitTest::GetInstance()->current_test_info()->name()));
    fs::remove_all(dir_);
    fs::create_directories(dir_);
  }
  void TearDown() override { fs::remove_all(dir_); }
  fs::path dir_;
};

TEST(SafeFolderName, StaysOneHarmlessComponent) {
  EXPECT_EQ(safe_folder_name("4_1_step"), "4_1_step");
  EXPECT_EQ(safe_folder_name("../../escaped"), "_._.._escaped");
  EXPECT_EQ(safe_folder_name("/abs/path"), "_abs_path");
  EXPECT_EQ(safe_folder_name("a\nb\x01"), "a_b_");
  EXPECT_EQ(safe_folder_name(".."), "_.");
  EXPECT_EQ(safe_folder_name(""), "unnamed");
  EXPECT_EQ(safe_folder_name(std::string(300, 'n')).size(), 80u);
  EXPECT_EQ(default_output_folder("x/y", "-sweep"), fs::path("out") / "x_y-sweep");
}

TEST_F(OutputFolderTest, RefusesRootEmptyFilesAndForeignFolders) {
  EXPECT_THROW(check_output_folder(""), InputError);
  EXPECT_THROW(check_output_folder("/"), InputError);
  write(dir_ / "file", "x");
  EXPECT_THROW(check_output_folder(dir_ / "file"), InputError);
  EXPECT_THROW(check_output_folder(dir_ / "file" / "below"), InputError);
  write(dir_ / "foreign" / "mine.txt", "keep");
  EXPECT_THROW(check_output_folder(dir_ / "foreign"), InputError);
  fs::create_directories(dir_ / "empty");
  EXPECT_NO_THROW(check_output_folder(dir_ / "empty"));
  EXPECT_NO_THROW(check_output_folder(dir_ / "new" / "deeper"));
  write(dir_ / "marked" / kOutputMarker, "");
  write(dir_ / "marked" / "trace.csv", "old");
  EXPECT_NO_THROW(check_output_folder(dir_ / "marked"));
}

TEST_F(OutputFolderTest, AFailureRemovesANewFolderAndTheParentsItMade) {
  {
    OutputFolder folder(dir_ / "out" / "run");
    folder.open();
    write(folder.path() / "trace.csv", "half");
  }
  EXPECT_FALSE(fs::exists(dir_ / "out"));
}

TEST_F(OutputFolderTest, AFailureRestoresAMarkedFolderByteForByte) {
  write(dir_ / "run" / kOutputMarker, "written by sliderlab\n");
  write(dir_ / "run" / "trace.csv", "old trace");
  write(dir_ / "run" / "render" / "video.mp4", "old video");
  const auto before = contents(dir_);
  {
    OutputFolder folder(dir_ / "run");
    folder.open();
    write(folder.path() / "trace.csv", "new trace");
    write(folder.path() / "metrics.json", "{}");
  }
  EXPECT_EQ(contents(dir_), before);
}

TEST_F(OutputFolderTest, ACommitReplacesTheEarlierContentAndMarksTheFolder) {
  write(dir_ / "run" / kOutputMarker, "");
  write(dir_ / "run" / "stale.csv", "old");
  {
    OutputFolder folder(dir_ / "run");
    folder.open();
    write(folder.path() / "trace.csv", "new");
    folder.commit();
  }
  const auto after = contents(dir_);
  EXPECT_EQ(after.count("run/stale.csv"), 0u);
  EXPECT_EQ(after.at("run/trace.csv"), "new");
  EXPECT_EQ(after.count(std::string("run/") + kOutputMarker), 1u);
  EXPECT_EQ(after.size(), 3u) << "only run/, its marker and its trace";
}

TEST_F(OutputFolderTest, AFailureLeavesAnEmptyFolderEmpty) {
  fs::create_directories(dir_ / "empty");
  {
    OutputFolder folder(dir_ / "empty");
    folder.open();
    write(folder.path() / "trace.csv", "half");
  }
  EXPECT_TRUE(fs::is_directory(dir_ / "empty"));
  EXPECT_TRUE(fs::is_empty(dir_ / "empty"));
}

}  // namespace
}  // namespace sliderlab::app
