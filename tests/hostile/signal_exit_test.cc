// SIGINT and SIGTERM sent to the real sliderlab mid-run: it exits 128 + signal, removes its
// temporaries, leaves the output folder as it was, and leaves no child (gnuplot, ffmpeg)
// running: no process with the test's unique folder on its command line survives it.
#include <fcntl.h>
#include <gtest/gtest.h>
#include <signal.h>
#include <spawn.h>
#include <sys/wait.h>
#include <unistd.h>

#include <chrono>
#include <filesystem>
#include <fstream>
#include <functional>
#include <string>
#include <thread>
#include <vector>

#include "process_table.h"

extern char** environ;

namespace sliderlab {
namespace {

namespace fs = std::filesystem;
using Clock = std::chrono::steady_clock;
using namespace std::chrono_literals;
using testing::children_named;
using testing::processes_naming;

const std::string kScenario = SLIDERLAB_SOURCE_DIR + "/scenarios/thesis/4_1_step.ini";

bool any_path_holds(const fs::path& root, const std::string& part) {
  if (!fs::exists(root)) return false;
  for (const fs::directory_entry& entry : fs::recursive_directory_iterator(root))
    if (entry.path().filename().string().find(part) != std::string::npos) return true;
  return false;
}

class SignalExit : public ::testing::Test {
 protected:
  void SetUp() override {
    dir_ = fs::temp_directory_path() /
           ("sliderlab_signal_" + std::to_string(getpid()) + "_" +
            ::testing::UnitTest::GetInstance()->current_test_info()->name());
    fs::remove_all(dir_);
    fs::create_directories(dir_);
  }
  // a test that failed half-way leaves no run behind to disturb the next one
  void TearDown() override {
    for (const pid_t pid : started_)
      if (::waitpid(pid, nullptr, WNOHANG) == 0) {
        ::kill(pid, SIGKILL);
        ::waitpid(pid, nullptr, 0);
      }
    fs::remove_all(dir_);
  }

  pid_t start(const std::vector<std::string>& words) {
    std::vector<std::string> argv = {SLIDERLAB_BINARY};
    argv.insert(argv.end(), words.begin(), words.end());
    std::vector<char*> args;
    for (std::string& a : argv) args.push_back(a.data());
    args.push_back(nullptr);
    posix_spawn_file_actions_t actions;
    posix_spawn_file_actions_init(&actions);
    posix_spawn_file_actions_addopen(&actions, STDOUT_FILENO, "/dev/null", O_WRONLY, 0);
    const std::string err = (dir_ / "stderr.txt").string();
    posix_spawn_file_actions_addopen(&actions, STDERR_FILENO, err.c_str(),
                                     O_WRONLY | O_CREAT | O_TRUNC, 0644);
    pid_t pid = -1;
    EXPECT_EQ(posix_spawn(&pid, args[0], &actions, nullptr, args.data(), environ), 0);
    posix_spawn_file_actions_destroy(&actions);
    started_.push_back(pid);
    return pid;
  }

  // waits up to `limit` for `ready`; false if the process ended first or time ran out
  static bool wait_for(pid_t pid, const std::function<bool()>& ready, std::chrono::seconds limit) {
    const Clock::time_point end = Clock::now() + limit;
    while (Clock::now() < end) {
      if (ready()) return true;
      int status = 0;
      if (waitpid(pid, &status, WNOHANG) == pid) return false;
      std::this_thread::sleep_for(20ms);
    }
    return false;
  }

  // the exit code after sending signal_number; -1 if it did not exit by itself in time
  static int stop(pid_t pid, int signal_number) {
    kill(pid, signal_number);
    const Clock::time_point end = Clock::now() + 60s;
    int status = 0;
    while (waitpid(pid, &status, WNOHANG) == 0) {
      if (Clock::now() > end) {
        kill(pid, SIGKILL);
        waitpid(pid, &status, 0);
        return -1;
      }
      std::this_thread::sleep_for(10ms);
    }
    return WIFEXITED(status) ? WEXITSTATUS(status) : 1000 + WTERMSIG(status);
  }

  // a child of the command with `program` in its command line and our folder in it
  std::function<bool()> child_running(const std::string& program) const {
    return [this, program] {
      for (const std::string& p : processes_naming(dir_.string()))
        if (p.find(program) != std::string::npos) return true;
      return false;
    };
  }

  void expect_nothing_left(const fs::path& out) {
    EXPECT_FALSE(fs::exists(out)) << out << " should be as before: absent";
    EXPECT_FALSE(any_path_holds(dir_, ".partial")) << "a temporary is left";
    for (const std::string& p : processes_naming(dir_.string()))
      ADD_FAILURE() << "still running: " << p;
    std::ifstream err(dir_ / "stderr.txt");
    std::string line;
    std::getline(err, line);
    EXPECT_NE(line.find("sliderlab"), std::string::npos) << line;
  }

  fs::path dir_;
  std::vector<pid_t> started_;
};

TEST_F(SignalExit, SigintStopsARunAtTheNextTick) {
  const fs::path out = dir_ / "run";
  const pid_t pid = start(
      {"run", kScenario, "--scenario.duration=2000", "--no-plot", "-q", "--out", out.string()});
  std::this_thread::sleep_for(2s);
  EXPECT_EQ(stop(pid, SIGINT), 130);
  expect_nothing_left(out);
}

// two cases of 4000 s at 1 kHz: about 8 s of work on a quiet machine, well past the stop
TEST_F(SignalExit, SigtermStopsACheckWithNothingWritten) {
  const fs::path scenario = dir_ / "long.ini";
  std::ofstream(scenario) << "[scenario]\nrig = " << SLIDERLAB_SOURCE_DIR
                          << "/models/thesis_rig.ini\nduration = 4000\n[case a]\n"
                             "observer.k = 4\n[case b]\nobserver.k = 5\n[claim c]\n"
                             "ref = 4.1\nexpr = a.iae > b.iae\n"
                             "expect = holds\n";
  const fs::path out = dir_ / "chk", json = dir_ / "check.json";
  const pid_t pid =
      start({"check", scenario.string(), "-q", "--json", json.string(), "--out", out.string()});
  std::this_thread::sleep_for(2s);
  EXPECT_EQ(stop(pid, SIGTERM), 143);
  expect_nothing_left(out);
  EXPECT_FALSE(fs::exists(json));
}

TEST_F(SignalExit, SigtermStopsACompare) {
  const fs::path out = dir_ / "cmp";
  const pid_t pid = start(
      {"compare", kScenario, "--scenario.duration=1000", "--no-plot", "-q", "--out", out.string()});
  std::this_thread::sleep_for(2s);
  EXPECT_EQ(stop(pid, SIGTERM), 143);
  expect_nothing_left(out);
}

// gnuplot starts while the run simulates (its start-up overlaps the physics), so a long
// run is stopped with its gnuplot child alive; that child must end with it
TEST_F(SignalExit, SigtermEndsAndReapsGnuplot) {
  const fs::path out = dir_ / "plotted";
  const pid_t pid =
      start({"run", kScenario, "--scenario.duration=4000", "-q", "--out", out.string()});
  std::vector<pid_t> gnuplot;
  ASSERT_TRUE(wait_for(
      pid, [&] { return !(gnuplot = children_named(pid, "gnuplot")).empty(); }, 120s))
      << "gnuplot never ran";
  EXPECT_EQ(stop(pid, SIGTERM), 143);
  expect_nothing_left(out);
  std::this_thread::sleep_for(200ms);  // an orphan would be adopted and still be listed
  for (const pid_t child : gnuplot)
    EXPECT_NE(kill(child, 0), 0) << "gnuplot " << child << " outlived sliderlab";
}

TEST_F(SignalExit, SigintStopsARenderAndItsFfmpeg) {
  const fs::path run = dir_ / "run";
  ASSERT_EQ(std::system((SLIDERLAB_BINARY + " run " + kScenario +
                         " --scenario.duration=60 --no-plot -q --out " + run.string())
                            .c_str()),
            0);
  const pid_t pid = start(
      {"render", run.string(), "--no-png", "--width", "640", "--height", "360", "--fps", "30"});
  ASSERT_TRUE(wait_for(pid, child_running("ffmpeg"), 60s)) << "ffmpeg never ran";
  std::this_thread::sleep_for(500ms);  // frames on their way through the writer threads
  EXPECT_EQ(stop(pid, SIGINT), 130);
  expect_nothing_left(run / "render");
  EXPECT_TRUE(fs::exists(run / "trace.csv"));
}

}  // namespace
}  // namespace sliderlab
