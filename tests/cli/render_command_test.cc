// `sliderlab render` as a user runs it: --at T writes the one frame at T (the frame size
// asked for, where the help says) and refuses a T outside the traces with a one-line
// error and no file; a sweep folder renders its kept points as lanes, or says to run the
// sweep with --traces when it kept none.
#include <gtest/gtest.h>

#include <algorithm>
#include <filesystem>
#include <fstream>
#include <string>

#include "cli/cli_support.h"
#include "cli/exit_codes.h"

#ifdef SLIDERLAB_HAVE_RENDER
#include "render/image.h"

namespace sliderlab::testing {
namespace {

using cli::kExitBadInput;
using cli::kExitOk;

constexpr const char* kSmall = " --width 320 --height 180";

class RenderCommandTest : public CommandTest {
 protected:
  // a run folder whose trace spans [0, 1] s in 11 rows
  fs::path run_folder(const std::string& name) {
    const fs::path dir = dir_ / name;
    fs::create_directories(dir);
    std::ofstream trace(dir / "trace.csv");
    trace << "t,r_p,r_v,v_ref,p,v,u,u_delayed,F,F_hat,a_hat,d,F_comp\n";
    for (int k = 0; k <= 10; ++k)
      trace << 0.1 * k << ",0.5,0,0," << 0.05 * k << ",0.5,3,3," << (k % 2 ? 6 : -6)
            << ",1,0,0,0\n";
    return dir;
  }
};

TEST_F(RenderCommandTest, AtWritesOneFrameOfTheAskedSizeBesideTheTrace) {
  const fs::path run = run_folder("run");
  const CommandResult result = sliderlab("render '" + run.string() + "' --at 0.35" + kSmall);
  ASSERT_EQ(result.exit_code, kExitOk) << result.err;
  const fs::path png = run / "frame_at_0.350.png";
  EXPECT_NE(result.out.find(png.string()), std::string::npos) << result.out;
  const render::Image image = render::read_png(png);
  EXPECT_EQ(image.width, 320);
  EXPECT_EQ(image.height, 180);
  EXPECT_FALSE(fs::exists(run / "render")) << "no frame sequence";
  // --out names the file
  const fs::path named = dir_ / "snap.png";
  ASSERT_EQ(
      sliderlab("render '" + run.string() + "' --at 1 --out '" + named.string() + "'" + kSmall)
          .exit_code,
      kExitOk);
  EXPECT_EQ(render::read_png(named).width, 320);
}

TEST_F(RenderCommandTest, AtOutsideTheTracesIsABadInputNamingTheRange) {
  const fs::path run = run_folder("run");
  for (const char* at : {"1.5", "-0.1"}) {
    const CommandResult result = sliderlab("render '" + run.string() + "' --at " + at + kSmall);
    EXPECT_EQ(result.exit_code, kExitBadInput) << at;
    EXPECT_NE(result.err.find("is outside the traces' time range [0, 1] s"), std::string::npos)
        << result.err;
    EXPECT_EQ(std::count(result.err.begin(), result.err.end(), '\n'), 1) << result.err;
  }
  for (const fs::directory_entry& entry : fs::directory_iterator(run))
    EXPECT_EQ(entry.path().filename(), "trace.csv") << "nothing written";
  // options of a frame sequence do not apply to one frame
  const CommandResult fps = sliderlab("render '" + run.string() + "' --at 0.5 --fps 10");
  EXPECT_EQ(fps.exit_code, kExitBadInput);
  EXPECT_NE(fps.err.find("--fps"), std::string::npos) << fps.err;
}

TEST_F(RenderCommandTest, SweepFolderRendersItsKeptPointsAsLanes) {
  const fs::path sweep = dir_ / "sweep";
  const std::string grid =
      " scenarios/thesis/4_1_step.ini --grid observer.k=1,20 "
      "--scenario.duration=0.5 --quiet --out '" +
      sweep.string() + "'";
  ASSERT_EQ(sliderlab("sweep" + grid + " --traces").exit_code, kExitOk);
  const CommandResult result = sliderlab("render '" + sweep.string() + "' --at 0.25" + kSmall);
  ASSERT_EQ(result.exit_code, kExitOk) << result.err;
  EXPECT_NE(result.out.find("of 2 lanes"), std::string::npos) << result.out;
  EXPECT_EQ(render::read_png(sweep / "frame_at_0.250.png").height, 180);
}

TEST_F(RenderCommandTest, SweepFolderWithoutTracesSaysToKeepThem) {
  const fs::path sweep = dir_ / "sweep";
  ASSERT_EQ(sliderlab("sweep scenarios/thesis/4_1_step.ini --grid observer.k=1,20 "
                      "--scenario.duration=0.5 --quiet --out '" +
                      sweep.string() + "'")
                .exit_code,
            kExitOk);
  const CommandResult result = sliderlab("render '" + sweep.string() + "' --no-video");
  EXPECT_EQ(result.exit_code, kExitBadInput);
  EXPECT_NE(result.err.find("run the sweep with --traces"), std::string::npos) << result.err;
  EXPECT_FALSE(fs::exists(sweep / "render"));
}

}  // namespace
}  // namespace sliderlab::testing
#endif
