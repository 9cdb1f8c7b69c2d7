// What `sliderlab render` leaves on disk: a complete PNG sequence holding exactly the frames
// the renderer draws, an mp4 with the expected frame count and duration, identical output
// on a second run, and on bad input a one-line error and nothing at all.
#include <gtest/gtest.h>
#include <sys/stat.h>

#include <algorithm>
#include <cstdio>
#include <cstdlib>
#include <fstream>
#include <sstream>

#include "cli/guarded.h"
#include "cli/render_entry.h"
#include "render/ffmpeg_pipe.h"
#include "render/frame_pipeline.h"
#include "render/frame_renderer.h"
#include "render/image.h"
#include "render/render.h"
#include "render_test_support.h"

namespace sliderlab::render {
namespace {

namespace fs = std::filesystem;
using testing::ScratchDir;
using testing::three_lanes;

std::string slurp(const fs::path& path) {
  std::ifstream in(path, std::ios::binary);
  std::stringstream buffer;
  buffer << in.rdbuf();
  return buffer.str();
}

// Writes lanes as `sliderlab compare` does: comparison.csv plus one folder per case.
fs::path write_compare_dir(const fs::path& dir, const std::vector<Lane>& lanes) {
  fs::create_directories(dir);
  std::ofstream(dir / "comparison.csv") << "case,iae\n";
  for (const Lane& lane : lanes) {
    fs::create_directories(dir / lane.label);
    report::write_trace_csv(lane.trace, dir / lane.label / "trace.csv");
  }
  return dir;
}

struct Cli {
  int code = -1;
  std::string out;
  std::string err;
};

Cli render_cli(const std::vector<std::string>& args) {
  ::testing::internal::CaptureStdout();
  ::testing::internal::CaptureStderr();
  Cli cli;
  cli.code = sliderlab::cli::run_guarded("render", render_command_main, args);
  cli.out = ::testing::internal::GetCapturedStdout();
  cli.err = ::testing::internal::GetCapturedStderr();
  return cli;
}

// ffprobe's count of decoded frames and the container's duration, s.
std::pair<int, double> probe(const fs::path& video) {
  const std::string command =
      "ffprobe -v error -count_frames -select_streams v:0 "
      "-show_entries stream=nb_read_frames:format=duration "
      "-of default=noprint_wrappers=1 '" +
      video.string() + "'";
  FILE* pipe = ::popen(command.c_str(), "r");
  if (!pipe) return {-1, -1};
  std::string text;
  char buffer[256];
  while (std::fgets(buffer, sizeof buffer, pipe)) text += buffer;
  ::pclose(pipe);
  int frames = -1;
  double duration = -1;
  std::istringstream lines(text);
  std::string line;
  while (std::getline(lines, line)) {
    if (line.rfind("nb_read_frames=", 0) == 0) frames = std::stoi(line.substr(15));
    if (line.rfind("duration=", 0) == 0) duration = std::stod(line.substr(9));
  }
  return {frames, duration};
}

// Only the named entries are left in dir (no staging folders, no partial files).
std::vector<std::string> entries(const fs::path& dir) {
  std::vector<std::string> names;
  for (const auto& entry : fs::directory_iterator(dir)) names.push_back(entry.path().filename());
  std::sort(names.begin(), names.end());
  return names;
}

const std::vector<std::string> kSmall = {"--width", "320", "--height", "180", "--fps", "10"};

std::vector<std::string> with_small(std::vector<std::string> args) {
  args.insert(args.end(), kSmall.begin(), kSmall.end());
  return args;
}

TEST(RenderOutput, CompareDirBecomesThreeLanesOfPngsAndAnMp4) {
  if (!util::find_program("ffmpeg") || !util::find_program("ffprobe")) GTEST_SKIP() << "no ffmpeg";
  ScratchDir scratch;
  const fs::path compare = write_compare_dir(scratch.path() / "compare", three_lanes());
  const Cli cli = render_cli(with_small({compare.string()}));
  ASSERT_EQ(cli.code, 0) << cli.err;
  EXPECT_EQ(cli.err, "");
  const fs::path out = compare / "render";
  // 2 s at 10 fps, both ends: 21 frames
  for (int k = 0; k < 21; ++k) EXPECT_TRUE(fs::exists(out / png_frame_name(k))) << k;
  EXPECT_FALSE(fs::exists(out / png_frame_name(21)));
  const auto [frames, duration] = probe(out / "video.mp4");
  EXPECT_EQ(frames, 21);
  EXPECT_NEAR(duration, 2.1, 0.05);
  EXPECT_EQ(entries(compare), (std::vector<std::string>{"comparison.csv", "compensated",
                                                        "no_friction", "render", "uncompensated"}));

  // the files hold exactly the frames the renderer draws, in order, lanes in case order
  RenderOptions options;
  options.width = 320;
  options.height = 180;
  options.fps = 10;
  FrameRenderer renderer(load_lanes({compare}), options);
  Image expected;
  for (const int k : {0, 9, 20}) {
    renderer.render_frame(k, expected);
    const Image written = read_png(out / png_frame_name(k));
    EXPECT_EQ(written.width, 320);
    EXPECT_EQ(written.height, 180);
    EXPECT_EQ(written.rgb, expected.rgb) << "frame " << k;
  }
  const std::vector<Lane> lanes = load_lanes({compare});
  ASSERT_EQ(lanes.size(), 3u);
  EXPECT_EQ(lanes[0].label, "no_friction");
  EXPECT_EQ(lanes[1].label, "uncompensated");
  EXPECT_EQ(lanes[2].label, "compensated");
}

TEST(RenderOutput, SecondRenderGivesIdenticalFiles) {
  ScratchDir scratch;
  const fs::path compare = write_compare_dir(scratch.path() / "compare", three_lanes());
  const std::vector<std::string> args =
      with_small({compare.string(), "--no-video", "--end", "0.5"});
  ASSERT_EQ(render_cli(args).code, 0);
  std::vector<std::string> first;
  for (int k = 0; k < 6; ++k) first.push_back(slurp(compare / "render" / png_frame_name(k)));
  ASSERT_EQ(render_cli(args).code, 0);  // replaces the earlier render
  for (int k = 0; k < 6; ++k)
    EXPECT_EQ(slurp(compare / "render" / png_frame_name(k)), first[static_cast<size_t>(k)]) << k;
  EXPECT_EQ(entries(compare / "render").size(), 6u);
}

TEST(RenderOutput, RunDirsAreLanesLabelledByFolder) {
  ScratchDir scratch;
  const std::vector<Lane> lanes = three_lanes();
  std::vector<fs::path> dirs;
  for (const Lane& lane : {lanes[2], lanes[0]}) {
    dirs.push_back(scratch.path() / ("run_" + lane.label));
    fs::create_directories(dirs.back());
    report::write_trace_csv(lane.trace, dirs.back() / "trace.csv");
  }
  const std::vector<Lane> loaded = load_lanes({dirs[0].string() + "/", dirs[1]});
  ASSERT_EQ(loaded.size(), 2u);
  EXPECT_EQ(loaded[0].label, "run_compensated");
  EXPECT_EQ(loaded[1].label, "run_no_friction");

  const fs::path out = scratch.path() / "elsewhere" / "frames";
  const Cli cli = render_cli(with_small(
      {dirs[0].string(), dirs[1].string(), "--out", out.string(), "--no-video", "--speed", "4"}));
  ASSERT_EQ(cli.code, 0) << cli.err;
  EXPECT_EQ(entries(out).size(), 6u);  // 2 s at 4 sim s per video s, 10 fps: 0, 0.4 .. 2.0
  EXPECT_FALSE(fs::exists(dirs[0] / "render"));
}

TEST(RenderOutput, SweepDirBecomesItsKeptPointsLabelledWithTheirGridValues) {
  ScratchDir scratch;
  const fs::path sweep = scratch.path() / "sweep";
  fs::create_directories(sweep);
  std::ofstream(sweep / "sweep.csv") << "observer.k,observer.mu,iae,diverged\n"
                                     << "1,1.2,0.5,false\n5,1.2,0.4,false\n20,1.5,0.3,false\n";
  const std::vector<Lane> lanes = three_lanes();
  // points 0 and 2 kept, given out of order on disk
  for (const char* point : {"point_002", "point_000"}) {
    fs::create_directories(sweep / point);
    report::write_trace_csv(lanes[0].trace, sweep / point / "trace.csv");
  }
  const std::vector<Lane> loaded = load_lanes({sweep});
  ASSERT_EQ(loaded.size(), 2u);
  EXPECT_EQ(loaded[0].label, "point_000 observer.k=1 observer.mu=1.2");
  EXPECT_EQ(loaded[1].label, "point_002 observer.k=20 observer.mu=1.5");
  EXPECT_EQ(loaded[1].trace.rows.size(), lanes[0].trace.rows.size());

  // none kept: the error says how to keep them
  fs::remove_all(sweep / "point_000");
  fs::remove_all(sweep / "point_002");
  try {
    load_lanes({sweep});
    ADD_FAILURE() << "a sweep folder without traces loaded";
  } catch (const std::runtime_error& e) {
    EXPECT_NE(std::string(e.what()).find("run the sweep with --traces"), std::string::npos)
        << e.what();
  }
}

TEST(RenderOutput, MissingTraceIsAOneLineErrorAndNoFrames) {
  ScratchDir scratch;
  fs::create_directories(scratch.path() / "empty_run");
  const Cli cli = render_cli({(scratch.path() / "empty_run").string()});
  EXPECT_EQ(cli.code, 2);
  EXPECT_NE(cli.err.find("empty_run/trace.csv"), std::string::npos) << cli.err;
  EXPECT_EQ(std::count(cli.err.begin(), cli.err.end(), '\n'), 1) << cli.err;
  EXPECT_EQ(entries(scratch.path()), std::vector<std::string>{"empty_run"});
  EXPECT_TRUE(fs::is_empty(scratch.path() / "empty_run"));

  const Cli missing = render_cli({(scratch.path() / "nowhere").string()});
  EXPECT_EQ(missing.code, 2);
  EXPECT_NE(missing.err.find("nowhere"), std::string::npos) << missing.err;
  EXPECT_EQ(entries(scratch.path()), std::vector<std::string>{"empty_run"});
}

TEST(RenderOutput, MalformedTraceNamesFileAndLineAndWritesNothing) {
  ScratchDir scratch;
  const fs::path run = scratch.path() / "run";
  fs::create_directories(run);
  // every column a trace has, so the bad cell is what the reader meets
  std::ofstream(run / "trace.csv")
      << "t,r_p,r_v,v_ref,p,v,u,u_delayed,F,F_hat,a_hat,d,F_comp\n"
      << "0,1,0,0,0,0,0,0,0,0,0,0,0\n0.01,1,0,0,oops,0,0,0,0,0,0,0,0\n";
  const Cli cli = render_cli({run.string()});
  EXPECT_EQ(cli.code, 2);
  EXPECT_NE(cli.err.find("run/trace.csv:3"), std::string::npos) << cli.err;
  EXPECT_EQ(std::count(cli.err.begin(), cli.err.end(), '\n'), 1) << cli.err;
  EXPECT_EQ(entries(run), std::vector<std::string>{"trace.csv"});
}

TEST(RenderOutput, BadOptionsAreNamed) {
  ScratchDir scratch;
  const fs::path compare = write_compare_dir(scratch.path() / "compare", three_lanes());
  const auto error_of = [&](std::vector<std::string> extra) {
    std::vector<std::string> args = {compare.string()};
    args.insert(args.end(), extra.begin(), extra.end());
    const Cli cli = render_cli(args);
    EXPECT_EQ(cli.code, 2) << cli.err;
    return cli.err;
  };
  EXPECT_NE(error_of({"--fps", "0"}).find("fps"), std::string::npos);
  EXPECT_NE(error_of({"--width", "wide"}).find("width"), std::string::npos);
  EXPECT_NE(error_of({"--widt", "320"}).find("widt"), std::string::npos);
  EXPECT_NE(error_of({"--start", "3"}).find("start"), std::string::npos);
  EXPECT_NE(error_of({"--height", "181"}).find("even"), std::string::npos);
  EXPECT_EQ(render_cli({}).code, 2);
  EXPECT_EQ(entries(compare).size(), 4u) << "nothing written";
  const Cli help = render_cli({"--help"});
  EXPECT_EQ(help.code, 0);
  EXPECT_NE(help.out.find("--speed"), std::string::npos);
}

TEST(RenderOutput, RefusesToReplaceAFolderItDidNotWrite) {
  ScratchDir scratch;
  const fs::path compare = write_compare_dir(scratch.path() / "compare", three_lanes());
  fs::create_directories(compare / "render");
  std::ofstream(compare / "render" / "notes.txt") << "mine\n";
  const Cli cli = render_cli(with_small({compare.string(), "--no-video"}));
  EXPECT_EQ(cli.code, 2);
  EXPECT_NE(cli.err.find("notes.txt"), std::string::npos) << cli.err;
  EXPECT_EQ(entries(compare / "render"), std::vector<std::string>{"notes.txt"});
}

// PATH is swapped for one test; restored even when an expectation fails.
class PathOverride {
 public:
  explicit PathOverride(const std::string& path) : saved_(std::getenv("PATH")) {
    ::setenv("PATH", path.c_str(), 1);
  }
  ~PathOverride() { ::setenv("PATH", saved_.c_str(), 1); }

 private:
  std::string saved_;
};

TEST(RenderOutput, FailingEncoderLeavesNothingBehind) {
  ScratchDir scratch;
  const fs::path compare = write_compare_dir(scratch.path() / "compare", three_lanes());
  const fs::path bin = scratch.path() / "bin";
  fs::create_directories(bin);
  std::ofstream(bin / "ffmpeg") << "#!/bin/sh\necho 'encoder exploded' >&2\nexit 3\n";
  fs::permissions(bin / "ffmpeg", fs::perms::owner_all);
  Cli cli;
  {
    PathOverride path(bin.string());
    cli = render_cli(with_small({compare.string()}));
  }
  EXPECT_EQ(cli.code, 1);
  EXPECT_NE(cli.err.find("ffmpeg"), std::string::npos) << cli.err;
  EXPECT_EQ(entries(compare).size(), 4u) << "no render folder, no staging folder";
}

TEST(RenderOutput, WithoutFfmpegWritesPngsOnly) {
  ScratchDir scratch;
  const fs::path compare = write_compare_dir(scratch.path() / "compare", three_lanes());
  RenderOptions options;
  options.width = 320;
  options.height = 180;
  options.fps = 5;
  options.out_dir = scratch.path() / "out";
  RenderResult result;
  {
    PathOverride path((scratch.path() / "no_such_bin").string());
    result = render_lanes(load_lanes({compare}), options);
  }
  EXPECT_TRUE(result.ffmpeg_missing);
  EXPECT_TRUE(result.video.empty());
  EXPECT_EQ(result.frames, 11);
  ASSERT_EQ(result.pngs.size(), 11u);
  EXPECT_EQ(result.pngs.back(), options.out_dir / "frame_000010.png");
  EXPECT_EQ(entries(options.out_dir).size(), 11u);
}

TEST(RenderOutput, VideoOnly) {
  if (!util::find_program("ffmpeg") || !util::find_program("ffprobe")) GTEST_SKIP() << "no ffmpeg";
  ScratchDir scratch;
  RenderOptions options;
  options.width = 320;
  options.height = 180;
  options.fps = 25;
  options.speed = 2;
  options.png = false;
  options.out_dir = scratch.path() / "out";
  const RenderResult result = render_lanes(three_lanes(), options);
  EXPECT_EQ(result.frames, 26);  // 2 s at 2 sim s per video s: 1 s of video plus the last frame
  EXPECT_EQ(entries(options.out_dir), std::vector<std::string>{"video.mp4"});
  const auto [frames, duration] = probe(result.video);
  EXPECT_EQ(frames, 26);
  EXPECT_NEAR(duration, 26 / 25.0, 0.05);
}

}  // namespace
}  // namespace sliderlab::render
