// `sliderlab analyze` as a user meets it: margins on stdout, Nyquist CSVs, exit 2 on bad input
// with nothing written.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <complex>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <numbers>
#include <sstream>
#include <string>
#include <vector>

#include "app/analyze_bode.h"
#include "cli/cli_support.h"
#include "control/margins.h"
#include "scenario/loop_models.h"
#include "scenario/scenario.h"

namespace sliderlab {
namespace {

namespace fs = std::filesystem;

using testing::slurp;
using Result = testing::CommandResult;
using Analyze = testing::CommandTest;

TEST_F(Analyze, BaselineWritesNyquistCsvAndCriticalGains) {
  const fs::path out = dir_ / "pp";
  const Result r =
      sliderlab("analyze scenarios/thesis/4_2_pp.ini --no-plot --out '" + out.string() + "'");
  ASSERT_EQ(r.exit_code, 0) << r.err;
  EXPECT_NE(r.out.find("velocity loop"), std::string::npos) << r.out;
  EXPECT_NE(r.out.find("position loop"), std::string::npos);
  EXPECT_NE(r.out.find("critical gain    Pp = 3.32411"), std::string::npos) << r.out;
  EXPECT_NE(r.out.find("x0.99 stable, x1.01 unstable"), std::string::npos);
  EXPECT_NE(r.out.find("verdict          stable"), std::string::npos);
  // the verdict names what it covers
  EXPECT_NE(r.out.find("\ncascade: stable (linear model: no friction, no observer; closed-loop "
                       "modes of the position loop)\n"),
            std::string::npos)
      << r.out;
  for (const char* loop : {"velocity", "position"}) {
    const std::string csv = slurp(out / (std::string("nyquist_") + loop + ".csv"));
    ASSERT_EQ(csv.rfind("omega,re,im\n", 0), 0u) << loop;
    // the velocity loop 4 e^{-0.2 s}/s at its first sample
    if (std::string(loop) == "velocity") {
      std::istringstream rows(csv.substr(csv.find('\n') + 1));
      double w = 0, re = 0, im = 0;
      char comma = 0;
      rows >> w >> comma >> re >> comma >> im;
      EXPECT_NEAR(re, -4 * std::sin(0.2 * w) / w, 1e-9);
      EXPECT_NEAR(im, -4 * std::cos(0.2 * w) / w, 1e-6);
    }
  }
  EXPECT_FALSE(fs::exists(out / "nyquist.png"));  // --no-plot
  EXPECT_TRUE(fs::exists(out / "analysis.json"));
}

std::vector<std::vector<double>> read_rows(const std::string& csv, std::string* header) {
  std::istringstream in(csv);
  std::string row;
  std::getline(in, row);
  if (header) *header = row;
  std::vector<std::vector<double>> rows;
  while (std::getline(in, row)) {
    std::vector<double> values;
    std::istringstream cells(row);
    for (std::string cell; std::getline(cells, cell, ',');)
      values.push_back(std::strtod(cell.c_str(), nullptr));
    rows.push_back(values);
  }
  return rows;
}

// The velocity loop of 4.2 is the delayed integrator L = K e^{-Td s}/s, K = 4, Td = 0.2:
// |L| = K/w, arg L = -90 deg - w Td 180/pi, |S| = 1/|1 + L|, |T| = |L|/|1 + L|.
TEST_F(Analyze, BodeDataIsTheClosedFormAndMarksTheMargins) {
  constexpr double K = 4, Td = 0.2, kPi = std::numbers::pi;
  constexpr double kDbTolerance = 1e-8, kPhaseTolerance = 1e-8;  // dB, deg (1e-9 relative L)
  const fs::path out = dir_ / "bode";
  const Result r = sliderlab("analyze scenarios/thesis/4_2_pp.ini --out '" + out.string() + "'");
  ASSERT_EQ(r.exit_code, 0) << r.err;
  std::string header;
  const auto rows = read_rows(slurp(out / "bode_velocity.csv"), &header);
  EXPECT_EQ(header, "omega,L_dB,phase_deg,S_dB,T_dB");
  ASSERT_GT(rows.size(), 200u);
  for (const auto& row : rows) {
    ASSERT_EQ(row.size(), 5u);
    const double w = row[0];
    const std::complex<double> L =
        K * std::exp(std::complex<double>(0, -w * Td)) / std::complex<double>(0, w);
    EXPECT_NEAR(row[1], 20 * std::log10(K / w), kDbTolerance) << w;
    EXPECT_NEAR(row[2], -90 - w * Td * 180 / kPi, kPhaseTolerance) << w;
    EXPECT_NEAR(row[3], -20 * std::log10(std::abs(1.0 + L)), kDbTolerance) << w;
    EXPECT_NEAR(row[4], 20 * std::log10(std::abs(L / (1.0 + L))), kDbTolerance) << w;
  }
  EXPECT_TRUE(fs::exists(out / "bode_position.csv"));
  // margins.csv holds margins() of each loop, bit for bit (shortest round-trip numbers)
  const scenario::Scenario s =
      scenario::load(std::string(SLIDERLAB_SOURCE_DIR) + "/scenarios/thesis/4_2_pp.ini");
  const scenario::ScenarioLoops loops = scenario::loop_models(s);
  const auto margins = read_rows(slurp(out / "margins.csv"), &header);
  EXPECT_EQ(header,
            "loop,gain_margin,gain_margin_dB,phase_crossover_omega,phase_margin_deg,"
            "gain_crossover_omega,delay_margin");
  ASSERT_EQ(margins.size(), 2u);
  const control::Margins velocity = control::margins(loops.velocity.loop());
  // the first cell is the loop's name
  EXPECT_EQ(margins[0][1], velocity.gain_margin);
  EXPECT_EQ(margins[0][3], velocity.phase_crossover_omega);
  EXPECT_EQ(margins[0][4], velocity.phase_margin * 180 / kPi);
  EXPECT_EQ(margins[0][5], velocity.gain_crossover_omega);
  EXPECT_EQ(margins[0][6], velocity.delay_margin);
  EXPECT_EQ(margins[1][1], control::margins(loops.position->loop()).gain_margin);
  // and on paper: GM = pi/(2 K Td) at pi/(2 Td), PM = 90 deg - K Td 180/pi at w = K
  EXPECT_NEAR(margins[0][1], kPi / (2 * K * Td), 1e-9);
  EXPECT_NEAR(margins[0][4], 90 - K * Td * 180 / kPi, 1e-7);
  // the crossovers are rows of the Bode data: the marks sit on the curves
  bool gain_row = false, phase_row = false;
  for (const auto& row : rows) {
    if (row[0] == velocity.gain_crossover_omega) gain_row = std::abs(row[1]) < kDbTolerance;
    if (row[0] == velocity.phase_crossover_omega)
      phase_row = std::abs(row[2] + 180) < kPhaseTolerance;
  }
  EXPECT_TRUE(gain_row);
  EXPECT_TRUE(phase_row);
  // the plot marks the same margins
  std::vector<app::BodeLoop> bode;
  for (const control::LoopModel& loop : {loops.velocity, *loops.position})
    bode.push_back(app::bode_loop(control::analyze(loop)));
  const std::string script = app::bode_script(bode, {"v.csv", "p.csv"}, "t");
  EXPECT_NE(script.find("'GM 5.861 dB'"), std::string::npos) << script;
  EXPECT_NE(script.find("'PM 44.16 deg'"), std::string::npos) << script;
  if (std::system("command -v gnuplot >/dev/null 2>&1") == 0) {
    EXPECT_TRUE(fs::exists(out / "bode.png"));
  }
}

TEST_F(Analyze, JsonAndOverridesReachTheScenario) {
  const Result r =
      sliderlab("analyze scenarios/thesis/4_2_pp.ini --json --no-plot --out '" +
                (dir_ / "j").string() + "' --controller.mode=velocity --velocity_loop.P=8");
  ASSERT_EQ(r.exit_code, 0) << r.err;
  EXPECT_NE(r.out.find("\"loop\":\"velocity\""), std::string::npos) << r.out;
  EXPECT_EQ(r.out.find("\"loop\":\"position\""), std::string::npos);
  EXPECT_NE(r.out.find("\"stable\":false"), std::string::npos);  // 8 > pi/(2 Td)
}

TEST_F(Analyze, BadInputIsOneLineExitTwoAndWritesNothing) {
  const fs::path out = dir_ / "never";
  for (const std::string& args :
       {std::string("scenarios/thesis/4_2_pp.ini --plant.mass=-1"),
        std::string("scenarios/thesis/4_2_pp.ini --plant.nonsense=1"),
        std::string("scenarios/thesis/no_such_file.ini"), std::string("")}) {
    SCOPED_TRACE(args);
    const Result r = sliderlab("analyze " + args + " --out '" + out.string() + "'");
    EXPECT_EQ(r.exit_code, 2);
    EXPECT_EQ(std::count(r.err.begin(), r.err.end(), '\n'), 1) << r.err;
    EXPECT_TRUE(r.out.empty()) << r.out;
    EXPECT_FALSE(fs::exists(out));
  }
  const Result mass =
      sliderlab("analyze scenarios/thesis/4_2_pp.ini --plant.mass=-1 --out '" + out.string() + "'");
  EXPECT_NE(mass.err.find("plant.mass"), std::string::npos) << mass.err;
  const Result file = sliderlab("analyze scenarios/thesis/no_such_file.ini");
  EXPECT_NE(file.err.find("no_such_file.ini"), std::string::npos) << file.err;
}

}  // namespace
}  // namespace sliderlab
