// The renderer in its own executable: `run --render` through sliderlab-render draws the
// same frame bytes as rendering the run's trace in process, and compare's lanes come out
// labelled and ordered as in process; a long render shows its progress; a SIGTERM to sliderlab
// stops the render child (which leaves no partial output) and sliderlab reports it once, exit 143;
// sliderlab itself links no libOSMesa.
#include "cli/render_entry.h"

#include <gtest/gtest.h>
#include <signal.h>
#include <sys/wait.h>
#include <unistd.h>

#include <chrono>
#include <cstdio>
#include <string>
#include <thread>

#include "cli/cli_support.h"
#include "render/frame_pipeline.h"
#include "render/render.h"

namespace sliderlab::testing {
namespace {

using Clock = std::chrono::steady_clock;

const std::string kScenario = "scenarios/thesis/4_1_step.ini";
const std::string kSmall = " --render-width=160 --render-height=90 --render-fps=5";

// a render's staging folder (".render.partial-...") in folder
bool partial_render_in(const fs::path& folder) {
  if (!fs::is_directory(folder)) return false;
  for (const auto& entry : fs::directory_iterator(folder))
    if (entry.path().filename().string().rfind(".render.partial-", 0) == 0) return true;
  return false;
}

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

// a render of more than a second says how far it is on a terminal's stderr, ending with
// every frame (1200 PNG frames at 640x360 take several seconds at the ~230 fps measured
// here); script(1) gives the render a real terminal and copies what it shows to stdout
TEST_F(RenderEntryTest, ALongRenderShowsItsProgressToTheLastFrame) {
  const fs::path out = dir_ / "run";
  ASSERT_EQ(sliderlab("run " + kScenario + " --no-plot -q --out '" + out.string() + "'").exit_code,
            0);
  const std::string render = "'" + SLIDERLAB_BINARY + "' render '" + out.string() +
                             "' --no-video --width 640 --height 360 --fps 60";
  const fs::path shown = dir_ / "terminal.txt";
  const std::string command =
      "script -qec \"" + render + "\" /dev/null >'" + shown.string() + "' 2>&1";
  ASSERT_EQ(std::system(command.c_str()), 0) << slurp(shown);
  EXPECT_NE(slurp(shown).find("render: 1200/1200 frames"), std::string::npos) << slurp(shown);
}

TEST_F(RenderEntryTest, CompareRenderHasOneLanePerCaseInCaseOrder) {
  const fs::path out = dir_ / "compare";
  const CommandResult r = sliderlab("compare " + kScenario +
                                    " --cases no_friction,uncompensated,compensated --no-plot -q "
                                    "--scenario.duration=0.6 --render" +
                                    kSmall + " --out '" + out.string() + "'");
  ASSERT_EQ(r.exit_code, 0) << r.err;
  EXPECT_EQ(r.out, "") << "--quiet keeps the render quiet too";
  std::vector<render::Lane> lanes;
  for (const char* name : {"no_friction", "uncompensated", "compensated"})
    lanes.push_back({name, report::read_trace_csv(out / name / "trace.csv")});
  EXPECT_EQ(frames(out / "render"), in_process(lanes, "in_process"));
}

// Starts `sliderlab ARGS` (stderr to dir/stderr), sends it SIGTERM once `partial` shows a
// render under way in `folder`, and returns its exit status.
int terminate_while_rendering(const std::string& args, const fs::path& folder,
                              const fs::path& stderr_file) {
  const pid_t sliderlab = ::fork();
  if (sliderlab == 0) {
    const std::string command =
        "exec '" + SLIDERLAB_BINARY + "' " + args + " 2>'" + stderr_file.string() + "'";
    ::execl("/bin/sh", "sh", "-c", command.c_str(), static_cast<char*>(nullptr));
    ::_exit(127);
  }
  const auto deadline = Clock::now() + std::chrono::seconds(30);
  while (!partial_render_in(folder) && Clock::now() < deadline)
    std::this_thread::sleep_for(std::chrono::milliseconds(10));
  EXPECT_TRUE(partial_render_in(folder)) << "the render never started: " << args;
  ::kill(sliderlab, SIGTERM);
  int status = 0;
  ::waitpid(sliderlab, &status, 0);
  return WIFEXITED(status) ? WEXITSTATUS(status) : -1;
}

TEST_F(RenderEntryTest, SigtermStopsTheRenderChildAndIsReportedOnce) {
  // runs long enough to be caught rendering: 20 s at 30 fps
  const fs::path run = dir_ / "long";
  ASSERT_EQ(sliderlab("run " + kScenario + " --no-plot -q --out '" + run.string() + "'").exit_code,
            0);
  const fs::path again = dir_ / "again";
  const struct {
    std::string command, args;
    fs::path folder;
  } cases[] = {
      {"render", "render '" + run.string() + "' --width 320 --height 180 --no-video", run},
      {"run",
       "run '" + SLIDERLAB_SOURCE_DIR + "/" + kScenario +
           "' --no-plot -q --render --render-width=320 --render-height=180 --out '" +
           again.string() + "'",
       again},
  };
  for (const auto& c : cases) {
    const fs::path err = dir_ / (c.command + ".stderr");
    EXPECT_EQ(terminate_while_rendering(c.args, c.folder, err), 128 + SIGTERM) << c.command;
    EXPECT_EQ(slurp(err), "sliderlab " + c.command + ": terminated (SIGTERM)\n");
    EXPECT_FALSE(partial_render_in(c.folder)) << "the child removed its partial output";
    EXPECT_FALSE(fs::exists(c.folder / "render")) << c.command;
  }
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
