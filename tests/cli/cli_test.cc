// The sliderlab executable as a user meets it: exit codes, one-line errors, outputs.
#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <nlohmann/json.hpp>
#include <sstream>

#include "cli/cli_support.h"
#include "report/trace.h"

namespace sliderlab {
namespace {

namespace fs = std::filesystem;

using testing::slurp;
using Result = testing::CommandResult;
using Cli = testing::CommandTest;

const std::string kScenario = "scenarios/thesis/4_1_step.ini";

TEST_F(Cli, RunWritesTraceMetricsAndScenarioRecord) {
  const fs::path out = dir_ / "run";
  const Result r = sliderlab("run " + kScenario + " --out '" + out.string() + "' --no-plot");
  ASSERT_EQ(r.exit_code, 0) << r.err;
  const sim::Trace trace = report::read_trace_csv(out / "trace.csv");
  EXPECT_EQ(trace.rows.size(), 20000u);
  // the summary prints metrics.json's IAE to four digits, in the error's unit times s
  const double iae = nlohmann::json::parse(slurp(out / "metrics.json"))["iae"].get<double>();
  char expected[64];
  std::snprintf(expected, sizeof expected, "tracking: iae %.4g m s, ", iae);
  EXPECT_NE(r.out.find(expected), std::string::npos) << r.out;
  EXPECT_NE(slurp(out / "metrics.json").find("\"diverged\": false"), std::string::npos);
  EXPECT_NE(slurp(out / "scenario.ini").find("mass = 5"), std::string::npos);
  const std::string header = slurp(out / "trace.csv").substr(0, 80);
  EXPECT_EQ(header.rfind("t,r_p,r_v,v_ref,p,v,u,u_delayed,F,F_hat,a_hat,d", 0), 0u) << header;
}

TEST_F(Cli, SameScenarioGivesIdenticalBytes) {
  ASSERT_EQ(sliderlab("run " + kScenario + " -q --no-plot --out '" + (dir_ / "a").string() + "'")
                .exit_code,
            0);
  ASSERT_EQ(sliderlab("run " + kScenario + " -q --no-plot --out '" + (dir_ / "b").string() + "'")
                .exit_code,
            0);
  EXPECT_EQ(slurp(dir_ / "a/trace.csv"), slurp(dir_ / "b/trace.csv"));
  EXPECT_EQ(slurp(dir_ / "a/metrics.json"), slurp(dir_ / "b/metrics.json"));
}

TEST_F(Cli, CompareRunsTheThreeCasesAndTabulatesThem) {
  const fs::path out = dir_ / "cmp";
  const Result r = sliderlab("compare " + kScenario +
                             " --cases no_friction,uncompensated,compensated --no-plot --out '" +
                             out.string() + "'");
  ASSERT_EQ(r.exit_code, 0) << r.err;
  for (const char* name : {"no_friction", "uncompensated", "compensated"}) {
    EXPECT_TRUE(fs::exists(out / name / "trace.csv")) << name;
    EXPECT_NE(slurp(out / "comparison.md").find(std::string("| ") + name + " |"),
              std::string::npos);
  }
  const std::string csv = slurp(out / "comparison.csv");
  EXPECT_EQ(csv.rfind("case,iae,ise,settling_time_2pct", 0), 0u);
  EXPECT_EQ(std::count(csv.begin(), csv.end(), '\n'), 4);
}

TEST_F(Cli, BadInputGivesOneLineNamingFileAndKeyExitTwoAndNoOutput) {
  struct Case {
    std::string args;
    std::string needle;
  };
  const fs::path bad = write("bad.ini", "[scenario]\nrig = " + std::string(SLIDERLAB_SOURCE_DIR) +
                                            "/models/thesis_rig.ini\n[plant]\nmass = -5\n");
  const fs::path unknown = write("unknown.ini", "[plant]\nmasss = 5\n");
  const fs::path wrong_type = write("type.ini", "[observer]\nk = five\n");
  const std::vector<Case> cases = {
      {"run '" + unknown.string() + "'", unknown.string() + ": unknown key 'plant.masss'"},
      {"run '" + wrong_type.string() + "'", wrong_type.string() + ": observer.k: 'five'"},
      {"run '" + bad.string() + "'", "plant.mass: must be > 0"},
      {"run " + kScenario + " --plant.delay=-0.2", "command line: plant.delay: must be >= 0"},
      {"run " + kScenario + " --scenario.dt=0", "command line: scenario.dt: must be > 0"},
      {"run " + kScenario + " --scenario.duration=inf", "scenario.duration: 'inf' is not a finite"},
      {"run " + kScenario + " --plant.delay=0.0005", "not a whole number of ticks"},
      {"run " + kScenario + " --no-such.key=1", "command line: unknown key 'no-such.key'"},
      {"run missing.ini", "missing.ini: cannot open scenario file"},
      {"run scenarios", "scenarios: is a folder, not a scenario file"},
      {"run '" + write("garbage.ini", std::string("\x01\x02\r[x\x7f").c_str()).string() + "'",
       "contains an invalid line"},
      {"run", "missing SCENARIO.ini"},
      {"compare " + kScenario + " --cases=sideways", "--cases: unknown case 'sideways'"},
      {"frobnicate", "unknown command 'frobnicate'"},
  };
  for (const Case& c : cases) {
    const fs::path out = dir_ / "out";
    const Result r = sliderlab(c.args + " --out '" + out.string() + "'");
    EXPECT_EQ(r.exit_code, 2) << c.args << "\n" << r.err;
    EXPECT_NE(r.err.find(c.needle), std::string::npos) << c.args << "\n" << r.err;
    EXPECT_EQ(std::count(r.err.begin(), r.err.end(), '\n'), 1) << r.err;
    // the line names the command it came from
    const std::string command = c.args.substr(0, c.args.find(' '));
    const std::string from =
        command == "frobnicate" ? "sliderlab: " : "sliderlab " + command + ": ";
    EXPECT_EQ(r.err.rfind(from, 0), 0u) << r.err;
    EXPECT_FALSE(fs::exists(out)) << c.args;
  }
}

TEST_F(Cli, DivergingRunKeepsItsTraceAndExitsThree) {
  // a predictor that ignores the 0.2 s delay with K Td = 2 > pi/2: the loop is unstable
  const fs::path out = dir_ / "div";
  const Result r = sliderlab("run " + kScenario + " --no-plot --out '" + out.string() +
                             "' --controller.model_delay=0 --velocity_loop.K=10");
  EXPECT_EQ(r.exit_code, 3) << r.err;
  EXPECT_NE(r.out.find("DIVERGED"), std::string::npos);
  const sim::Trace trace = report::read_trace_csv(out / "trace.csv");
  EXPECT_LT(trace.rows.size(), 20000u);
  EXPECT_GT(trace.rows.size(), 1000u);
  EXPECT_NE(slurp(out / "metrics.json").find("\"diverged\": true"), std::string::npos);
  // nothing half-written is left behind
  for (const auto& entry : fs::directory_iterator(out))
    EXPECT_EQ(entry.path().filename().string().find(".partial"), std::string::npos);
}

TEST_F(Cli, FrictionCommandWritesTheSteadyCurveAndForDynamicModelsTheLoop) {
  const fs::path out = dir_ / "thesis";
  ASSERT_EQ(sliderlab("friction models/thesis_rig.ini --no-plot --points 5 --v-max 1 --out '" +
                      out.string() + "'")
                .exit_code,
            0);
  // (4.1) at v = -1, -0.5, 0.5, 1: (5 + e^{-|v|} + |v|) sgn(v)
  const std::string curve = slurp(out / "curve.csv");
  EXPECT_EQ(curve.rfind("v,F\n", 0), 0u);
  EXPECT_NE(curve.find("1," + std::to_string(6 + std::exp(-1.0)).substr(0, 6)), std::string::npos)
      << curve;
  EXPECT_FALSE(fs::exists(out / "hysteresis.csv"));
  const fs::path lugre = dir_ / "lugre";
  ASSERT_EQ(
      sliderlab("friction models/lugre_rig.ini --no-plot --out '" + lugre.string() + "'").exit_code,
      0);
  EXPECT_EQ(slurp(lugre / "hysteresis.csv").rfind("x,F\n", 0), 0u);
  const Result bad = sliderlab("friction models/lugre_rig.ini --friction.sigma0=-1 --out '" +
                               (dir_ / "bad").string() + "'");
  EXPECT_EQ(bad.exit_code, 2);
  EXPECT_NE(bad.err.find("friction.sigma0"), std::string::npos) << bad.err;
  EXPECT_FALSE(fs::exists(dir_ / "bad"));
}

#ifdef SLIDERLAB_HAVE_RENDER
TEST_F(Cli, RunRenderWritesFramesAndAVideoOfTheRun) {
  const fs::path out = dir_ / "rendered";
  const Result r =
      sliderlab("run " + kScenario + " --no-plot --scenario.duration=1 --render --out '" +
                out.string() + "'");
  ASSERT_EQ(r.exit_code, 0) << r.err;
  // 1 s at 30 fps: frames at t = 0, 1/30, ..., up to the trace's last row (t = 0.999 s)
  EXPECT_TRUE(fs::exists(out / "render/frame_000000.png"));
  EXPECT_TRUE(fs::exists(out / "render/frame_000029.png"));
  EXPECT_FALSE(fs::exists(out / "render/frame_000030.png"));
  EXPECT_GT(fs::file_size(out / "render/video.mp4"), 1000u);
  // render options are checked before anything is written
  const Result bad = sliderlab("run " + kScenario + " --render --render-width=0 --out '" +
                               (dir_ / "bad").string() + "'");
  EXPECT_EQ(bad.exit_code, 2);
  EXPECT_NE(bad.err.find("--render-*: render: width"), std::string::npos) << bad.err;
  EXPECT_FALSE(fs::exists(dir_ / "bad"));
  // and `sliderlab render` replays the same folder
  const Result again =
      sliderlab("render '" + out.string() + "' --no-video --width 320 --height 180 --out '" +
                (dir_ / "again").string() + "'");
  ASSERT_EQ(again.exit_code, 0) << again.err;
  EXPECT_TRUE(fs::exists(dir_ / "again/frame_000029.png"));
}

#endif

TEST_F(Cli, SweepTabulatesEveryGridPointWithTheMetricsOfItsRun) {
  const fs::path out = dir_ / "sweep";
  const Result r =
      sliderlab("sweep " + kScenario + " --grid observer.k=5,10 --grid observer.mu=1.2 " +
                "--traces --out '" + out.string() + "'");
  ASSERT_EQ(r.exit_code, 0) << r.err;
  const std::string csv = slurp(out / "sweep.csv");
  EXPECT_EQ(csv.rfind("point,observer.k,observer.mu,iae,", 0), 0u) << csv;
  EXPECT_EQ(std::count(csv.begin(), csv.end(), '\n'), 3);
  // the k = 5 point is the scenario itself: the same IAE as a plain run, to the last digit
  const fs::path single = dir_ / "single";
  ASSERT_EQ(
      sliderlab("run " + kScenario + " -q --no-plot --out '" + single.string() + "'").exit_code, 0);
  const std::string metrics = slurp(single / "metrics.json");
  const size_t at = metrics.find("\"iae\": ") + 7;
  const std::string iae = metrics.substr(at, metrics.find(',', at) - at);
  EXPECT_NE(csv.find("\n0,5,1.2," + iae + ","), std::string::npos) << iae << "\n" << csv;
  EXPECT_EQ(slurp(out / "point_000/metrics.json"), metrics);
  // a grid key is checked like any other
  const Result bad = sliderlab("sweep " + kScenario + " --grid observer.kk=1 --out '" +
                               (dir_ / "bad").string() + "'");
  EXPECT_EQ(bad.exit_code, 2);
  EXPECT_NE(bad.err.find("--grid: unknown key 'observer.kk'"), std::string::npos) << bad.err;
  EXPECT_FALSE(fs::exists(dir_ / "bad"));
}

TEST_F(Cli, HelpNamesEveryCommandAndEachCommandHasItsOwn) {
  const Result help = sliderlab("--help");
  ASSERT_EQ(help.exit_code, 0);
  std::vector<std::string> commands = {"run",     "compare",  "sweep", "design",
                                       "analyze", "friction", "keys"};
#ifdef SLIDERLAB_HAVE_RENDER
  commands.push_back("render");
#endif
  for (const std::string& command : commands) {
    EXPECT_NE(help.out.find(std::string("  ") + command + " "), std::string::npos) << command;
    const Result own = sliderlab(command + " --help");
    EXPECT_EQ(own.exit_code, 0) << command << ": " << own.err;
    EXPECT_FALSE(own.out.empty()) << command;
  }
  EXPECT_EQ(sliderlab("").exit_code, 2);
}

TEST_F(Cli, KeysListsEveryKeyWithDefaultAndUnit) {
  const Result r = sliderlab("keys");
  ASSERT_EQ(r.exit_code, 0);
  EXPECT_NE(r.out.find("plant.mass"), std::string::npos);
  EXPECT_NE(r.out.find("kg"), std::string::npos);
  EXPECT_NE(r.out.find("observer.compensation"), std::string::npos);
}

class GeneratedReference : public Cli {
 protected:
  // docs/reference/NAME.md is `sliderlab NAME --markdown`, which takes no other word;
  // returns the page
  std::string expect_generated(const std::string& name) {
    const Result markdown = sliderlab(name + " --markdown");
    EXPECT_EQ(markdown.exit_code, 0) << markdown.err;
    const std::string page = "docs/reference/" + name + ".md";
    EXPECT_EQ(testing::slurp(SLIDERLAB_SOURCE_DIR + "/" + page), markdown.out)
        << "regenerate with: build/sliderlab " << name << " --markdown >" << page;
    EXPECT_EQ(sliderlab(name + " --markdown extra").exit_code, 2);
    return markdown.out;
  }
};

// and the key reference has a row for every key the plain listing gives
TEST_F(GeneratedReference, KeysAreTheKeyTable) {
  const std::string markdown = expect_generated("keys");
  const Result plain = sliderlab("keys");
  ASSERT_EQ(plain.exit_code, 0);
  std::istringstream lines(plain.out);
  std::string line;
  std::getline(lines, line);  // the heading
  int listed = 0;
  while (std::getline(lines, line) && !line.empty()) {
    ++listed;
    const std::string key = line.substr(0, line.find(' '));
    EXPECT_NE(markdown.find("| `" + key + "` |"), std::string::npos) << key;
  }
  EXPECT_GT(listed, 100);
}

TEST_F(GeneratedReference, MetricsAreTheMetricTable) {
  expect_generated("metrics");
  const Result plain = sliderlab("metrics");
  ASSERT_EQ(plain.exit_code, 0);
  EXPECT_NE(plain.out.find("iae "), std::string::npos);
}

}  // namespace
}  // namespace sliderlab
