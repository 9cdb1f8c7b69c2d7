// sliderlab as a child process the test can watch, signal and measure: started directly
// (no shell between, so a signal and wait4's resource usage reach sliderlab itself).
#pragma once

#include <fcntl.h>
#include <spawn.h>
#include <sys/resource.h>
#include <sys/wait.h>

#include <chrono>
#include <filesystem>
#include <fstream>
#include <string>
#include <thread>
#include <vector>

extern char** environ;

namespace sliderlab::testing {

struct Child {
  pid_t pid = -1;
  int status = 0;
  long max_rss_kb = 0;  // peak resident set, from wait4

  // starts `sliderlab args...` in the source folder, its output discarded
  static Child start(const std::vector<std::string>& args) {
    std::vector<std::string> words = {SLIDERLAB_BINARY};
    words.insert(words.end(), args.begin(), args.end());
    std::vector<char*> argv;
    for (std::string& word : words) argv.push_back(word.data());
    argv.push_back(nullptr);
    posix_spawn_file_actions_t actions;
    posix_spawn_file_actions_init(&actions);
    posix_spawn_file_actions_addopen(&actions, 1, "/dev/null", O_WRONLY, 0);
    posix_spawn_file_actions_addopen(&actions, 2, "/dev/null", O_WRONLY, 0);
    const std::filesystem::path here = std::filesystem::current_path();
    std::filesystem::current_path(SLIDERLAB_SOURCE_DIR);
    Child child;
    if (posix_spawn(&child.pid, argv[0], &actions, nullptr, argv.data(), environ) != 0)
      child.pid = -1;
    std::filesystem::current_path(here);
    posix_spawn_file_actions_destroy(&actions);
    return child;
  }
  // waits for the end; returns the exit code, or 128 + the signal that ended it
  int wait() {
    rusage usage{};
    if (wait4(pid, &status, 0, &usage) != pid) return -1;
    max_rss_kb = usage.ru_maxrss;
    return WIFEXITED(status) ? WEXITSTATUS(status) : 128 + WTERMSIG(status);
  }
  bool killed_by_signal() const { return WIFSIGNALED(status); }
};

// The number of whole lines in a file (0 when it is not there).
inline size_t line_count(const std::filesystem::path& path) {
  std::ifstream in(path, std::ios::binary);
  size_t lines = 0;
  for (char c; in.get(c);) lines += c == '\n';
  return lines;
}

// Polls until the file holds at least `lines` whole lines or the time is up.
inline bool wait_for_lines(const std::filesystem::path& path, size_t lines,
                           std::chrono::seconds limit) {
  const auto end = std::chrono::steady_clock::now() + limit;
  while (std::chrono::steady_clock::now() < end) {
    if (line_count(path) >= lines) return true;
    std::this_thread::sleep_for(std::chrono::milliseconds(2));
  }
  return false;
}

}  // namespace sliderlab::testing
