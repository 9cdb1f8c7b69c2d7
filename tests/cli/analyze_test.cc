// `sliderlab analyze` as a user meets it: margins on stdout, Nyquist CSVs, exit 2 on bad input
// with nothing written.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <sstream>

#include "cli/cli_support.h"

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
