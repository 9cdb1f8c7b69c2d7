#include "sweep/shard.h"

#include <charconv>

#include "sweep/sweep_error.h"

namespace sliderlab::sweep {
namespace {

bool whole_number(const std::string& text, size_t& value) {
  const char* end = text.data() + text.size();
  const auto result = std::from_chars(text.data(), end, value);
  return !text.empty() && result.ec == std::errc() && result.ptr == end;
}

}  // namespace

Shard parse_shard(const std::string& text) {
  const size_t slash = text.find('/');
  Shard shard;
  if (slash == std::string::npos || !whole_number(text.substr(0, slash), shard.index) ||
      !whole_number(text.substr(slash + 1), shard.count) || shard.count == 0 ||
      shard.index >= shard.count)
    throw SweepInputError("command line: --shard: '" + text +
                          "' is not I/N with 0 <= I < N (I counts from 0)");
  return shard;
}

}  // namespace sliderlab::sweep
