// Keys reachable by the literature's names; an unknown key's hint searches spellings and
// meanings.
#include <gtest/gtest.h>

#include "scenario/scenario.h"
#include "test_support.h"

namespace sliderlab {
namespace {

using testing::load_scenario;

std::string error_of(const std::string& ini, std::vector<std::string> command_line = {}) {
  try {
    load_scenario(ini, std::move(command_line));
  } catch (const scenario::ScenarioError& e) {
    return e.what();
  }
  return "(no error)";
}

TEST(LiteratureNames, LugresSigma2AndFcAreItsViscousAndCoulombParameters) {
  // Canudas de Wit et al. (1995): F = sigma0 z + sigma1 dz/dt + sigma2 v, Coulomb level F_c
  const auto s = load_scenario("[friction]\nmodel = lugre\nsigma2 = 3\n", {"--friction.F_c=4"});
  EXPECT_EQ(s.friction_parameters.at("F_v"), "3");
  EXPECT_EQ(s.friction_parameters.at("a_c"), "4");
  EXPECT_EQ(s.friction_parameters.count("sigma2"), 0u);
  // the record uses the one name, so it loads back the same
  EXPECT_NE(s.resolved_ini.find("\nF_v = 3\n"), std::string::npos) << s.resolved_ini;
  // Dahl's exponent, alpha in Olsson et al. (1998), i in the thesis (2.6)
  EXPECT_EQ(
      load_scenario("[friction]\nmodel = dahl_general\nalpha = 2\n").friction_parameters.at("i"),
      "2");
}

TEST(LiteratureNames, BothNamesOfOneKeyInOneSourceIsAnError) {
  EXPECT_EQ(error_of("[friction]\nmodel = lugre\nsigma2 = 3\nF_v = 2\n"),
            "inline.ini: friction.F_v: given more than once (friction.sigma2 is another name for "
            "it)");
  // across sources, precedence decides as for any key
  EXPECT_EQ(load_scenario("[friction]\nmodel = lugre\nF_v = 2\n", {"--friction.sigma2=3"})
                .friction_parameters.at("F_v"),
            "3");
}

TEST(UnknownKeys, ANearSpellingIsSuggestedFirst) {
  EXPECT_EQ(error_of("", {"--plant.mas=3"}),
            "command line: unknown key 'plant.mas' (did you mean 'plant.mass'?)");
}

TEST(UnknownKeys, OtherwiseKeysWhoseMeaningNamesTheWordAreSuggested) {
  // edit distance alone would offer observer.n (three edits); the meaning says "gain"
  EXPECT_EQ(error_of("", {"--observer.gain=10"}),
            "command line: unknown key 'observer.gain' (did you mean 'observer.k' (observer gain "
            "k)?)");
  EXPECT_EQ(error_of("[friction]\nstiffness = 3\n"),
            "inline.ini: unknown key 'friction.stiffness' (did you mean 'friction.sigma0' (contact "
            "stiffness at rest (pre-sliding dF/dx))?)");
  // a word no meaning of the section holds gets no guess
  EXPECT_EQ(error_of("", {"--observer.wobble=1"}), "command line: unknown key 'observer.wobble'");
}

}  // namespace
}  // namespace sliderlab
