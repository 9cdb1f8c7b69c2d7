// `sliderlab design`: a scenario prints the controllers its run builds (the true-plant
// position design when the scenario asks for it, the P-P and PI-PI gains of the baselines),
// and a bad design flag is named in the error.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <nlohmann/json.hpp>
#include <sstream>
#include <string>
#include <vector>

#include "cli/cli_support.h"

namespace sliderlab::testing {
namespace {

// coefficients computed by the design engine from exact data: rounding only
constexpr double kRounding = 1e-9;

class DesignCommand : public CommandTest {
 protected:
  // one JSON object per printed loop
  std::vector<nlohmann::json> design_json(const std::string& args) {
    const CommandResult r = sliderlab("design " + args + " --json");
    EXPECT_EQ(r.exit_code, 0) << r.err;
    std::vector<nlohmann::json> loops;
    std::istringstream lines(r.out);
    for (std::string line; std::getline(lines, line);) loops.push_back(nlohmann::json::parse(line));
    return loops;
  }
};

void expect_coefficients(const nlohmann::json& actual, const std::vector<double>& expected,
                         const std::string& what) {
  ASSERT_EQ(actual.size(), expected.size()) << what << ": " << actual.dump();
  for (size_t i = 0; i < expected.size(); ++i)
    EXPECT_NEAR(actual[i].get<double>(), expected[i], kRounding) << what << " coefficient " << i;
}

const std::string k45 = "scenarios/thesis/4_5_step_disturbance.ini";

// Section 4.5 designs both loops for a constant disturbance with Kv = 2, Kp = 3. Against
// the integrator the position design is (3.30), C0p = (7.8 s + 9)/(s - 1.8); against the
// velocity loop it is the ramp design (3.28) for K = 3, C0p = (2K s + K^2)/s, because the
// inner loop's T0v'(0) = Td supplies the delay the condition asked for.
TEST_F(DesignCommand, ScenarioPrintsThePositionDesignForThePlantItNames) {
  const auto integrator = design_json(k45);
  const auto true_plant = design_json(k45 + " --position_loop.plant=velocity_loop");
  ASSERT_EQ(integrator.size(), 2u);
  ASSERT_EQ(true_plant.size(), 2u);
  // the velocity loop is the same (3.30) design either way: C0v = (4.8 s + 4)/(s - 0.8)
  for (const auto* loops : {&integrator, &true_plant}) {
    expect_coefficients(loops->front()["C0"]["num"], {4.8, 4.0}, "C0v num");
    expect_coefficients(loops->front()["C0"]["den"], {1.0, -0.8}, "C0v den");
  }
  expect_coefficients(integrator[1]["C0"]["num"], {7.8, 9.0}, "(3.30) C0p num");
  expect_coefficients(integrator[1]["C0"]["den"], {1.0, -1.8}, "(3.30) C0p den");
  EXPECT_FALSE(integrator[1].contains("inner"));
  expect_coefficients(true_plant[1]["C0"]["num"], {6.0, 9.0}, "(3.28) C0p num");
  expect_coefficients(true_plant[1]["C0"]["den"], {1.0, 0.0}, "(3.28) C0p den");
  // the inner loop it was designed through is T0v = (4.8 s + 4)/(s + 2)^2
  expect_coefficients(true_plant[1]["inner"]["num"], {4.8, 4.0}, "T0v num");
  expect_coefficients(true_plant[1]["inner"]["den"], {1.0, 4.0, 4.0}, "T0v den");

  const CommandResult text = sliderlab("design " + k45 + " --position_loop.plant=velocity_loop");
  EXPECT_NE(text.out.find("plant T0v(s) e^{-0.2 s} / s"), std::string::npos) << text.out;
}

// Section 4.2's P-P baseline: force = M Pv e_v, v_cmd = Pp e_p. Pv = 4, Pp = 3/4 give the
// delay-free cascade Pp Pv/(s^2 + Pv s + Pp Pv) = 3/((s + 1)(s + 3)), the poles of the
// Smith step design Kv = 1, Kp = 3.
TEST_F(DesignCommand, PpScenarioPrintsItsGainsAndForceScale) {
  const auto loops = design_json("scenarios/thesis/4_2_pp.ini");
  ASSERT_EQ(loops.size(), 2u);
  EXPECT_EQ(loops[0]["loop"], "velocity");
  EXPECT_EQ(loops[0]["controller"], "p-p");
  EXPECT_FALSE(loops[0].contains("C0"));  // no Smith design
  expect_coefficients(loops[0]["C"]["num"], {4.0}, "Pv");
  expect_coefficients(loops[0]["C"]["den"], {1.0}, "Pv");
  EXPECT_DOUBLE_EQ(loops[0]["scale"].get<double>(), 5.0);  // the rig's M, kg
  expect_coefficients(loops[1]["C"]["num"], {0.75}, "Pp");
  expect_coefficients(loops[1]["T0"]["den"], {1.0, 4.0, 3.0}, "cascade");
  EXPECT_NEAR(loops[1]["poles"][0][0].get<double>(), -1.0, kRounding);
  EXPECT_NEAR(loops[1]["poles"][1][0].get<double>(), -3.0, kRounding);

  // other gains and the controller's model mass reach the printout as given
  const auto changed = design_json(
      "scenarios/thesis/4_2_pp.ini --velocity_loop.P=3.5 --position_loop.P=0.5 "
      "--controller.model_mass=4");
  expect_coefficients(changed[0]["C"]["num"], {3.5}, "Pv");
  EXPECT_DOUBLE_EQ(changed[0]["scale"].get<double>(), 4.0);
  expect_coefficients(changed[1]["C"]["num"], {0.5}, "Pp");

  const CommandResult text = sliderlab("design scenarios/thesis/4_2_pp.ini");
  EXPECT_EQ(text.out.find("C0"), std::string::npos) << text.out;
  EXPECT_NE(text.out.find("u = 5 kg * C(s)"), std::string::npos) << text.out;
}

// Section 4.4's PI-PI gains act on the physical plant 1/(M s): force = (Pv s + Iv)/s e_v,
// whose delay-free loop is (Pv s + Iv)/(M s^2 + Pv s + Iv).
TEST_F(DesignCommand, PiPiScenarioPrintsItsGainsOnThePhysicalPlant) {
  const auto loops = design_json("scenarios/thesis/4_4_pipi.ini");
  ASSERT_EQ(loops.size(), 2u);
  expect_coefficients(loops[0]["C"]["num"], {25.212, 2.225}, "Pv s + Iv");
  expect_coefficients(loops[0]["C"]["den"], {1.0, 0.0}, "Cv den");
  EXPECT_DOUBLE_EQ(loops[0]["scale"].get<double>(), 1.0);
  expect_coefficients(loops[0]["T0"]["den"], {1.0, 25.212 / 5, 2.225 / 5}, "velocity loop");
  expect_coefficients(loops[1]["C"]["num"], {0.842, 0.276}, "Pp s + Ip");
  EXPECT_DOUBLE_EQ(loops[1]["I"].get<double>(), 0.276);
}

TEST_F(DesignCommand, OpenLoopHasNoController) {
  const CommandResult text = sliderlab(
      "design scenarios/thesis/4_1_step.ini "
      "--controller.type=open_loop");
  EXPECT_EQ(text.exit_code, 0) << text.err;
  EXPECT_NE(text.out.find("no controller"), std::string::npos) << text.out;
  EXPECT_TRUE(design_json("scenarios/thesis/4_1_step.ini --controller.type=open_loop").empty());
}

// Each design error names the flag to fix, whatever its message says.
TEST_F(DesignCommand, DesignErrorsNameTheirFlag) {
  const struct {
    std::string args, flag;
  } cases[] = {
      {"--objective ramp_disturbance --K 1 --delay 0.2 --alpha4 -1", "--alpha4"},
      {"--objective constant_disturbance+sine_disturbance --K 1 --delay 0.2 --wd 1.5 "
       "--alpha4 1 --alpha5 0",
       "--alpha5"},
      {"--objective ramp_disturbance --K 1 --delay 0.2", "--alpha4"},
      {"--objective sine_disturbance --K 1 --delay 0.2", "--wd"},
      {"--objective step --K 0 --delay 0.2", "--K"},
      {"--objective step --K 1 --delay -0.2", "--delay"},
      {"--objective step+sinus --K 1 --delay 0.2", "--objective"},
      {"--objective ramp+constant_disturbance --K 1 --delay 0.2 --alpha4 1", "--objective"},
  };
  for (const auto& c : cases) {
    const CommandResult r = sliderlab("design " + c.args);
    EXPECT_EQ(r.exit_code, 2) << c.args;
    EXPECT_EQ(r.err.rfind("sliderlab design: " + c.flag + ": ", 0), 0u) << c.args << ": " << r.err;
    EXPECT_EQ(std::count(r.err.begin(), r.err.end(), '\n'), 1) << r.err;
    EXPECT_TRUE(r.out.empty()) << r.out;
  }
}

TEST_F(DesignCommand, UsageErrorsExitTwo) {
  for (const std::string args :
       {"--objective step --K 1 --delay 0.2 --unknown 1", "--objective step --K 1",
        "scenarios/thesis/4_1_step.ini --K 2", "scenarios/thesis/4_1_step.ini --no_such.key=1"}) {
    const CommandResult r = sliderlab("design " + args);
    EXPECT_EQ(r.exit_code, 2) << args;
    EXPECT_EQ(r.err.rfind("sliderlab design: ", 0), 0u) << args << ": " << r.err;
  }
}

// --discrete: the loops' difference equations at the controller's sample time, as the run
// executes them: 4.1's gains are static (u = M Kv e, v_cmd = Kp e), the window gains are
// Ts/M and Ts, and (1 - T0v)/s = 1/(s + 1) held over Ts is Ts-exact: b1 = 1 - e^-Ts.
TEST_F(DesignCommand, DiscretePrintsEachLoopsDifferenceEquationsAtTheSampleTime) {
  const std::string k41 = "scenarios/thesis/4_1_step.ini";
  const CommandResult text =
      sliderlab("design " + k41 + " --discrete --controller.sample_time=0.002");
  ASSERT_EQ(text.exit_code, 0) << text.err;
  EXPECT_NE(text.out.find("u[k] = 5 e[k]"), std::string::npos) << text.out;
  EXPECT_NE(text.out.find("w[k] = 0.0004 (u[k-1] + ... + u[k-100])"), std::string::npos)
      << text.out;
  EXPECT_NE(text.out.find("v_cmd[k] = 3 e[k]"), std::string::npos) << text.out;
  const auto loops = design_json(k41 + " --discrete --controller.sample_time=0.002");
  ASSERT_EQ(loops.size(), 2u);
  EXPECT_EQ(loops[0]["window_samples"], 100);
  EXPECT_NEAR(loops[1]["window_gain"].get<double>(), 0.002, kRounding);
  expect_coefficients(loops[1]["equations"]["q"]["b"], {0.0, 1 - std::exp(-0.002)}, "q b");
  expect_coefficients(loops[1]["equations"]["q"]["a"], {1.0, -std::exp(-0.002)}, "q a");
  EXPECT_EQ(sliderlab("design --objective step --K 1 --delay 0.2 --discrete").exit_code, 2);
}

}  // namespace
}  // namespace sliderlab::testing
