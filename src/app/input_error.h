// Input a user can fix (a bad option value, an unknown case, an output folder that may not
// be written): what every function of the application layer throws for it, naming the
// field it blames, so a front end can point at its own spelling of that field (a flag, a
// keyword argument) without parsing the message. Scenario files and keys throw
// scenario::ScenarioError, which names the file and the key in the same way.
#pragma once

#include <stdexcept>
#include <string>
#include <utility>

namespace sliderlab::app {

class InputError : public std::runtime_error {
 public:
  // message: the whole line, e.g. "command line: --cases: unknown case 'x' (a, b)";
  // field: the option it blames without dashes ("cases"), or "" for none
  explicit InputError(const std::string& message, std::string field = {})
      : std::runtime_error(message), field_(std::move(field)) {}
  const std::string& field() const { return field_; }

 private:
  std::string field_;
};

}  // namespace sliderlab::app
