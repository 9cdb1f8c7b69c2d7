#include "util/child_process.h"

#include <fcntl.h>
#include <pthread.h>
#include <signal.h>
#include <spawn.h>
#include <sys/stat.h>
#include <sys/wait.h>
#include <time.h>
#include <unistd.h>

#include <algorithm>
#include <atomic>
#include <cerrno>
#include <chrono>
#include <cstdlib>
#include <cstring>
#include <stdexcept>
#include <string_view>
#include <thread>

#include "util/interrupt.h"

extern char** environ;

namespace sliderlab::util {
namespace {

// The live-children table: 0 marks a free entry, kReserved one whose spawn is under way.
constexpr int kMaxLiveChildren = 64;
constexpr pid_t kReserved = -1;
std::atomic<pid_t> live_children[kMaxLiveChildren];
static_assert(std::atomic<pid_t>::is_always_lock_free, "the table is read from signal handlers");

int reserve_slot() {
  for (int i = 0; i < kMaxLiveChildren; ++i) {
    pid_t expected = 0;
    if (live_children[i].compare_exchange_strong(expected, kReserved)) return i;
  }
  throw std::runtime_error("too many child processes at once (at most 64)");
}

// Frees the entry; false when a signal handler claimed the child first.
bool release_slot(int slot) {
  return slot >= 0 && live_children[slot].exchange(0) != 0;
}

bool is_executable_file(const std::filesystem::path& candidate) {
  struct stat status {};
  return ::stat(candidate.c_str(), &status) == 0 && S_ISREG(status.st_mode) &&
         ::access(candidate.c_str(), X_OK) == 0;
}

// Blocks SIGPIPE on this thread while writing, so a dead reader gives EPIPE instead of
// killing the process; a SIGPIPE raised meanwhile is consumed before unblocking (unless
// one was pending before, which is not ours to take).
class SigpipeGuard {
 public:
  SigpipeGuard() {
    sigemptyset(&sigpipe_);
    sigaddset(&sigpipe_, SIGPIPE);
    sigset_t pending;
    sigpending(&pending);
    was_pending_ = sigismember(&pending, SIGPIPE) == 1;
    pthread_sigmask(SIG_BLOCK, &sigpipe_, &previous_);
  }
  ~SigpipeGuard() {
    if (!was_pending_) {
      const timespec no_wait{0, 0};
      while (sigtimedwait(&sigpipe_, nullptr, &no_wait) == SIGPIPE) {
      }
    }
    pthread_sigmask(SIG_SETMASK, &previous_, nullptr);
  }
  SigpipeGuard(const SigpipeGuard&) = delete;
  SigpipeGuard& operator=(const SigpipeGuard&) = delete;

 private:
  sigset_t sigpipe_{};
  sigset_t previous_{};
  bool was_pending_ = false;
};

// How long a child asked to stop (SIGTERM) may take before it is killed (SIGKILL): ffmpeg
// blocked reading an open, empty pipe notes a SIGTERM and goes on waiting for input.
constexpr long kStopGraceNs = 2'000'000'000;
constexpr long kStopPollNs = 5'000'000;

// Reaps pid, sending SIGKILL if it has not ended within the grace; async-signal-safe
// (waitpid, nanosleep, kill).
void reap_within_grace(pid_t pid) noexcept {
  for (long waited = 0; waited < kStopGraceNs; waited += kStopPollNs) {
    const pid_t ended = ::waitpid(pid, nullptr, WNOHANG);
    if (ended == pid || (ended < 0 && errno != EINTR)) return;
    const timespec pause{0, kStopPollNs};
    ::nanosleep(&pause, nullptr);
  }
  ::kill(pid, SIGKILL);
  while (::waitpid(pid, nullptr, 0) < 0 && errno == EINTR) {
  }
}

int exit_status_of(int status) {
  if (WIFEXITED(status)) return WEXITSTATUS(status);
  if (WIFSIGNALED(status)) return 128 + WTERMSIG(status);
  return 128;
}

// Spawn settings: the child starts with no signal blocked and SIGPIPE at its default.
class SpawnSetup {
 public:
  SpawnSetup(int stdin_fd, const ChildOptions& options) {
    posix_spawn_file_actions_init(&actions_);
    posix_spawn_file_actions_adddup2(&actions_, stdin_fd, STDIN_FILENO);
    constexpr int kCreate = O_WRONLY | O_CREAT | O_TRUNC;
    if (!options.stdout_path.empty())
      posix_spawn_file_actions_addopen(&actions_, STDOUT_FILENO, options.stdout_path.c_str(),
                                       kCreate, 0644);
    if (!options.stderr_path.empty())
      posix_spawn_file_actions_addopen(&actions_, STDERR_FILENO, options.stderr_path.c_str(),
                                       kCreate, 0644);
    posix_spawnattr_init(&attributes_);
    sigset_t no_signals;
    sigemptyset(&no_signals);
    sigset_t sigpipe;
    sigemptyset(&sigpipe);
    sigaddset(&sigpipe, SIGPIPE);
    posix_spawnattr_setsigmask(&attributes_, &no_signals);
    posix_spawnattr_setsigdefault(&attributes_, &sigpipe);
    short flags = POSIX_SPAWN_SETSIGMASK | POSIX_SPAWN_SETSIGDEF;
    if (options.own_process_group) {
      posix_spawnattr_setpgroup(&attributes_, 0);
      flags |= POSIX_SPAWN_SETPGROUP;
    }
    posix_spawnattr_setflags(&attributes_, flags);
  }
  ~SpawnSetup() {
    posix_spawn_file_actions_destroy(&actions_);
    posix_spawnattr_destroy(&attributes_);
  }
  SpawnSetup(const SpawnSetup&) = delete;
  SpawnSetup& operator=(const SpawnSetup&) = delete;

  const posix_spawn_file_actions_t* actions() const { return &actions_; }
  const posix_spawnattr_t* attributes() const { return &attributes_; }

 private:
  posix_spawn_file_actions_t actions_{};
  posix_spawnattr_t attributes_{};
};

// Ours with the options' NAME=VALUE entries added or replacing; the strings outlive the spawn.
std::vector<char*> environment_for(const std::vector<std::string>& entries) {
  std::vector<char*> env;
  for (char** entry = environ; *entry; ++entry) {
    const std::string_view ours = *entry;
    bool replaced = false;
    for (const std::string& e : entries)
      replaced = replaced || ours.substr(0, ours.find('=') + 1) == e.substr(0, e.find('=') + 1);
    if (!replaced) env.push_back(*entry);
  }
  // execve's type is char* const[]; it does not write the strings
  for (const std::string& e : entries)
    env.push_back(const_cast<char*>(e.c_str()));  // NOLINT(cppcoreguidelines-pro-type-const-cast)
  env.push_back(nullptr);
  return env;
}

}  // namespace

std::optional<std::filesystem::path> find_program(const std::string& name) {
  if (name.empty()) return std::nullopt;
  if (name.find('/') != std::string::npos)
    return is_executable_file(name) ? std::optional<std::filesystem::path>(name) : std::nullopt;
  const char* path = std::getenv("PATH");
  if (!path) return std::nullopt;
  std::string_view rest = path;
  while (true) {
    const size_t colon = rest.find(':');
    const std::string_view folder = rest.substr(0, colon);
    const std::filesystem::path candidate =
        std::filesystem::path(folder.empty() ? "." : std::string(folder)) / name;
    if (is_executable_file(candidate)) return candidate;
    if (colon == std::string_view::npos) return std::nullopt;
    rest.remove_prefix(colon + 1);
  }
}

ChildProcess::ChildProcess(const std::vector<std::string>& argv, const ChildOptions& options)
    : program_(argv.empty() ? std::string() : argv.front()) {
  if (argv.empty()) throw std::invalid_argument("child process: empty argument vector");
  const std::optional<std::filesystem::path> executable = find_program(program_);
  if (!executable) throw std::runtime_error(program_ + ": not found on PATH");
  // posix_spawn takes char*: copies of the arguments give them without a cast
  std::vector<std::string> owned_args(argv);
  std::vector<char*> args;
  args.reserve(owned_args.size() + 1);
  for (std::string& arg : owned_args) args.push_back(arg.data());
  args.push_back(nullptr);

  int fds[2];
  if (::pipe2(fds, O_CLOEXEC) != 0)
    throw std::runtime_error(program_ + ": cannot start: pipe: " + std::strerror(errno));
  // a larger pipe lets more through per wake-up; the default still works
  if (options.stdin_pipe_bytes > 0) ::fcntl(fds[1], F_SETPIPE_SZ, options.stdin_pipe_bytes);
  int spawn_error = 0;
  try {
    slot_ = reserve_slot();
    const SpawnSetup setup(fds[0], options);
    std::vector<char*> env = environment_for(options.environment);
    spawn_error = ::posix_spawn(&pid_, executable->c_str(), setup.actions(), setup.attributes(),
                                args.data(), options.environment.empty() ? environ : env.data());
  } catch (...) {
    ::close(fds[0]);
    ::close(fds[1]);
    throw;
  }
  ::close(fds[0]);
  if (spawn_error != 0) {
    ::close(fds[1]);
    release_slot(slot_);
    pid_ = -1;
    throw std::runtime_error(program_ + ": cannot start: " + std::strerror(spawn_error));
  }
  live_children[slot_].store(pid_);
  input_ = fds[1];
}

ChildProcess::~ChildProcess() {
  close_input();
  // a child a signal handler has claimed is reaped already: its pid may be another's now
  if (pid_ <= 0 || !release_slot(slot_)) return;
  ::kill(pid_, SIGKILL);
  int status = 0;
  while (::waitpid(pid_, &status, 0) < 0 && errno == EINTR) {
  }
}

void ChildProcess::close_input() {
  if (input_ < 0) return;
  ::close(input_);
  input_ = -1;
}

std::error_code ChildProcess::write(const void* data, std::size_t bytes) {
  if (input_ < 0) return std::make_error_code(std::errc::bad_file_descriptor);
  const SigpipeGuard guard;
  const auto* next = static_cast<const char*>(data);
  while (bytes > 0) {
    const ssize_t written = ::write(input_, next, bytes);
    if (written < 0) {
      if (errno == EINTR) continue;
      return {errno, std::generic_category()};
    }
    next += written;
    bytes -= static_cast<std::size_t>(written);
  }
  return {};
}

int ChildProcess::wait() {
  close_input();
  if (pid_ <= 0) throw std::runtime_error(program_ + ": already reaped");
  const auto fail = [&](const char* why) {
    pid_ = -1;
    return std::runtime_error(program_ + ": " + why);
  };
  // wait for the end without reaping, so a handler can still stop it until then; polled,
  // so a stop request ends the child and the wait (signals restart a blocking wait)
  std::chrono::microseconds pause{100};
  while (true) {
    siginfo_t info{};
    if (::waitid(P_PID, static_cast<id_t>(pid_), &info, WEXITED | WNOWAIT | WNOHANG) != 0) {
      if (errno == EINTR) continue;
      throw fail(std::strerror(errno));
    }
    if (info.si_pid != 0) break;
    if (interrupt_signal() != 0) {
      if (release_slot(slot_)) {
        ::kill(pid_, SIGTERM);
        reap_within_grace(pid_);
      }
      pid_ = -1;
      throw_if_interrupted();
    }
    std::this_thread::sleep_for(pause);
    pause = std::min(2 * pause, std::chrono::microseconds(10000));
  }
  if (!release_slot(slot_)) throw fail("ended by a signal handler");
  int status = 0;
  while (::waitpid(pid_, &status, 0) < 0)
    if (errno != EINTR) throw fail(std::strerror(errno));
  pid_ = -1;
  return exit_status_of(status);
}

void terminate_live_children(int signal_number) noexcept {
  pid_t claimed[kMaxLiveChildren];
  int count = 0;
  for (std::atomic<pid_t>& entry : live_children) {
    pid_t pid = entry.load();
    if (pid > 0 && entry.compare_exchange_strong(pid, 0)) claimed[count++] = pid;
  }
  for (int i = 0; i < count; ++i) ::kill(claimed[i], signal_number);
  for (int i = 0; i < count; ++i) reap_within_grace(claimed[i]);
}

int live_child_count() noexcept {
  int count = 0;
  for (const std::atomic<pid_t>& entry : live_children) count += entry.load() > 0 ? 1 : 0;
  return count;
}

}  // namespace sliderlab::util
