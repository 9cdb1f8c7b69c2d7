#include "cli/guarded.h"

#include <boost/program_options/errors.hpp>
#include <csignal>
#include <iostream>
#include <new>

#include "cli/command_line.h"
#include "scenario/scenario.h"
#include "util/child_process.h"
#include "util/interrupt.h"

namespace sliderlab::cli {

std::string one_line(std::string_view command, std::string_view message) {
  const std::string prefix = std::string(command) + ": ";
  if (message.substr(0, prefix.size()) == prefix) message.remove_prefix(prefix.size());
  while (!message.empty() && (message.back() == '\n' || message.back() == ' '))
    message.remove_suffix(1);
  std::string line(message);
  for (char& c : line)
    if (c == '\n' || c == '\r') c = ' ';
  return line.empty() ? "failed without a message" : line;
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
    return command_main(args);
  } catch (const util::Interrupted& e) {
    return stopped(e.signal_number());
  } catch (...) {
    if (util::interrupt_signal() != 0) return stopped(util::interrupt_signal());
    return classify_current(fail);
  }
}

}  // namespace sliderlab::cli
