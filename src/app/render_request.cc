#include "app/render_request.h"

#include <poll.h>
#include <signal.h>
#include <sys/syscall.h>
#include <sys/wait.h>
#include <unistd.h>

#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <fstream>
#include <iostream>
#include <sstream>
#include <stdexcept>

#include "app/input_error.h"
#include "util/child_process.h"
#include "util/decimal.h"
#include "util/interrupt.h"

namespace sliderlab::app {
namespace fs = std::filesystem;

namespace {

constexpr const char* kRenderExecutable = "sliderlab-render";
constexpr const char* kLanesPrefix = "sliderlab lanes: ";

bool has_ended(pid_t pid) {
  siginfo_t info{};
  return ::waitid(P_PID, static_cast<id_t>(pid), &info, WEXITED | WNOHANG | WNOWAIT) == 0 &&
         info.si_pid == pid;
}

// Waits for the child's end, passing a stop request we receive on to it once; returns its
// exit status (128 + signal when a signal ended it).
int wait_passing_on_stops(util::ChildProcess& child) {
  // a pidfd wakes the poll as the child ends; without one (old kernels) the timeout does
  const int pidfd = static_cast<int>(::syscall(SYS_pidfd_open, child.pid(), 0));
  bool passed_on = false;
  while (!has_ended(child.pid())) {
    if (!passed_on && util::interrupt_signal() != 0) {
      ::kill(child.pid(), util::interrupt_signal());
      passed_on = true;
    }
    pollfd ended{pidfd, POLLIN, 0};
    ::poll(&ended, 1, 100);  // a signal cuts it short: poll is never restarted
  }
  if (pidfd >= 0) ::close(pidfd);
  return child.wait();
}

util::ChildOptions own_group(util::ChildOptions options = {}) {
  options.own_process_group = true;
  return options;
}

// What we printed must come out before anything the child prints.
void flush_ours() {
  std::cout.flush();
  std::fflush(stdout);
}

// A file for the child's stderr, removed with this.
class ScratchFile {
 public:
  ScratchFile() {
    std::string name = (fs::temp_directory_path() / "sliderlab-render-XXXXXX").string();
    const int fd = ::mkstemp(name.data());
    if (fd < 0) throw std::runtime_error(name + ": cannot create a temporary file");
    ::close(fd);
    path_ = name;
  }
  ~ScratchFile() {
    std::error_code ignored;
    fs::remove(path_, ignored);
  }
  ScratchFile(const ScratchFile&) = delete;
  ScratchFile& operator=(const ScratchFile&) = delete;
  const fs::path& path() const { return path_; }

 private:
  fs::path path_;
};

std::string read_all(const fs::path& path) {
  std::ifstream in(path, std::ios::binary);
  std::stringstream text;
  text << in.rdbuf();
  return text.str();
}

// The one-line message of the child's guarded entry, without its prefix; else all it said.
std::string child_message(const std::string& err) {
  const size_t at = err.rfind(kLanesPrefix);
  std::string message = at == std::string::npos ? err : err.substr(at + std::strlen(kLanesPrefix));
  while (!message.empty() && (message.back() == '\n' || message.back() == ' ')) message.pop_back();
  return message;
}

// Rethrows the child's failure as the exception it was in the child.
[[noreturn]] void throw_child_failure(int status, const std::string& err) {
  const std::string message = child_message(err);
  if (status == 128 + SIGINT || status == 128 + SIGTERM) throw util::Interrupted(status - 128);
  if (status == 2) throw InputError(message);
  if (status > 128)
    throw std::runtime_error(std::string(kRenderExecutable) + ": ended by signal " +
                             std::to_string(status - 128) + (message.empty() ? "" : ": ") +
                             message);
  throw std::runtime_error(message.empty()
                               ? std::string(kRenderExecutable) + " failed with exit status " +
                                     std::to_string(status)
                               : message);
}

std::string option(const char* name, const std::string& value) {
  return std::string("--") + name + "=" + value;
}

std::string option(const char* name, double value) {
  return option(name, util::shortest_decimal(value));
}

}  // namespace

fs::path render_executable() {
  std::error_code error;
  const fs::path self = fs::read_symlink("/proc/self/exe", error);
  fs::path beside = (error ? fs::path(".") : self.parent_path()) / kRenderExecutable;
  if (!util::find_program(beside.string()))
    throw std::runtime_error(beside.string() +
                             ": not found; rendering needs the sliderlab-render executable "
                             "beside sliderlab");
  return beside;
}

int run_render_command(const std::vector<std::string>& args) {
  std::vector<std::string> argv = {render_executable().string(), "render"};
  argv.insert(argv.end(), args.begin(), args.end());
  flush_ours();
  util::ChildProcess child(argv, own_group());
  return wait_passing_on_stops(child);
}

RenderOutcome render_lanes(const RenderRequest& request, bool quiet) {
  const render::RenderOptions& options = request.options;
  std::vector<std::string> argv = {render_executable().string(),
                                   "lanes",
                                   option("out", options.out_dir.string()),
                                   option("width", std::to_string(options.width)),
                                   option("height", std::to_string(options.height)),
                                   option("fps", options.fps),
                                   option("speed", options.speed),
                                   option("start", options.start),
                                   option("end", options.end),
                                   option("preset", options.video_preset)};
  if (!options.png) argv.push_back("--no-png");
  if (!options.video) argv.push_back("--no-video");
  if (quiet) argv.push_back("--quiet");
  for (const RenderLane& lane : request.lanes) {
    argv.push_back(option("lane", lane.label));
    argv.push_back(option("dir", lane.dir.string()));
  }
  const ScratchFile out, err;
  util::ChildOptions child_options;
  child_options.stdout_path = out.path();
  child_options.stderr_path = err.path();
  int status = 0;
  {
    util::ChildProcess child(argv, own_group(child_options));
    status = wait_passing_on_stops(child);
  }
  RenderOutcome outcome{read_all(out.path()), read_all(err.path())};
  if (status != 0) throw_child_failure(status, outcome.warnings);
  return outcome;
}

}  // namespace sliderlab::app
