#include "cli/guarded.h"

#include <boost/program_options/errors.hpp>
#include <iostream>
#include <new>

#include "cli/command_line.h"
#include "scenario/scenario.h"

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

int run_guarded(std::string_view command, const CommandMain& command_main,
                const std::vector<std::string>& args) {
  const auto fail = [&](int code, std::string_view message) {
    std::cerr << "sliderlab " << command << ": " << one_line(command, message) << "\n";
    return code;
  };
  try {
    return command_main(args);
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

}  // namespace sliderlab::cli
