// An invalid argument that names the field it blames, so a caller can map it to its own
// key (a scenario key, a command-line flag) without parsing the message.
#pragma once

#include <stdexcept>
#include <string>
#include <utility>

namespace sliderlab::util {

class FieldError : public std::invalid_argument {
 public:
  // field: the parameter's short name as the thrower knows it ("wd", "alpha4", "period")
  FieldError(std::string field, const std::string& what)
      : std::invalid_argument(what), field_(std::move(field)) {}
  const std::string& field() const { return field_; }

 private:
  std::string field_;
};

}  // namespace sliderlab::util
