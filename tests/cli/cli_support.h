// Runs the sliderlab executable as a user would, in a fresh folder per test.
#pragma once

#include <gtest/gtest.h>
#include <sys/wait.h>
#include <unistd.h>

#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <sstream>
#include <string>
#include <vector>

namespace sliderlab::testing {

namespace fs = std::filesystem;

struct CommandResult {
  int exit_code = -1;
  std::string out;
  std::string err;
};

// ASan keeps freed blocks in its quarantine (up to 256 MB), so a child's peak RSS grows
// with the number of its allocations, not with what it keeps: memory bounds are measured
// in the Release build
#if defined(__SANITIZE_ADDRESS__)
inline constexpr bool kPeakRssMeasurable = false;
#else
inline constexpr bool kPeakRssMeasurable = true;
#endif

inline std::string slurp(const fs::path& path) {
  std::ifstream in(path, std::ios::binary);
  std::stringstream buffer;
  buffer << in.rdbuf();
  return buffer.str();
}

// text with every `from` replaced by `to`
inline std::string replace_all(std::string text, const std::string& from, const std::string& to) {
  for (size_t at = text.find(from); at != std::string::npos; at = text.find(from, at + to.size()))
    text.replace(at, from.size(), to);
  return text;
}

// A thesis scenario's text for a copy in another folder: its rig by absolute path and
// every `duration = ...` line set to the given seconds (shorter runs)
inline std::string relocated_thesis_scenario(const std::string& stem, const std::string& duration) {
  const std::string source = SLIDERLAB_SOURCE_DIR;
  std::istringstream lines(slurp(source + "/scenarios/thesis/" + stem + ".ini"));
  std::string text;
  for (std::string line; std::getline(lines, line);)
    text += (line.rfind("duration = ", 0) == 0 ? "duration = " + duration : line) + "\n";
  return replace_all(text, "rig = ../../models", "rig = " + source + "/models");
}

// starts `args` (args[0] the program) as a child and returns its pid, for tests that
// signal it or read its rusage
inline pid_t spawn(std::vector<std::string> args) {
  std::vector<char*> argv;
  argv.reserve(args.size() + 1);
  for (std::string& a : args) argv.push_back(a.data());
  argv.push_back(nullptr);
  const pid_t child = ::fork();
  if (child == 0) {
    ::execv(argv[0], argv.data());
    ::_exit(127);
  }
  return child;
}

class CommandTest : public ::testing::Test {
 protected:
  void SetUp() override {
    dir_ =
        fs::temp_directory_path() /
        ("sliderlab_" +
         std::string(::testing::UnitTest::GetInstance()->current_test_info()->test_suite_name()) +
         "_" + ::testing::UnitTest::GetInstance()->current_test_info()->name() + "_" +
         std::to_string(::getpid()));
    fs::remove_all(dir_);
    fs::create_directories(dir_);
  }
  void TearDown() override { fs::remove_all(dir_); }

  // runs `sliderlab ARGS` from the source folder, capturing both streams
  CommandResult sliderlab(const std::string& args) {
    const std::string command = "cd '" + SLIDERLAB_SOURCE_DIR + "' && '" + SLIDERLAB_BINARY + "' " +
                                args + " >'" + (dir_ / "stdout").string() + "' 2>'" +
                                (dir_ / "stderr").string() + "'";
    const int status = std::system(command.c_str());
    return {WIFEXITED(status) ? WEXITSTATUS(status) : -1, slurp(dir_ / "stdout"),
            slurp(dir_ / "stderr")};
  }
  fs::path write(const std::string& name, const std::string& text) {
    std::ofstream(dir_ / name) << text;
    return dir_ / name;
  }
  fs::path dir_;
};

}  // namespace sliderlab::testing
