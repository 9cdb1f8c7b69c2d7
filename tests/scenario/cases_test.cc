// The compare cases as data: each case's keys load, and give the scenario its name promises.
#include "scenario/cases.h"

#include <gtest/gtest.h>

#include <set>
#include <sstream>

#include "test_support.h"

namespace sliderlab {
namespace {

const std::string kStep = testing::kSourceDir + "/scenarios/thesis/4_1_step.ini";

// The value a loaded scenario records for KEY ("section.key") in its resolved INI text;
// read from the record so the check holds whatever type the field has.
std::string recorded(const scenario::Scenario& s, const std::string& key) {
  const std::string section = key.substr(0, key.find('.'));
  const std::string name = key.substr(key.find('.') + 1);
  std::istringstream lines(s.resolved_ini);
  std::string line, current;
  while (std::getline(lines, line)) {
    if (!line.empty() && line.front() == '[') current = line.substr(1, line.size() - 2);
    if (current == section && line.rfind(name + " = ", 0) == 0) return line.substr(name.size() + 3);
  }
  return "(absent)";
}

scenario::Scenario load_case(const std::string& name, std::vector<std::string> command_line = {}) {
  const scenario::Case* c = scenario::find_case(name);
  if (!c) throw std::runtime_error("no case " + name);
  scenario::LoadOptions base;
  base.command_line = std::move(command_line);
  return scenario::load(kStep, scenario::with_case(base, *c));
}

// What each case stands for in the thesis' comparisons, stated apart from the table.
struct Promise {
  std::string name;
  std::string friction_model;
  bool observer_enabled;
  std::string observer_input;
  std::string compensation;
};

TEST(Cases, EachCaseGivesTheScenarioItsNamePromises) {
  // 4_1_step.ini itself: thesis friction, observer on, delayed input, compensation at the command
  const std::vector<Promise> promises = {
      {"no_friction", "none", false, "delayed", "command"},
      {"uncompensated", "thesis", false, "delayed", "command"},
      {"compensated", "thesis", true, "delayed", "command"},
      {"compensated_actuator", "thesis", true, "delayed", "actuator"},
      {"unmodified_observer", "thesis", true, "undelayed", "command"},
  };
  ASSERT_EQ(promises.size(), scenario::known_cases().size());
  for (const Promise& p : promises) {
    const scenario::Scenario s = load_case(p.name);
    EXPECT_EQ(recorded(s, "friction.model"), p.friction_model) << p.name;
    EXPECT_EQ(s.observer_enabled, p.observer_enabled) << p.name;
    EXPECT_EQ(recorded(s, "observer.input"), p.observer_input) << p.name;
    EXPECT_EQ(recorded(s, "observer.compensation"), p.compensation) << p.name;
    // and nothing else moves: the design and the rig stay the scenario's
    EXPECT_EQ(s.name, "4_1_step") << p.name;
    EXPECT_EQ(recorded(s, "position_loop.K"), "3") << p.name;
    EXPECT_EQ(recorded(s, "plant.delay"), "0.2") << p.name;
  }
}

TEST(Cases, EveryKeyACaseSetsIsAScenarioKey) {
  std::set<std::string> keys;
  for (const auto& key : scenario::all_keys()) keys.insert(key.key);
  for (const scenario::Case& c : scenario::known_cases()) {
    EXPECT_FALSE(c.meaning.empty()) << c.name;
    EXPECT_FALSE(c.keys.empty()) << c.name;
    for (const auto& [key, value] : c.keys) EXPECT_TRUE(keys.count(key)) << c.name << ": " << key;
  }
}

TEST(Cases, ACommandLineKeyACaseSetsOtherwiseIsAnErrorNamingBoth) {
  try {
    load_case("compensated", {"--observer.enabled=false"});
    ADD_FAILURE() << "the case silently beat the command line";
  } catch (const scenario::ScenarioError& e) {
    EXPECT_EQ(std::string(e.what()),
              "command line: observer.enabled: case 'compensated' sets it to true; drop the key "
              "or pick cases with --cases");
    EXPECT_EQ(e.key(), "observer.enabled");
  }
  // the same value, however spelled, is no clash
  EXPECT_TRUE(load_case("compensated", {"--observer.enabled=on"}).observer_enabled);
  // a key the case leaves alone still comes from the command line
  const scenario::Scenario k = load_case("compensated", {"--observer.k=7"});
  EXPECT_EQ(recorded(k, "observer.k"), "7");
}

TEST(Cases, DefaultsAreTheThesisTripleAndUnknownNamesAreNotFound) {
  const std::vector<std::string> triple = {"no_friction", "uncompensated", "compensated"};
  EXPECT_EQ(scenario::default_case_names(), triple);
  for (const std::string& name : scenario::default_case_names())
    EXPECT_NE(scenario::find_case(name), nullptr) << name;
  EXPECT_EQ(scenario::find_case("sideways"), nullptr);
  EXPECT_EQ(scenario::find_case(""), nullptr);
}

}  // namespace
}  // namespace sliderlab
