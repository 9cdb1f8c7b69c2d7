// Child processes: one PATH lookup, spawn and reap, a dead reader that gives an error
// instead of SIGPIPE (with the signal state of the process left as it was), pipes that no
// other child inherits, and the table of live children a signal handler can stop.
#include "util/child_process.h"

#include <gtest/gtest.h>
#include <signal.h>
#include <sys/stat.h>
#include <sys/wait.h>
#include <unistd.h>

#include <cerrno>
#include <chrono>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <optional>
#include <sstream>
#include <stdexcept>
#include <string>
#include <vector>

namespace sliderlab::util {
namespace {

namespace fs = std::filesystem;
using Clock = std::chrono::steady_clock;

// far above the milliseconds these children need, far below the sleeps they must not wait out
constexpr auto kPromptly = std::chrono::seconds(5);

// PATH set for one scope
class PathFor {
 public:
  explicit PathFor(const std::string& path) : old_(std::getenv("PATH")) {
    ::setenv("PATH", path.c_str(), 1);
  }
  ~PathFor() {
    if (old_) ::setenv("PATH", old_->c_str(), 1);
  }
  PathFor(const PathFor&) = delete;
  PathFor& operator=(const PathFor&) = delete;

 private:
  std::optional<std::string> old_;
};

fs::path scratch(const std::string& name) {
  const fs::path dir =
      fs::temp_directory_path() / ("sliderlab_child_" + std::to_string(::getpid()) + "_" + name);
  fs::remove_all(dir);
  fs::create_directories(dir);
  return dir;
}

void write_script(const fs::path& path, const std::string& text, fs::perms perms) {
  std::ofstream(path) << text;
  fs::permissions(path, perms);
}

TEST(FindProgram, FindsTrueAndShOnPath) {
  for (const std::string name : {"true", "sh"}) {
    const auto found = find_program(name);
    ASSERT_TRUE(found) << name;
    EXPECT_EQ(found->filename(), name);
    EXPECT_TRUE(fs::is_regular_file(*found)) << *found;
    EXPECT_EQ(::access(found->c_str(), X_OK), 0) << *found;
  }
}

TEST(FindProgram, TakesTheFirstExecutableFileInPathOrder) {
  const fs::path dir = scratch("path_order");
  fs::create_directories(dir / "a" / "tool");  // a folder named like the program
  fs::create_directories(dir / "b");
  fs::create_directories(dir / "c");
  write_script(dir / "b" / "tool", "#!/bin/sh\n", fs::perms::owner_read);  // not executable
  write_script(dir / "c" / "tool", "#!/bin/sh\n", fs::perms::owner_all);
  {
    const PathFor path((dir / "a").string() + ":" + (dir / "b").string() + ":" +
                       (dir / "c").string());
    const auto found = find_program("tool");
    ASSERT_TRUE(found);
    EXPECT_EQ(*found, dir / "c" / "tool");
    EXPECT_FALSE(find_program("no-such-program-anywhere"));
  }
  fs::remove_all(dir);
}

TEST(FindProgram, ANameWithASlashIsNotLookedUp) {
  EXPECT_FALSE(find_program("./no-such-program-anywhere"));
  const auto sh = find_program("sh");
  ASSERT_TRUE(sh);
  EXPECT_EQ(find_program(sh->string()), *sh);
}

TEST(ChildProcess, AnAbsentProgramIsAClearError) {
  try {
    ChildProcess child({"no-such-program-anywhere"});
    FAIL() << "started a program that does not exist";
  } catch (const std::runtime_error& e) {
    EXPECT_EQ(std::string(e.what()), "no-such-program-anywhere: not found on PATH");
  }
  EXPECT_EQ(live_child_count(), 0);
}

TEST(ChildProcess, ReturnsTheExitStatus) {
  ChildProcess ok({"true"});
  EXPECT_EQ(ok.wait(), 0);
  EXPECT_EQ(ok.pid(), -1);
  ChildProcess three({"sh", "-c", "exit 3"});
  EXPECT_EQ(three.wait(), 3);
  ChildProcess killed({"sh", "-c", "kill -TERM $$"});
  EXPECT_EQ(killed.wait(), 128 + SIGTERM);
}

TEST(ChildProcess, FeedsStandardInputAndRedirectsOutput) {
  const fs::path dir = scratch("stdin");
  std::string text;
  for (int i = 0; i < 20'000; ++i) text += std::to_string(i) + "\n";  // more than a pipe holds
  ChildProcess child({"sh", "-c", "cat; echo done >&2"},
                     {.stdout_path = dir / "out.txt", .stderr_path = dir / "err.txt"});
  EXPECT_FALSE(child.write(text.data(), text.size()));
  EXPECT_EQ(child.wait(), 0);
  std::stringstream out, err;
  out << std::ifstream(dir / "out.txt").rdbuf();
  err << std::ifstream(dir / "err.txt").rdbuf();
  EXPECT_EQ(out.str(), text);
  EXPECT_EQ(err.str(), "done\n");
  fs::remove_all(dir);
}

TEST(ChildProcess, OwnProcessGroupPutsTheChildInAGroupOfItsOwn) {
  const fs::path dir = scratch("group");
  // the shell prints its process group id: its own pid when it leads a group, else ours
  ChildProcess leader({"sh", "-c", "cut -d' ' -f5 /proc/$$/stat"},
                      {.stdout_path = dir / "leader.txt", .own_process_group = true});
  const pid_t leader_pid = leader.pid();
  ASSERT_EQ(leader.wait(), 0);
  ChildProcess member({"sh", "-c", "cut -d' ' -f5 /proc/$$/stat"},
                      {.stdout_path = dir / "member.txt"});
  ASSERT_EQ(member.wait(), 0);
  const auto group_in = [&](const char* name) {
    std::ifstream in(dir / name);
    long group = -1;
    in >> group;
    return static_cast<pid_t>(group);
  };
  EXPECT_EQ(group_in("leader.txt"), leader_pid);
  EXPECT_EQ(group_in("member.txt"), ::getpgrp());
  fs::remove_all(dir);
}

TEST(ChildProcess, EnvironmentEntriesAreAddedOrReplaceOurs) {
  const fs::path dir = scratch("environment");
  const PathFor path("/usr/local/bin:/usr/bin:/bin");
  ChildProcess child(
      {"sh", "-c", "echo \"$SLIDERLAB_ADDED|$HOME|$PATH|$(env | grep -c ^HOME=)\""},
      {.stdout_path = dir / "out.txt", .environment = {"SLIDERLAB_ADDED=1", "HOME=/elsewhere"}});
  ASSERT_EQ(child.wait(), 0);
  std::stringstream out;
  out << std::ifstream(dir / "out.txt").rdbuf();
  // added, replaced (one HOME left), and the rest of ours kept
  EXPECT_EQ(out.str(), "1|/elsewhere|/usr/local/bin:/usr/bin:/bin|1\n");
  fs::remove_all(dir);
}

TEST(ChildProcess, WritingToAnExitedChildReportsEpipeWithoutSigpipe) {
  ChildProcess child({"true"});
  // wait for the exit without reaping, so the pipe has no reader left
  siginfo_t info{};
  ASSERT_EQ(::waitid(P_PID, static_cast<id_t>(child.pid()), &info, WEXITED | WNOWAIT), 0);
  const std::string frame(1 << 20, 'x');
  // were SIGPIPE raised, its default action would end this test binary here
  const std::error_code error = child.write(frame.data(), frame.size());
  EXPECT_EQ(error, std::errc::broken_pipe) << error.message();
  EXPECT_EQ(child.wait(), 0);

  // the signal state of the process is as it was: not pending, not blocked, default action
  sigset_t pending, blocked;
  sigpending(&pending);
  pthread_sigmask(SIG_BLOCK, nullptr, &blocked);
  EXPECT_EQ(sigismember(&pending, SIGPIPE), 0);
  EXPECT_EQ(sigismember(&blocked, SIGPIPE), 0);
  struct sigaction action {};
  ::sigaction(SIGPIPE, nullptr, &action);
  EXPECT_EQ(action.sa_handler, SIG_DFL);
}

TEST(ChildProcess, NoChildInheritsAnotherChildsPipe) {
  // cat ends at end of input, which only comes if sleep did not inherit cat's write end
  ChildProcess cat({"cat"}, {.stdout_path = "/dev/null"});
  ChildProcess sleeper({"sleep", "30"});
  const auto start = Clock::now();
  EXPECT_EQ(cat.wait(), 0);
  EXPECT_LT(Clock::now() - start, kPromptly);
}

TEST(ChildProcess, TheDestructorStopsAndReapsARunningChild) {
  pid_t pid = -1;
  const auto start = Clock::now();
  {
    ChildProcess sleeper({"sleep", "30"});
    pid = sleeper.pid();
    EXPECT_EQ(live_child_count(), 1);
  }
  EXPECT_LT(Clock::now() - start, kPromptly);
  EXPECT_EQ(live_child_count(), 0);
  // reaped: no child of ours has that pid any more
  EXPECT_EQ(::waitpid(pid, nullptr, WNOHANG), -1);
  EXPECT_EQ(errno, ECHILD);
}

TEST(ChildProcess, ASignalHandlerCanStopEveryLiveChild) {
  ChildProcess first({"sleep", "30"});
  ChildProcess second({"sleep", "30"});
  EXPECT_EQ(live_child_count(), 2);
  const auto start = Clock::now();
  terminate_live_children(SIGTERM);
  EXPECT_LT(Clock::now() - start, kPromptly);
  EXPECT_EQ(live_child_count(), 0);
  EXPECT_EQ(::waitpid(first.pid(), nullptr, WNOHANG), -1);  // already reaped
  EXPECT_THROW(second.wait(), std::runtime_error);          // nothing left to wait for
}

}  // namespace
}  // namespace sliderlab::util
