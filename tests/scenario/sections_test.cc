// [case NAME] and [claim NAME] sections: split from the scenario's keys, read in file
// order, and every malformed one a one-line error naming file, section and key.
#include "scenario/sections.h"

#include <gtest/gtest.h>

#include "scenario/cases.h"
#include "test_support.h"

namespace sliderlab {
namespace {

const std::string kFile =
    "[scenario]\n"
    "name = x\n"
    "[case uncompensated]   # friction on, no observer\n"
    "meaning = friction on, observer off\n"
    "figure = Fig. 4.1\n"
    "observer.enabled = false\n"
    "[observer]\n"
    "k = 7\n"
    "[case stiff]\n"
    "observer.k = 20\n"
    "friction.zero_speed = stick\n"
    "[claim halves]\n"
    "ref = 4.1, Fig. 4.1\n"
    "text = the observer halves IAE\n"
    "expr = stiff.iae <= 0.5 * uncompensated.iae\n"
    "expect = holds\n";

std::string error_of(const std::string& text) {
  try {
    scenario::split_sections(text, "f.ini");
  } catch (const scenario::ScenarioError& e) {
    return e.what();
  }
  return "(no error)";
}

TEST(Sections, CasesAndClaimsAreReadInFileOrderWithTheirKeys) {
  const scenario::ScenarioSections s = scenario::split_sections(kFile, "f.ini");
  ASSERT_EQ(s.cases.size(), 2u);
  EXPECT_EQ(s.cases[0].name, "uncompensated");
  EXPECT_EQ(s.cases[0].meaning, "friction on, observer off");
  EXPECT_EQ(s.cases[0].figure, "Fig. 4.1");
  using Keys = std::vector<std::pair<std::string, std::string>>;
  EXPECT_EQ(s.cases[0].keys, (Keys{{"observer.enabled", "false"}}));
  EXPECT_EQ(s.cases[1].keys, (Keys{{"observer.k", "20"}, {"friction.zero_speed", "stick"}}));
  ASSERT_EQ(s.claims.size(), 1u);
  EXPECT_EQ(s.claims[0].reference, "4.1, Fig. 4.1");
  EXPECT_EQ(s.claims[0].expression, "stiff.iae <= 0.5 * uncompensated.iae");
  EXPECT_TRUE(s.claims[0].expect_holds);
}

TEST(Sections, TheScenarioKeepsItsOwnKeysOnTheSameLines) {
  const scenario::ScenarioSections s = scenario::split_sections(kFile, "f.ini");
  // line 7 and 8 are the [observer] section between two cases
  EXPECT_EQ(s.scenario_text,
            "[scenario]\nname = x\n\n\n\n\n[observer]\nk = 7\n" + std::string(8, '\n'));
  // and a scenario loads from it as if the sections were not there
  const scenario::Scenario loaded = testing::load_scenario(kFile);
  EXPECT_EQ(loaded.observer_k, 7);
  EXPECT_TRUE(loaded.observer_enabled);
}

TEST(Sections, AFileCaseSetIsTheFilesCasesAllRunByDefault) {
  const scenario::CaseSet set = scenario::cases_of_text(kFile, "f.ini");
  EXPECT_TRUE(set.from_file);
  EXPECT_EQ(set.defaults, (std::vector<std::string>{"uncompensated", "stiff"}));
  EXPECT_EQ(set.names(), "uncompensated, stiff");
  EXPECT_EQ(set.find("compensated"), nullptr);  // the built-ins are not on offer
  // a case's keys win over the file's
  scenario::LoadOptions options;
  const scenario::Scenario stiff =
      scenario::load_text(kFile, "f.ini", scenario::with_case(options, *set.find("stiff")));
  EXPECT_EQ(stiff.observer_k, 20);
  // a file without cases offers the five built-ins, the thesis' triple by default
  const scenario::CaseSet builtin = scenario::cases_of_text("[observer]\nk = 1\n", "g.ini");
  EXPECT_FALSE(builtin.from_file);
  EXPECT_EQ(builtin.cases.size(), scenario::known_cases().size());
  EXPECT_EQ(builtin.defaults, scenario::default_case_names());
}

TEST(Sections, AFileCaseValueErrorNamesFileCaseAndKey) {
  const scenario::CaseSet set = scenario::cases_of_text("[case soft]\nobserver.k = abc\n", "f.ini");
  try {
    scenario::load_text("", "f.ini", scenario::with_case({}, set.cases.front()));
    ADD_FAILURE() << "loaded";
  } catch (const scenario::ScenarioError& e) {
    EXPECT_EQ(std::string(e.what()), "f.ini: case 'soft': observer.k: 'abc' is not a number");
  }
}

TEST(Sections, MalformedSectionsAreOneLineErrorsNamingFileSectionAndKey) {
  EXPECT_EQ(error_of("[case a]\nobserver.kk = 1\n"),
            "f.ini: case 'a': unknown key 'observer.kk' (did you mean 'observer.k'?) (a case "
            "holds meaning, figure and scenario keys)");
  EXPECT_EQ(error_of("[case a]\nobserver.k\n"),
            "f.ini:2: case 'a': expected key = value, not 'observer.k'");
  EXPECT_EQ(error_of("[case a]\nobserver.k = 1\nobserver.k = 2\n"),
            "f.ini: case 'a': observer.k: given more than once");
  EXPECT_EQ(error_of("[case a]\n[case a]\n"), "f.ini: case 'a': defined twice");
  EXPECT_EQ(error_of("[case 4x]\n"),
            "f.ini:1: case '4x': a case name is a word of letters, digits and '_'");
  EXPECT_EQ(error_of("[case]\n"),
            "f.ini:1: case '': a case name is a word of letters, digits and '_'");
  EXPECT_EQ(error_of("[claim c]\nexpr = a.iae < 1\nexpect = maybe\n"),
            "f.ini: claim 'c': expect: 'maybe' is not holds or does_not_hold");
  EXPECT_EQ(error_of("[claim c]\nexpr = a.iae < 1\nexpect = holds\nref = 4.1\nwhy = x\n"),
            "f.ini: claim 'c': unknown key 'why' (a claim holds ref, text, expr, expect, reason)");
  EXPECT_EQ(error_of("[claim c]\nexpect = holds\nref = 4.1\n"), "f.ini: claim 'c': expr: missing");
  EXPECT_EQ(error_of("[claim c]\nexpr = a.iae < 1\nexpect = does_not_hold\nref = 4.1\n"),
            "f.ini: claim 'c': reason: missing: a claim expected not to hold says what is "
            "measured instead");
}

TEST(Sections, ImportsAndSweepsAreReadWithTheirKeys) {
  const scenario::ScenarioSections s = scenario::split_sections(
      "[scenario]\nname = x\n[import other]\nfile = ../b/other.ini\n"
      "[sweep k_mu]\nmeaning = m\nfigure = Fig. 4.12\ngrid = observer.k=1,2\n"
      "grid = observer.mu=1:2:3\nobserver.enabled = true\n",
      "f.ini");
  ASSERT_EQ(s.imports.size(), 1u);
  EXPECT_EQ(s.imports[0].name, "other");
  EXPECT_EQ(s.imports[0].file, "../b/other.ini");
  ASSERT_EQ(s.sweeps.size(), 1u);
  EXPECT_EQ(s.sweeps[0].figure, "Fig. 4.12");
  EXPECT_EQ(s.sweeps[0].grid, (std::vector<std::string>{"observer.k=1,2", "observer.mu=1:2:3"}));
  using Keys = std::vector<std::pair<std::string, std::string>>;
  EXPECT_EQ(s.sweeps[0].keys, (Keys{{"observer.enabled", "true"}}));
  // the scenario sees none of their lines
  EXPECT_EQ(s.scenario_text, "[scenario]\nname = x\n" + std::string(8, '\n'));
}

TEST(Sections, MalformedImportsAndSweepsAreOneLineErrors) {
  EXPECT_EQ(error_of("[import a]\n"), "f.ini: import 'a': file: missing");
  EXPECT_EQ(error_of("[import a]\nfile = x.ini\nfile = y.ini\n"),
            "f.ini: import 'a': file: given more than once");
  EXPECT_EQ(error_of("[import a]\npath = x.ini\n"),
            "f.ini: import 'a': unknown key 'path' (an import holds file)");
  EXPECT_EQ(error_of("[sweep s]\nmeaning = m\n"), "f.ini: sweep 's': grid: missing");
  EXPECT_EQ(error_of("[sweep s]\ngrid = observer.k=1\nfigure = a\nfigure = b\n"),
            "f.ini: sweep 's': figure: given more than once");
  EXPECT_EQ(error_of("[sweep s]\ngrid = observer.k=1\ngird = x\n")
                .rfind("f.ini: sweep 's': unknown key 'gird'", 0),
            0u);
  // cases, imports and sweeps share their names: a claim's first word picks one
  EXPECT_EQ(error_of("[case a]\n[sweep a]\ngrid = observer.k=1\n"),
            "f.ini: sweep 'a': a case has that name (cases, imports and sweeps share their names)");
  EXPECT_EQ(error_of("[import a]\nfile = x.ini\n[import a]\nfile = x.ini\n"),
            "f.ini: import 'a': defined twice");
  EXPECT_EQ(error_of("[sweep]\n"),
            "f.ini:1: sweep '': a sweep name is a word of letters, digits and '_'");
}

}  // namespace
}  // namespace sliderlab
