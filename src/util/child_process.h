// A program run as a child process from an argument vector (never through a shell), with a
// pipe on its standard input:
//
//   write(bytes) -> [pipe] -> child stdin        child stdout, stderr -> ours, or a file
//
// One PATH lookup for every caller, then posix_spawn of the path it found. Both pipe ends
// are O_CLOEXEC, so a child another thread starts never holds our write end open (its
// reader would then never see end of file). write() blocks SIGPIPE on the writing thread
// alone and consumes one raised meanwhile, so a child that stops reading gives EPIPE
// instead of killing the process, and no other thread's signal handling changes. Children
// not yet reaped are listed in a fixed table that a signal handler can act on.
#pragma once

#include <sys/types.h>

#include <cstddef>
#include <filesystem>
#include <optional>
#include <string>
#include <system_error>
#include <vector>

namespace sliderlab::util {

// The executable regular file `name` resolves to on PATH (an empty entry is the current
// folder), or nullopt. A name holding '/' is not looked up: it is itself, if executable.
std::optional<std::filesystem::path> find_program(const std::string& name);

struct ChildOptions {
  // where the child's stdout and stderr go: empty keeps ours; otherwise the file is opened
  // write-only, created and truncated ("/dev/null" discards)
  std::filesystem::path stdout_path = {};
  std::filesystem::path stderr_path = {};
  int stdin_pipe_bytes = 0;  // pipe capacity to ask for (Linux F_SETPIPE_SZ), bytes; 0: default
  // the child leads a new process group, so a terminal's ^C reaches only us (who pass it on)
  bool own_process_group = false;
  // NAME=VALUE entries for the child's environment: ours, with these added or replacing
  std::vector<std::string> environment = {};
};

class ChildProcess {
 public:
  // Starts argv[0], resolved by find_program, with arguments argv. Throws std::runtime_error
  // "<program>: not found on PATH" or "<program>: cannot start: <reason>".
  explicit ChildProcess(const std::vector<std::string>& argv, const ChildOptions& options = {});
  // Unless waited for: closes the child's input, kills it (SIGKILL) and reaps it.
  ~ChildProcess();
  ChildProcess(const ChildProcess&) = delete;
  ChildProcess& operator=(const ChildProcess&) = delete;

  // Writes all `bytes` of data to the child's stdin. Returns what stopped it (EPIPE once the
  // child has stopped reading or exited), or no error. Never raises SIGPIPE.
  std::error_code write(const void* data, std::size_t bytes);
  // Closes the child's stdin and waits for it to end. Returns its exit status, or 128 + the
  // number of the signal that ended it. Throws std::runtime_error if it cannot be reaped,
  // and util::Interrupted after ending and reaping the child once a stop was asked for
  // (SIGTERM, then SIGKILL if it has not ended within 2 s).
  int wait();

  pid_t pid() const { return pid_; }  // -1 once reaped

 private:
  void close_input();

  std::string program_;
  pid_t pid_ = -1;
  int input_ = -1;  // write end of the child's stdin
  int slot_ = -1;   // its entry in the live-children table
};

// Sends signal_number to every child not yet reaped, then reaps them, killing (SIGKILL) any
// that has not ended within 2 s: a child may ignore the signal (ffmpeg reading an open,
// empty pipe does). Async-signal-safe (kill, waitpid and nanosleep over a fixed table), for
// a handler that goes on to end the process.
void terminate_live_children(int signal_number) noexcept;
// How many children are running or unreaped (at most 64 at once).
int live_child_count() noexcept;

}  // namespace sliderlab::util
