// Where each key's value came from (the command line, a scenario or rig file, a case,
// the defaults), so an error names the source a user must edit.
#pragma once

#include <algorithm>
#include <cstddef>
#include <map>
#include <string>
#include <vector>

#include "scenario/spec.h"

namespace sliderlab::scenario {

class Sources {
 public:
  // sources are noted in precedence order, highest first
  void note(const std::string& key, const std::string& source) {
    if (std::find(order_.begin(), order_.end(), source) == order_.end()) order_.push_back(source);
    sources_.emplace(key, source);
  }
  // 0 for the highest-precedence source; defaults rank last
  std::size_t rank(const std::string& key) const {
    const auto it = std::find(order_.begin(), order_.end(), of(key));
    return static_cast<std::size_t>(it - order_.begin());
  }
  std::string of(const std::string& key) const {
    const auto it = sources_.find(key);
    return it == sources_.end() ? "default" : it->second;
  }
  bool given(const std::string& key) const { return sources_.count(key) > 0; }
  // every key some source gave -> its highest-precedence source
  const std::map<std::string, std::string>& all() const { return sources_; }

  [[noreturn]] void fail(const std::string& key, const std::string& what) const {
    throw ScenarioError(of(key), key, what);
  }
  void require(bool ok, const std::string& key, const std::string& what) const {
    if (!ok) fail(key, what);
  }

 private:
  std::map<std::string, std::string> sources_;
  std::vector<std::string> order_;
};

}  // namespace sliderlab::scenario
