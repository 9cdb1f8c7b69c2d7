// Every setting given is used, or said not to be; the run record re-runs anywhere.
#include <gtest/gtest.h>

#include <cstdlib>
#include <filesystem>

#include "cli/cli_support.h"

namespace sliderlab {
namespace {

namespace fs = std::filesystem;

using testing::slurp;
using Result = testing::CommandResult;
using Settings = testing::CommandTest;

const std::string kScenario = "scenarios/thesis/4_1_step.ini";
const std::string kShort = " --scenario.duration=1 --no-plot";

TEST_F(Settings, TheRunRecordRerunsFromAnotherFolderToTheSameBytes) {
  const fs::path first = dir_ / "first";
  ASSERT_EQ(sliderlab("run " + kScenario + kShort + " -q --out '" + first.string() + "'").exit_code,
            0);
  const std::string record = slurp(first / "scenario.ini");
  EXPECT_EQ(record.find("\nrig ="), std::string::npos) << record;
  EXPECT_NE(record.find("b1 = 5"), std::string::npos) << record;  // the rig's keys, inline
  // the record alone, copied far from the scenario and its rig, run from its own folder
  const fs::path elsewhere = dir_ / "elsewhere" / "deeper";
  fs::create_directories(elsewhere);
  fs::copy_file(first / "scenario.ini", elsewhere / "record.ini");
  const std::string command = "cd '" + elsewhere.string() + "' && '" + SLIDERLAB_BINARY +
                              "' run record.ini -q --no-plot --out again 2>'" +
                              (dir_ / "err").string() + "'";
  ASSERT_EQ(std::system(command.c_str()), 0) << slurp(dir_ / "err");
  EXPECT_EQ(slurp(elsewhere / "again/trace.csv"), slurp(first / "trace.csv"));
  // the same keys again, less the comment naming the rig they came from
  ASSERT_EQ(record.rfind("# rig models/thesis_rig.ini: ", 0), 0u) << record;
  EXPECT_EQ(slurp(elsewhere / "again/scenario.ini"), record.substr(record.find('\n') + 1));
}

TEST_F(Settings, ARigThatDoesNotResolveSaysWhereItLooked) {
  const fs::path scenario = write("s.ini", "[scenario]\nrig = rigs/none.ini\n");
  const Result r = sliderlab("run '" + scenario.string() + "'" + kShort);
  EXPECT_EQ(r.exit_code, 2);
  EXPECT_NE(r.err.find(scenario.string() +
                       ": scenario.rig: cannot open rig file 'rigs/none.ini' "
                       "(looked for " +
                       (dir_ / "rigs/none.ini").string() + ", relative to the scenario file " +
                       scenario.string() + ")"),
            std::string::npos)
      << r.err;
}

TEST_F(Settings, ACompareCaseNeverSilentlyBeatsTheCommandLine) {
  const fs::path out = dir_ / "cmp";
  const Result r = sliderlab("compare " + kScenario + kShort + " --observer.enabled=false --out '" +
                             out.string() + "'");
  EXPECT_EQ(r.exit_code, 2);
  EXPECT_EQ(r.err,
            "sliderlab compare: command line: observer.enabled: " + kScenario +
                ": case 'compensated' sets it to true; drop the key or pick cases with --cases\n");
  EXPECT_FALSE(fs::exists(out));
  // with cases that agree, the key stands
  const Result ok =
      sliderlab("compare " + kScenario + kShort +
                " -q --observer.enabled=false --cases=uncompensated --out '" + out.string() + "'");
  EXPECT_EQ(ok.exit_code, 0) << ok.err;
}

TEST_F(Settings, KeysTheRunDoesNotReadAreStatedOnePerLine) {
  const Result r = sliderlab("run " + kScenario + kShort + " --controller.mode=velocity --out '" +
                             (dir_ / "v").string() + "'");
  ASSERT_EQ(r.exit_code, 0) << r.err;
  EXPECT_NE(r.err.find(kScenario + ": position_reference.amplitude: warning: not used: "
                                   "controller.mode = velocity tracks velocity_reference only\n"),
            std::string::npos)
      << r.err;
  EXPECT_NE(r.err.find(kScenario + ": position_loop.K: warning: not used"), std::string::npos);
  EXPECT_NE(r.out.find("  Smith-predictor velocity control, "), std::string::npos) << r.out;
  // a run that reads every key it is given warns of none
  EXPECT_EQ(
      sliderlab("run " + kScenario + kShort + " -q --out '" + (dir_ / "p").string() + "'").err, "");
}

TEST_F(Settings, TheSummaryNamesTheFrictionThatRanNotTheKeySetForIt) {
  const Result r =
      sliderlab("run " + kScenario + kShort +
                " --scenario.rig=models/lugre_rig.ini --friction.zero_speed=stick --out '" +
                (dir_ / "l").string() + "'");
  ASSERT_EQ(r.exit_code, 0) << r.err;
  EXPECT_NE(r.out.find("Smith-predictor position control, lugre friction (dynamic), observer on "
                       "(adaptive, power g(v) = k |v|^mu (Friedland-Park)), 1 s at dt = 0.001 s"),
            std::string::npos)
      << r.out;
  EXPECT_EQ(r.out.find("naive"), std::string::npos) << r.out;
  EXPECT_NE(r.err.find("command line: friction.zero_speed: warning: not used: friction.model = "
                       "lugre is dynamic"),
            std::string::npos)
      << r.err;
}

TEST_F(Settings, AStrayWordNamesItselfAndHowToWriteTheKey) {
  const Result r =
      sliderlab("run " + kScenario + " --observer.k 10 --out '" + (dir_ / "o").string() + "'");
  EXPECT_EQ(r.exit_code, 2);
  EXPECT_EQ(r.err,
            "sliderlab run: command line: unexpected argument '10' after --observer.k: write "
            "--observer.k=10\n");
  EXPECT_FALSE(fs::exists(dir_ / "o"));
  const Result word = sliderlab("compare " + kScenario + " extra");
  EXPECT_EQ(word.exit_code, 2);
  EXPECT_EQ(word.err,
            "sliderlab compare: command line: unexpected argument 'extra': write a scenario key as "
            "--section.key=value\n");
}

TEST_F(Settings, VersionIsTheProjectVersionOfTheBuild) {
  // the version CMakeLists.txt declares, read here on its own
  const std::string cmake = slurp(fs::path(SLIDERLAB_SOURCE_DIR) / "CMakeLists.txt");
  const size_t at = cmake.find("project(sliderlab VERSION ");
  ASSERT_NE(at, std::string::npos);
  const size_t from = at + std::string("project(sliderlab VERSION ").size();
  const std::string version = cmake.substr(from, cmake.find(' ', from) - from);
  const Result r = sliderlab("--version");
  EXPECT_EQ(r.exit_code, 0);
  EXPECT_EQ(r.out, "sliderlab " + version + "\n");
}

}  // namespace
}  // namespace sliderlab
