// The /proc reading the signal tests rely on: a process that ends while its files are read
// must not throw out of the test (it once failed a CI run, and left its run going).
#include "process_table.h"

#include <gtest/gtest.h>
#include <signal.h>
#include <spawn.h>
#include <sys/wait.h>

#include <algorithm>
#include <chrono>
#include <iterator>
#include <stdexcept>
#include <thread>

extern char** environ;

namespace sliderlab {
namespace {

pid_t spawn_sleeper() {
  char program[] = "/bin/sleep";
  char seconds[] = "60";
  char* argv[] = {program, seconds, nullptr};
  pid_t pid = -1;
  EXPECT_EQ(posix_spawn(&pid, program, nullptr, nullptr, argv, environ), 0);
  return pid;
}

TEST(ProcessTable, AFileOfAProcessThatEndedReadsAsEmptyWithoutThrowing) {
  const pid_t child = spawn_sleeper();
  const std::string stat = "/proc/" + std::to_string(child) + "/stat";
  std::ifstream by_iterator(stat, std::ios::binary), by_buffer(stat, std::ios::binary);
  ASSERT_TRUE(by_iterator && by_buffer);
  ASSERT_EQ(::kill(child, SIGKILL), 0);
  ASSERT_EQ(::waitpid(child, nullptr, 0), child);
  // the failure guarded against: reading the vanished process's file as a range throws
  EXPECT_THROW(
      std::string(std::istreambuf_iterator<char>(by_iterator), std::istreambuf_iterator<char>()),
      std::ios_base::failure);
  EXPECT_EQ(testing::read_rest(by_buffer), "");
}

// posix_spawn returns once the child's exec has begun, a moment before its command line
// reads back: the table is polled, as the signal tests poll it
TEST(ProcessTable, FindsALiveChildByProgramAndCommandLine) {
  const pid_t child = spawn_sleeper();
  const auto listed = [child] {
    bool by_program = false, by_command_line = false;
    for (const pid_t pid : testing::children_named(::getpid(), "sleep"))
      by_program = by_program || pid == child;
    for (const std::string& p : testing::processes_naming("/bin/sleep 60"))
      by_command_line = by_command_line || p.rfind(std::to_string(child) + ": ", 0) == 0;
    return by_program && by_command_line;
  };
  const auto until = std::chrono::steady_clock::now() + std::chrono::seconds(10);
  while (!listed() && std::chrono::steady_clock::now() < until)
    std::this_thread::sleep_for(std::chrono::milliseconds(1));
  EXPECT_TRUE(listed());
  ::kill(child, SIGKILL);
  ::waitpid(child, nullptr, 0);
  const std::vector<pid_t> after = testing::children_named(::getpid(), "sleep");
  EXPECT_EQ(std::find(after.begin(), after.end(), child), after.end());
}

}  // namespace
}  // namespace sliderlab
