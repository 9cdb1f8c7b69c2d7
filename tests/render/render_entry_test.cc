// The renderer in its own executable: `run --render` through sliderlab-render draws the
// same frame bytes as rendering the run's trace in process, and compare's lanes come out
// labelled and ordered as in process; a SIGTERM to sliderlab stops the render child
// (which leaves no partial output) and sliderlab reports it once, exit 143; sliderlab
// itself links no libOSMesa.
#include "render/render_entry.h"

#include <gtest/gtest.h>
#include <signal.h>
#include <sys/wait.h>
#include <unistd.h>

#include <chrono>
#include <cstdio>
#include <thread>

#include "cli/cli_support.h"
#include "render/frame_pipeline.h"
#include "render/render.h"

namespace sliderlab::testing {
namespace {

using Clock = std::chrono::steady_clock;

const std::string kScenario = "scenarios/thesis/4_1_step.ini";
const std::string kSmall = " --render-width=160 --render-height=90 --render-fps=5";

class RenderEntryTest : public CommandTest {
 protected:
  // frame_000000.png ... of dir, as bytes
  static std::vector<std::string> frames(const fs::path& dir) {
    std::vector<std::string> bytes;
    for (int k = 0; fs::exists(dir / render::png_frame_name(k)); ++k)
      bytes.push_back(slurp(dir / render::png_frame_name(k)));
    return bytes;
  }
  // the frames of the lanes rendered in this process with the options --render gives
  std::vector<std::string> in_process(const std::vector<render::Lane>& lanes,
                                      const std::string& name) {
    render::RenderOptions options;
    options.out_dir = dir_ / name;
    options.width = 160;
    options.height = 90;
    options.fps = 5;
    options.video = false;
    render::render_lanes(lanes, options);
    return frames(options.out_dir);
  }
};

TEST_F(RenderEntryTest, RunRenderDrawsTheFramesOfTheTraceAsInProcess) {
  const fs::path out = dir_ / "run";
  const CommandResult r =
      sliderlab("run " + kScenario + " --no-plot --scenario.duration=1 --render" + kSmall +
                " --out '" + out.string() + "'");
  ASSERT_EQ(r.exit_code, 0) << r.err;
  EXPECT_NE(r.out.find("rendered 5 frames"), std::string::npos) << r.out;
  const std::vector<std::string> child = frames(out / "render");
  ASSERT_EQ(child.size(), 5u);
  // the lane is named after the scenario, not after the --out folder
  const std::vector<std::string> own =
      in_process({{"4_1_step", report::read_trace_csv(out / "trace.csv")}}, "in_process");
  EXPECT_EQ(child, own);
}

TEST_F(RenderEntryTest, CompareRenderHasOneLanePerCaseInCaseOrder) {
  const fs::path out = dir_ / "compare";
  const CommandResult r =
      sliderlab("compare " + kScenario + " --no-plot -q --scenario.duration=0.6 --render" + kSmall +
                " --out '" + out.string() + "'");
  ASSERT_EQ(r.exit_code, 0) << r.err;
  EXPECT_EQ(r.out, "") << "--quiet keeps the render quiet too";
  std::vector<render::Lane> lanes;
  for (const char* name : {"no_friction", "uncompensated", "compensated"})
    lanes.push_back({name, report::read_trace_csv(out / name / "trace.csv")});
  EXPECT_EQ(frames(out / "render"), in_process(lanes, "in_process"));
}

TEST_F(RenderEntryTest, SigtermStopsTheRenderChildAndIsReportedOnce) {
  // a run long enough to be caught rendering: 20 s at 30 fps
  const fs::path run = dir_ / "long";
  ASSERT_EQ(sliderlab("run " + kScenario + " --no-plot -q --out '" + run.string() + "'").exit_code,
            0);
  const pid_t parent = ::fork();
  ASSERT_GE(parent, 0);
  if (parent == 0) {
    ::freopen((dir_ / "stderr").c_str(), "w", stderr);
    ::execl(SLIDERLAB_BINARY.c_str(), "sliderlab", "render", run.c_str(), "--width", "320",
            "--height", "180", "--no-video", static_cast<char*>(nullptr));
    ::_exit(127);
  }
  // SIGTERM once the render's staging folder exists (the child is drawing)
  const auto staging = [&] {
    for (const auto& entry : fs::directory_iterator(run))
      if (entry.path().filename().string().rfind(".render.partial-", 0) == 0) return true;
    return false;
  };
  const auto deadline = Clock::now() + std::chrono::seconds(20);
  while (!staging() && Clock::now() < deadline)
    std::this_thread::sleep_for(std::chrono::milliseconds(10));
  ASSERT_TRUE(staging()) << "the render never started";
  ::kill(parent, SIGTERM);
  int status = 0;
  ASSERT_EQ(::waitpid(parent, &status, 0), parent);
  ASSERT_TRUE(WIFEXITED(status));
  EXPECT_EQ(WEXITSTATUS(status), 128 + SIGTERM);
  EXPECT_EQ(slurp(dir_ / "stderr"), "sliderlab render: terminated (SIGTERM)\n");
  EXPECT_FALSE(staging()) << "the child removed its partial output";
  EXPECT_FALSE(fs::exists(run / "render"));
}

TEST_F(RenderEntryTest, SliderlabLinksNoOsmesa) {
  const CommandResult r = [&] {
    const std::string command = "ldd '" + SLIDERLAB_BINARY + "'";
    CommandResult result;
    FILE* pipe = ::popen(command.c_str(), "r");
    char buffer[512];
    while (pipe && std::fgets(buffer, sizeof buffer, pipe)) result.out += buffer;
    result.exit_code = pipe ? ::pclose(pipe) : -1;
    return result;
  }();
  ASSERT_EQ(r.exit_code, 0);
  EXPECT_NE(r.out.find("libc.so"), std::string::npos) << r.out;
  EXPECT_EQ(r.out.find("OSMesa"), std::string::npos) << r.out;
  EXPECT_EQ(r.out.find("LLVM"), std::string::npos) << r.out;
}

}  // namespace
}  // namespace sliderlab::testing
