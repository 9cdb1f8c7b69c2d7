// The guarded entry: every exception that leaves a command becomes one line on stderr,
// "sliderlab COMMAND: message", and the exit code of its kind; nothing aborts.
#include "cli/guarded.h"

#include <gtest/gtest.h>

#include <algorithm>
#include <new>

#include "cli/cli_support.h"
#include "cli/command_line.h"
#include "scenario/scenario.h"

namespace sliderlab {
namespace {

struct Outcome {
  int exit_code = -1;
  std::string err;
};

// runs a command that throws `thrown` through the guarded entry as "demo"
template <typename Thrower>
Outcome guarded(Thrower thrower) {
  ::testing::internal::CaptureStderr();
  Outcome outcome;
  outcome.exit_code = cli::run_guarded("demo",
                                       [&](const std::vector<std::string>&) -> int {
                                         thrower();
                                         return cli::kExitOk;
                                       },
                                       {});
  outcome.err = ::testing::internal::GetCapturedStderr();
  return outcome;
}

TEST(Guarded, ACommandThatReturnsKeepsItsCodeAndPrintsNothing) {
  ::testing::internal::CaptureStderr();
  const int code = cli::run_guarded(
      "demo", [](const std::vector<std::string>& args) { return static_cast<int>(args.size()); },
      {"a", "b", "c"});
  EXPECT_EQ(code, 3);
  EXPECT_EQ(::testing::internal::GetCapturedStderr(), "");
}

TEST(Guarded, BadInputIsExitTwoWithTheCommandNamed) {
  const Outcome usage = guarded([] { throw cli::UsageError("--cases: unknown case 'x'"); });
  EXPECT_EQ(usage.exit_code, cli::kExitBadInput);
  EXPECT_EQ(usage.err, "sliderlab demo: --cases: unknown case 'x'\n");

  const Outcome scenario =
      guarded([] { throw scenario::ScenarioError("a.ini: plant.mass: must be > 0"); });
  EXPECT_EQ(scenario.exit_code, cli::kExitBadInput);
  EXPECT_EQ(scenario.err, "sliderlab demo: a.ini: plant.mass: must be > 0\n");

  // a malformed option value, as the option parser reports it
  const Outcome option = guarded([] { throw boost::program_options::invalid_option_value("abc"); });
  EXPECT_EQ(option.exit_code, cli::kExitBadInput);
  EXPECT_EQ(option.err.rfind("sliderlab demo: ", 0), 0u) << option.err;
  EXPECT_NE(option.err.find("abc"), std::string::npos) << option.err;
}

TEST(Guarded, FailuresAreExitOneWithAClearMessage) {
  const Outcome memory = guarded([] { throw std::bad_alloc(); });
  EXPECT_EQ(memory.exit_code, cli::kExitFailure);
  EXPECT_EQ(memory.err, "sliderlab demo: out of memory\n");

  const Outcome io = guarded([] { throw std::runtime_error("out/trace.csv: disk full"); });
  EXPECT_EQ(io.exit_code, cli::kExitFailure);
  EXPECT_EQ(io.err, "sliderlab demo: out/trace.csv: disk full\n");

  const Outcome odd = guarded([] { throw 42; });
  EXPECT_EQ(odd.exit_code, cli::kExitFailure);
  EXPECT_EQ(odd.err.rfind("sliderlab demo: ", 0), 0u) << odd.err;
  EXPECT_EQ(std::count(odd.err.begin(), odd.err.end(), '\n'), 1) << odd.err;
}

TEST(Guarded, EveryMessageIsOneLineNamingTheCommandOnce) {
  // a library that already names the command ("render: ...") is not named twice
  EXPECT_EQ(cli::one_line("render", "render: width must be even"), "width must be even");
  EXPECT_EQ(cli::one_line("render", "rendered: kept"), "rendered: kept");
  EXPECT_EQ(cli::one_line("demo", "first\nsecond\n"), "first second");
  EXPECT_FALSE(cli::one_line("demo", "").empty());
  const Outcome multi = guarded([] { throw std::runtime_error("ffmpeg said:\nbroken pipe\n"); });
  EXPECT_EQ(multi.err, "sliderlab demo: ffmpeg said: broken pipe\n");
}

// The same convention as a user meets it, from the executable.
using GuardedCli = testing::CommandTest;

TEST_F(GuardedCli, BadInputOfEveryKindIsOneLineNamingTheCommandAndExitTwo) {
  struct Case {
    std::string args;
    std::string prefix;  // how the one line begins
  };
  const std::string scenario = "scenarios/thesis/4_1_step.ini";
  std::vector<Case> cases = {
      {"run " + scenario + " --render-width=abc", "sliderlab run: "},
      {"run " + scenario + " --no-such.key=1", "sliderlab run: command line: unknown key"},
      {"compare " + scenario + " --cases=,", "sliderlab compare: command line: --cases"},
      {"sweep " + scenario, "sliderlab sweep: command line: --grid"},
      {"keys extra", "sliderlab keys: "},
      {"frobnicate", "sliderlab: unknown command 'frobnicate'"},
  };
#ifdef SLIDERLAB_HAVE_RENDER
  cases.push_back({"render '" + (dir_ / "nowhere").string() + "'", "sliderlab render: "});
  cases.push_back({"render scenarios --width=wide", "sliderlab render: "});
  cases.push_back({"render", "sliderlab render: no run directory given"});
#endif
  for (const Case& c : cases) {
    const testing::CommandResult r = sliderlab(c.args);
    EXPECT_EQ(r.exit_code, 2) << c.args << "\n" << r.err;
    EXPECT_EQ(r.err.rfind(c.prefix, 0), 0u) << c.args << "\n" << r.err;
    EXPECT_EQ(std::count(r.err.begin(), r.err.end(), '\n'), 1) << c.args << "\n" << r.err;
    EXPECT_EQ(r.out, "") << c.args;
  }
}

}  // namespace
}  // namespace sliderlab
