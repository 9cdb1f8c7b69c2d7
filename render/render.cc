#include "render/render.h"

#include <unistd.h>

#include <algorithm>
#include <atomic>
#include <boost/program_options.hpp>
#include <iostream>
#include <memory>
#include <optional>
#include <regex>
#include <stdexcept>
#include <thread>

#include "render/ffmpeg_pipe.h"
#include "render/frame_pipeline.h"
#include "render/frame_renderer.h"

namespace sliderlab::render {
namespace {

namespace fs = std::filesystem;

constexpr const char* kVideoName = "video.mp4";
constexpr const char* kCaseOrder[] = {"no_friction", "uncompensated", "compensated"};

bool is_render_output(const fs::path& entry) {
  static const std::regex frame_name(R"(frame_\d{6}\.png)");
  const std::string name = entry.filename().string();
  return fs::is_regular_file(entry) && (name == kVideoName || std::regex_match(name, frame_name));
}

// out_dir is replaced as a whole, so it must not hold anything but an earlier render.
void check_out_dir(const fs::path& out_dir) {
  if (out_dir.empty()) throw std::runtime_error("render: no output directory given");
  std::error_code error;
  const fs::file_status status = fs::status(out_dir, error);
  if (!fs::exists(status)) return;
  if (!fs::is_directory(status))
    throw std::runtime_error(out_dir.string() + ": exists and is not a directory");
  for (const fs::directory_entry& entry : fs::directory_iterator(out_dir))
    if (!is_render_output(entry.path()))
      throw std::runtime_error(out_dir.string() + ": holds " + entry.path().filename().string() +
                               ", which a render did not write; choose another output directory");
}

// A directory next to the output, renamed onto it on commit and removed otherwise.
class StagingDir {
 public:
  explicit StagingDir(const fs::path& target) : target_(fs::absolute(target).lexically_normal()) {
    if (!target_.has_filename()) target_ = target_.parent_path();
    static std::atomic<int> counter{0};
    fs::create_directories(target_.parent_path());
    path_ = target_.parent_path() / ("." + target_.filename().string() + ".partial-" +
                                     std::to_string(::getpid()) + "-" + std::to_string(counter++));
    fs::create_directory(path_);
  }
  ~StagingDir() {
    std::error_code ignored;
    if (!committed_) fs::remove_all(path_, ignored);
  }
  StagingDir(const StagingDir&) = delete;
  StagingDir& operator=(const StagingDir&) = delete;

  const fs::path& path() const { return path_; }
  const fs::path& target() const { return target_; }

  void commit() {
    check_out_dir(target_);  // nothing foreign appeared meanwhile
    std::error_code error;
    if (fs::exists(target_)) {
      // set the earlier render aside first, so the swap cannot leave a mix of both
      const fs::path old = path_.string() + ".old";
      fs::rename(target_, old, error);
      if (error) throw std::runtime_error(target_.string() + ": " + error.message());
      fs::rename(path_, target_, error);
      if (error) {
        std::error_code ignored;
        fs::rename(old, target_, ignored);
        throw std::runtime_error(target_.string() + ": " + error.message());
      }
      fs::remove_all(old, error);
    } else {
      fs::rename(path_, target_, error);
      if (error) throw std::runtime_error(target_.string() + ": " + error.message());
    }
    committed_ = true;
  }

 private:
  fs::path target_;
  fs::path path_;
  bool committed_ = false;
};

std::string lane_label(const fs::path& dir) {
  fs::path normal = dir.lexically_normal();
  if (!normal.has_filename()) normal = normal.parent_path();
  std::string label = normal.filename().string();
  if (label.empty() || label == "." || label == "..")
    label = fs::absolute(normal).lexically_normal().filename().string();
  return label.empty() ? "run" : label;
}

// One line on stderr; library messages start with "render: ", which the command name replaces.
void print_error(const std::string& message) {
  const std::string_view prefix = "render: ";
  std::string_view text = message;
  if (text.substr(0, prefix.size()) == prefix) text.remove_prefix(prefix.size());
  std::cerr << "sliderlab render: " << text << "\n";
}

int png_thread_count() {
  return static_cast<int>(std::clamp(std::thread::hardware_concurrency(), 1u, 8u));
}

}  // namespace

void validate_render(const std::vector<Lane>& lanes, const RenderOptions& options) {
  make_timeline(lanes, options);
  const std::vector<std::string> presets = {"ultrafast", "superfast", "veryfast", "faster",  "fast",
                                            "medium",    "slow",      "slower",   "veryslow"};
  if (options.video &&
      std::find(presets.begin(), presets.end(), options.video_preset) == presets.end())
    throw std::runtime_error("render: unknown x264 preset '" + options.video_preset + "'");
  if (options.png || options.video) check_out_dir(options.out_dir);
}

RenderResult render_lanes(const std::vector<Lane>& lanes, const RenderOptions& options) {
  validate_render(lanes, options);
  RenderResult result;
  std::optional<fs::path> ffmpeg;
  if (options.video) {
    ffmpeg = util::find_program("ffmpeg");
    result.ffmpeg_missing = !ffmpeg;
  }

  if (!options.png && !ffmpeg) {
    // nothing to write: render only (used to time the renderer)
    FrameRenderer renderer(lanes, options);
    Image image;
    for (int frame = 0; frame < renderer.timeline().frames; ++frame)
      renderer.render_frame(frame, image);
    result.frames = renderer.timeline().frames;
    return result;
  }

  StagingDir staging(options.out_dir);
  FrameRenderer renderer(lanes, options);
  const int frames = renderer.timeline().frames;
  std::unique_ptr<FfmpegPipe> video;
  const fs::path log = staging.path() / ".ffmpeg.log";
  if (ffmpeg)
    video = std::make_unique<FfmpegPipe>(*ffmpeg, staging.path() / kVideoName, log, options.width,
                                         options.height, options.fps, options.video_preset);
  {
    FramePipeline pipeline(options.png ? staging.path() : fs::path(), video.get(),
                           png_thread_count());
    for (int frame = 0; frame < frames; ++frame) {
      Image& image = pipeline.next_buffer();
      renderer.render_frame(frame, image);
      pipeline.submit();
    }
    pipeline.finish();
  }
  if (video) {
    video->finish();
    fs::remove(log);
  }
  staging.commit();

  result.frames = frames;
  result.out_dir = staging.target();
  if (options.png)
    for (int frame = 0; frame < frames; ++frame)
      result.pngs.push_back(result.out_dir / png_frame_name(frame));
  if (video) result.video = result.out_dir / kVideoName;
  return result;
}

std::vector<Lane> load_lanes(const std::vector<fs::path>& dirs) {
  std::vector<Lane> lanes;
  for (const fs::path& dir : dirs) {
    if (fs::is_regular_file(dir)) {
      // a trace file named directly: its folder names the lane
      lanes.push_back({lane_label(fs::absolute(dir).parent_path()), report::read_trace_csv(dir)});
      continue;
    }
    if (!fs::exists(dir / "trace.csv") && fs::exists(dir / "comparison.csv")) {
      // a compare output: the known cases in their order, then any others by name
      std::vector<std::string> cases(std::begin(kCaseOrder), std::end(kCaseOrder));
      std::vector<std::string> others;
      for (const fs::directory_entry& entry : fs::directory_iterator(dir)) {
        const std::string name = entry.path().filename().string();
        if (entry.is_directory() && fs::exists(entry.path() / "trace.csv") &&
            std::find(cases.begin(), cases.end(), name) == cases.end())
          others.push_back(name);
      }
      std::sort(others.begin(), others.end());
      cases.insert(cases.end(), others.begin(), others.end());
      const size_t before = lanes.size();
      for (const std::string& name : cases)
        if (fs::exists(dir / name / "trace.csv"))
          lanes.push_back({name, report::read_trace_csv(dir / name / "trace.csv")});
      if (lanes.size() == before)
        throw std::runtime_error((dir / "comparison.csv").string() +
                                 ": no case subdirectory holds a trace.csv");
      continue;
    }
    if (!fs::exists(dir)) throw std::runtime_error(dir.string() + ": no such directory");
    lanes.push_back({lane_label(dir), report::read_trace_csv(dir / "trace.csv")});
  }
  return lanes;
}

int render_main(const std::vector<std::string>& args) {
  namespace po = boost::program_options;
  RenderOptions options;
  std::string out;
  std::vector<std::string> dirs;
  bool no_png = false;
  bool no_video = false;
  po::options_description visible("options");
  visible.add_options()                                                                          //
      ("out", po::value(&out), "output directory (default: first DIR/render)")                   //
      ("width", po::value(&options.width)->default_value(options.width), "frame width, px")      //
      ("height", po::value(&options.height)->default_value(options.height), "frame height, px")  //
      ("fps", po::value(&options.fps)->default_value(options.fps), "video frames per second")    //
      ("speed", po::value(&options.speed)->default_value(options.speed),
       "sim seconds per video second (<1 slow motion, >1 time lapse)")  //
      ("start", po::value(&options.start)->default_value(options.start),
       "first frame's time, s")  //
      ("end", po::value(&options.end)->default_value(options.end),
       "last frame's time, s (<0: end of the longest trace)")        //
      ("no-png", po::bool_switch(&no_png), "write no PNG sequence")  //
      ("no-video", po::bool_switch(&no_video), "write no mp4")       //
      ("help,h", "show this help");
  po::options_description all;
  all.add(visible).add_options()("dirs", po::value(&dirs));
  po::positional_options_description positional;
  positional.add("dirs", -1);
  const char* usage =
      "usage: sliderlab render DIR [DIR ...] [options]\n"
      "Renders runs to DIR/render/frame_000000.png ... and video.mp4, one lane per DIR.\n"
      "Each DIR holds a trace.csv, or is a compare output (its cases become the lanes).\n";
  try {
    po::variables_map values;
    const int style =
        po::command_line_style::default_style & ~po::command_line_style::allow_guessing;
    po::store(po::command_line_parser(args).options(all).positional(positional).style(style).run(),
              values);
    if (values.count("help")) {
      std::cout << usage << visible;
      return 0;
    }
    po::notify(values);
  } catch (const po::error& error) {
    std::cerr << "sliderlab render: " << error.what() << "\n";
    return 2;
  }
  if (dirs.empty()) {
    std::cerr << "sliderlab render: no run directory given (see --help)\n";
    return 2;
  }
  options.png = !no_png;
  options.video = !no_video;
  options.out_dir = out.empty() ? fs::path(dirs.front()) / "render" : fs::path(out);

  std::vector<Lane> lanes;
  try {
    lanes = load_lanes(std::vector<fs::path>(dirs.begin(), dirs.end()));
    validate_render(lanes, options);
  } catch (const std::exception& error) {
    print_error(error.what());
    return 2;
  }
  try {
    const RenderResult result = render_lanes(lanes, options);
    if (result.ffmpeg_missing)
      std::cerr << "sliderlab render: ffmpeg is not on PATH; no video written\n";
    std::cout << "rendered " << result.frames << " frames of " << lanes.size() << " lane"
              << (lanes.size() == 1 ? "" : "s") << " to " << result.out_dir.string() << "\n";
    if (!result.video.empty()) std::cout << "video: " << result.video.string() << "\n";
  } catch (const std::exception& error) {
    print_error(error.what());
    return 1;
  }
  return 0;
}

}  // namespace sliderlab::render
