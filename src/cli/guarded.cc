#include "cli/guarded.h"

#include <boost/program_options/errors.hpp>
#include <csignal>
#include <cstdio>
#include <iostream>
#include <new>

#include "cli/command_line.h"
#include "scenario/scenario.h"
#include "util/child_process.h"
#include "util/interrupt.h"

namespace sliderlab::cli {

namespace {
constexpr size_t kMaxWord = 240;  // room for a long path, not for a 10^5-character value
}  // namespace

std::string one_line(std::string_view command, std::string_view message) {
  const std::string prefix = std::string(command) + ": ";
  if (message.substr(0, prefix.size()) == prefix) message.remove_prefix(prefix.size());
  while (!message.empty() && (message.back() == '\n' || message.back() == ' '))
    message.remove_suffix(1);
  std::string line;
  // a value of 10^5 characters helps no one: a long word keeps its start and its length
  size_t word = 0;
  for (size_t i = 0; i <= message.size(); ++i) {
    if (i < message.size() && message[i] != ' ' && message[i] != '\n' && message[i] != '\r')
      continue;
    const std::string_view w = message.substr(word, i - word);
    line += w.size() <= kMaxWord ? std::string(w)
                                 : std::string(w.substr(0, kMaxWord - 20)) + "...(" +
                                       std::to_string(w.size()) + " characters)";
    if (i < message.size()) line += ' ';
    word = i + 1;
  }
  for (char& c : line)
    if (static_cast<unsigned char>(c) < 0x20 || c == 0x7f) c = '?';
  return line.empty() ? "failed without a message" : line;
}

int checked_stdout(std::string_view command, int code) {
  std::cout.flush();
  if (std::cout.good() && std::fflush(stdout) == 0 && !std::ferror(stdout)) return code;
  std::cerr << "sliderlab" << (command.empty() ? "" : " ") << command
            << ": cannot write to standard output\n";
  return code == kExitOk ? kExitFailure : code;
}

namespace {

// the exit code and line for the exception being handled
template <typename Fail>
int classify_current(const Fail& fail) {
  try {
    throw;
  } catch (const UsageError& e) {
    return fail(kExitBadInput, e.what());
  } catch (const scenario::ScenarioError& e) {
    return fail(kExitBadInput, e.what());
  } catch (const boost::program_options::error& e) {
    return fail(kExitBadInput, e.what());
  } catch (const std::bad_alloc&) {
    return fail(kExitFailure, "out of memory");
  } catch (const std::exception& e) {
    return fail(kExitFailure, e.what());
  } catch (...) {
    return fail(kExitFailure, "failed with an exception that is not a std::exception");
  }
}

}  // namespace

int run_guarded(std::string_view command, const CommandMain& command_main,
                const std::vector<std::string>& args) {
  const auto fail = [&](int code, std::string_view message) {
    std::cerr << "sliderlab " << command << ": " << one_line(command, message) << "\n";
    return code;
  };
  // a stop request wins over whatever error the unwinding met on its way out
  const auto stopped = [&](int signal_number) {
    util::terminate_live_children(SIGTERM);
    std::cerr << "sliderlab " << command << ": " << util::Interrupted(signal_number).what() << "\n";
    return 128 + signal_number;
  };
  try {
    return checked_stdout(command, command_main(args));
  } catch (const util::Interrupted& e) {
    return stopped(e.signal_number());
  } catch (...) {
    if (util::interrupt_signal() != 0) return stopped(util::interrupt_signal());
    return classify_current(fail);
  }
}

}  // namespace sliderlab::cli
