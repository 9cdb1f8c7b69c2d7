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

// A section naming a friction model and its parameters: [friction] on the slider (a
// two-mass rig's motor), [load_friction] on a two-mass rig's load.
struct FrictionSection {
  std::string name;  // "friction", "load_friction"
  std::string Scenario::*model;
  std::map<std::string, std::string> Scenario::*parameters;
  friction::ZeroSpeedMode Scenario::*zero_speed;
  double mass(const Scenario& s) const;  // of the body it acts on, kg
};
const std::vector<FrictionSection>& friction_sections();
// the friction section a key is in, or nullptr
const FrictionSection* friction_section_of(const std::string& key);

// <section>.<parameter> keys of both friction sections: the union over models (a key
// means the same in every model)
const std::map<std::string, friction::ParameterSpec>& friction_keys();

// another name of a friction key ("friction.sigma2") -> the key ("friction.F_v")
const std::map<std::string, std::string>& friction_aliases();

// every key with its final value, as INI text that loads back to the same scenario
std::string resolved_ini(const Scenario& scenario);

}  // namespace sliderlab::scenario
