// design and analyze on a two-mass rig: they use the rigid body M_m + M_l, say so, and give
// the coupling's resonance sqrt(k (M_m + M_l)/(M_m M_l)) and anti-resonance sqrt(k/M_l)
// with the loop's gain there, against the analytic two-mass values and the analytic loop.
#include "app/two_mass_note.h"

#include <gtest/gtest.h>

#include <cmath>
#include <complex>
#include <nlohmann/json.hpp>

#include "cli/cli_support.h"
#include "test_support.h"

namespace sliderlab {
namespace {

const std::string kTwoMass = "--scenario.rig=models/two_mass_rig.ini";

TEST(TwoMassNote, FrequenciesAreTheAnalyticTwoMassValues) {
  // models/two_mass_rig.ini: 2 kg motor, 3 kg load, 2000 N/m
  const auto s = testing::load_scenario("[scenario]\nrig = " + testing::kSourceDir +
                                        "/models/two_mass_rig.ini\n");
  const auto note = app::two_mass_note(s);
  ASSERT_TRUE(note);
  EXPECT_EQ(note->rigid_mass, 5.0);
  EXPECT_NEAR(note->resonance, std::sqrt(2000.0 * 5.0 / 6.0), 1e-12);  // 40.82 rad/s
  EXPECT_NEAR(note->anti_resonance, std::sqrt(2000.0 / 3.0), 1e-12);   // 25.82 rad/s
  EXPECT_EQ(s.controller_mass(), 5.0);
  EXPECT_FALSE(app::two_mass_note(testing::load_scenario("")));
}

class TwoMassCommands : public testing::CommandTest {};

TEST_F(TwoMassCommands, AnalyzeGivesTheRigidLoopAtTheCouplingFrequencies) {
  const auto r = sliderlab("analyze scenarios/thesis/4_1_step.ini " + kTwoMass +
                           " --json --no-plot --out '" + (dir_ / "a").string() + "'");
  ASSERT_EQ(r.exit_code, 0) << r.err;
  const auto velocity = nlohmann::json::parse(r.out.substr(0, r.out.find('\n')));
  ASSERT_EQ(velocity["loop"], "velocity");
  // 4.1's Smith velocity loop on the rigid model: L_v = K e^{-Td s} / (s + K (1 - e^{-Td s})),
  // K = 1, Td = 0.2 s, whatever the mass
  const auto L = [](double w) {
    const std::complex<double> s{0.0, w}, delay = std::exp(-0.2 * s);
    return std::abs(delay / (s + (1.0 - delay)));
  };
  const double w_ar = std::sqrt(2000.0 / 3.0), w_r = std::sqrt(2000.0 * 5.0 / 6.0);
  EXPECT_NEAR(velocity["compliance"]["gain_at_anti_resonance"].get<double>(), L(w_ar), 1e-9);
  EXPECT_NEAR(velocity["compliance"]["gain_at_resonance"].get<double>(), L(w_r), 1e-9);
  EXPECT_NEAR(velocity["compliance"]["crossover_over_anti_resonance"].get<double>(),
              velocity["gain_crossover_omega"].get<double>() / w_ar, 1e-12);
  const auto text = sliderlab("analyze scenarios/thesis/4_1_step.ini " + kTwoMass +
                              " --no-plot --out '" + (dir_ / "b").string() + "'");
  EXPECT_NE(text.out.find("M = 5 kg"), std::string::npos) << text.out;
  EXPECT_NE(text.out.find("w_ar = sqrt(k/M_l) = 25.82 rad/s"), std::string::npos) << text.out;
  EXPECT_NE(text.out.find("40.82 rad/s"), std::string::npos) << text.out;
}

TEST_F(TwoMassCommands, DesignStatesTheRigidMassItUses) {
  const auto text = sliderlab("design scenarios/thesis/4_1_step.ini " + kTwoMass);
  ASSERT_EQ(text.exit_code, 0) << text.err;
  EXPECT_EQ(text.out.rfind("two-mass rig: the designs assume one rigid body of M_m + M_l = 2 + 3 "
                           "= 5 kg",
                           0),
            0u)
      << text.out;
  const auto json = sliderlab("design scenarios/thesis/4_1_step.ini " + kTwoMass + " --json");
  const auto loop = nlohmann::json::parse(json.out.substr(0, json.out.find('\n')));
  EXPECT_EQ(loop["two_mass"]["rigid_mass"], 5.0);
  // a one-mass rig's design is as before, without the note
  EXPECT_EQ(sliderlab("design scenarios/thesis/4_1_step.ini --json").out.find("two_mass"),
            std::string::npos);
}

// The rigid assumption's own limit: with a stiff coupling (w_r = 447 rad/s, far above the
// loop) the two-mass rig under the design follows the one-body rig of M_m + M_l; a design on
// the motor's 2 kg alone would have 2/5 of the loop gain and lag far behind.
TEST(TwoMassDesign, StiffCouplingFollowsTheRigidBodyOfBothMasses) {
  const std::vector<std::string> linear = {"--friction.model=none", "--observer.enabled=false",
                                           "--scenario.duration=8"};
  auto two = linear;
  for (const char* key : {"--scenario.rig=models/two_mass_rig.ini", "--load.stiffness=1e5",
                          "--load.damping=40", "--load_friction.model=none"})
    two.push_back(key);
  auto one = linear;
  one.push_back("--plant.mass=5");
  const auto cwd = std::filesystem::current_path();
  std::filesystem::current_path(testing::kSourceDir);
  const auto stiff = testing::run_file("scenarios/thesis/4_1_step.ini", two);
  const auto rigid = testing::run_file("scenarios/thesis/4_1_step.ini", one);
  std::filesystem::current_path(cwd);
  ASSERT_EQ(stiff.trace.rows.size(), rigid.trace.rows.size());
  double worst = 0;
  for (size_t k = 0; k < stiff.trace.rows.size(); ++k)
    worst = std::max(worst, std::abs(stiff.trace.rows[k].p - rigid.trace.rows[k].p));
  EXPECT_LT(worst, 0.01);
  // the step is mostly done by 3 s (T = 3/(s+3) 1/(s+1) e^{-0.2 s}: 1 - 1.5 e^{-2.8} = 0.91)
  EXPECT_GT(stiff.trace.rows[3000].p, 0.85);
}

}  // namespace
}  // namespace sliderlab
