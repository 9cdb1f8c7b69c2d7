// The processes of this machine as /proc lists them, for tests that check what a stopped
// command left running. A process may end while it is being read: its files then read
// as empty (an error reading /proc/PID/... is not a failure of the test).
#pragma once

#include <sys/types.h>
#include <unistd.h>

#include <filesystem>
#include <fstream>
#include <sstream>
#include <string>
#include <vector>

namespace sliderlab::testing {

// what is left to read of an open /proc file; "" once the process behind it has gone
// (streaming the buffer catches the read error that gives, where an istreambuf_iterator
// would throw it)
inline std::string read_rest(std::ifstream& in) {
  std::ostringstream text;
  if (in) text << in.rdbuf();
  return text.str();
}

inline std::string read_proc_file(const std::filesystem::path& path) {
  std::ifstream in(path, std::ios::binary);
  return read_rest(in);
}

// the pids of the processes now listed in /proc, this one left out
inline std::vector<pid_t> other_pids() {
  std::vector<pid_t> pids;
  std::error_code error;
  for (const auto& entry : std::filesystem::directory_iterator("/proc", error)) {
    const std::string name = entry.path().filename().string();
    if (name.empty() || name.find_first_not_of("0123456789") != std::string::npos) continue;
    const pid_t pid = std::stoi(name);
    if (pid != ::getpid()) pids.push_back(pid);
  }
  return pids;
}

// "PID: command line" of every other process whose command line holds `token`
inline std::vector<std::string> processes_naming(const std::string& token) {
  std::vector<std::string> found;
  for (const pid_t pid : other_pids()) {
    std::string line = read_proc_file("/proc/" + std::to_string(pid) + "/cmdline");
    for (char& c : line)
      if (c == '\0') c = ' ';
    if (line.find(token) != std::string::npos) found.push_back(std::to_string(pid) + ": " + line);
  }
  return found;
}

// the pids of parent's children whose program name (comm) is `program`
inline std::vector<pid_t> children_named(pid_t parent, const std::string& program) {
  std::vector<pid_t> found;
  for (const pid_t pid : other_pids()) {
    const std::string stat = read_proc_file("/proc/" + std::to_string(pid) + "/stat");
    // "pid (comm) state ppid ...": comm may hold spaces, so read around its parentheses
    const size_t open = stat.find('('), close = stat.rfind(')');
    if (open == std::string::npos || close == std::string::npos || close < open) continue;
    std::istringstream rest(stat.substr(close + 1));
    std::string state;
    pid_t ppid = 0;
    rest >> state >> ppid;
    if (ppid == parent && stat.substr(open + 1, close - open - 1) == program) found.push_back(pid);
  }
  return found;
}

}  // namespace sliderlab::testing
