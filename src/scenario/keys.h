// The scenario language: one table of keys, each bound to a Scenario field with its unit
// and meaning. It feeds the parser (load.h), the run record (resolved_ini) and
// `sliderlab keys`; a value's text is parsed here, by its type's codec, and nowhere else.
#pragma once

#include <functional>
#include <map>
#include <string>
#include <vector>

#include "friction/registry.h"
#include "scenario/sources.h"
#include "scenario/spec.h"

namespace sliderlab::scenario {

// One key of the scenario language, as `sliderlab keys` lists it.
struct KeyInfo {
  std::string key;
  std::string default_value;
  std::string unit;
  std::string meaning;
};
std::vector<KeyInfo> all_keys();

// How a key's text is read: a number, an optional number, free text, a flag or a choice.
enum class KeyKind { number, optional_number, text, flag, choice };

// One key bound to a Scenario field; defaults come from the field's initialiser.
struct Binding {
  std::string key;
  KeyKind kind;
  std::string unit;
  std::string meaning;
  std::function<void(Scenario&, const std::string&, const Sources&)> assign;  // null: by load
  std::function<std::string(const Scenario&)> show;
};
const std::vector<Binding>& bindings();

// friction.<parameter> keys: the union over models (a key means the same in every model)
const std::map<std::string, friction::ParameterSpec>& friction_keys();

// another name of a friction key ("friction.sigma2") -> the key ("friction.F_v")
const std::map<std::string, std::string>& friction_aliases();

// every key with its final value, as INI text that loads back to the same scenario
std::string resolved_ini(const Scenario& scenario);

}  // namespace sliderlab::scenario
