#include "render/render.h"

#include <unistd.h>

#include <algorithm>
#include <atomic>
#include <cmath>
#include <cstdio>
#include <fstream>
#include <memory>
#include <nlohmann/json.hpp>
#include <optional>
#include <stdexcept>
#include <thread>

#include "render/ffmpeg_pipe.h"
#include "render/frame_pipeline.h"
#include "render/frame_renderer.h"
#include "render/image.h"
#include "render/render_check.h"
#include "report/folder_layout.h"
#include "util/atomic_file.h"
#include "util/interrupt.h"
#include "util/progress.h"

namespace sliderlab::render {
namespace {

namespace fs = std::filesystem;
namespace layout = report::layout;

constexpr const char* kCaseOrder[] = {"no_friction", "uncompensated", "compensated"};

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

std::string seconds(double t) {
  char text[32];
  std::snprintf(text, sizeof text, "%g", t);
  return text;
}

// A run folder's trace, checked against the length its metrics.json states: a trace cut
// at a line boundary reads as a valid, shorter run otherwise. Rows are spaced by
// s = t_1 - t_0 (dt, or N dt with --trace-every N, whose last row is the run's last tick),
// so a whole trace ends in [D - s, D) for a run of D seconds; one row short ends at D - 2 s.
sim::Trace read_run_trace(const fs::path& trace_csv) {
  sim::Trace trace = report::read_trace_csv(trace_csv);
  std::ifstream metrics(trace_csv.parent_path() / layout::kMetrics);
  if (!metrics || trace.rows.size() < 2) return trace;
  const nlohmann::json json = nlohmann::json::parse(metrics, nullptr, false);
  if (json.is_discarded() || !json.contains("duration") || !json["duration"].is_number())
    return trace;
  const double stated = json["duration"].get<double>();
  const double spacing = trace.rows[1].t - trace.rows[0].t;
  const double end = trace.rows.back().t;
  if (end < stated - 1.5 * spacing || end >= stated)
    throw std::runtime_error(trace_csv.string() + ": ends at t = " + seconds(end) +
                             " s, but metrics.json states a run of " + seconds(stated) +
                             " s: the trace is incomplete");
  return trace;
}

std::vector<std::string> split_csv_line(const std::string& line) {
  std::vector<std::string> cells(1);
  for (const char c : line)
    if (c == ',')
      cells.emplace_back();
    else if (c != '\r')
      cells.back() += c;
  return cells;
}

// The kept points of a sweep folder, labelled with their grid values from sweep.csv: its
// columns before the first metric are the grid keys, row i is point i's.
std::vector<Lane> load_sweep(const fs::path& dir) {
  std::vector<std::string> points;
  for (const fs::directory_entry& entry : fs::directory_iterator(dir)) {
    const std::string name = entry.path().filename().string();
    if (entry.is_directory() && layout::point_index(name) != layout::kNotAPoint &&
        fs::exists(entry.path() / layout::kTrace))
      points.push_back(name);
  }
  if (points.empty())
    throw std::runtime_error(dir.string() +
                             ": a sweep folder with no kept traces (no point_NNN/trace.csv); run "
                             "the sweep with --traces to render its points");
  std::sort(points.begin(), points.end());
  std::ifstream csv(dir / layout::kSweepTable);
  std::string line;
  std::getline(csv, line);
  const std::vector<std::string> header = split_csv_line(line);
  const size_t keys = layout::sweep_label_columns(header);
  std::vector<std::vector<std::string>> rows;
  while (std::getline(csv, line)) rows.push_back(split_csv_line(line));
  std::vector<Lane> lanes;
  for (const std::string& name : points) {
    std::string label = name;
    const size_t index = layout::point_index(name);
    if (keys < header.size() && index < rows.size() && rows[index].size() > keys)
      for (size_t k = 0; k < keys; ++k) label += " " + header[k] + "=" + rows[index][k];
    lanes.push_back({label, read_run_trace(dir / name / layout::kTrace)});
  }
  return lanes;
}

int png_thread_count() {
  return static_cast<int>(std::clamp(std::thread::hardware_concurrency(), 1u, 8u));
}

}  // namespace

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
    for (int frame = 0; frame < renderer.timeline().frames; ++frame) {
      util::throw_if_interrupted();
      renderer.render_frame(frame, image);
    }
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
    util::Progress progress("render", static_cast<size_t>(frames), "frames",
                            {.quiet = !options.progress});
    for (int frame = 0; frame < frames; ++frame) {
      util::throw_if_interrupted();  // the pipeline's writers, ffmpeg and staging unwind
      Image& image = pipeline.next_buffer();
      renderer.render_frame(frame, image);
      pipeline.submit();
      progress.advance();
    }
    progress.finish();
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

void validate_snapshot(const std::vector<Lane>& lanes, const RenderOptions& options, double t) {
  RenderOptions frame = options;
  frame.png = frame.video = false;
  const Timeline timeline = make_timeline(lanes, frame);
  if (!(t >= timeline.start && t <= timeline.end))
    throw std::runtime_error("render: --at " + seconds(t) +
                             " s is outside the traces' time range [" + seconds(timeline.start) +
                             ", " + seconds(timeline.end) + "] s");
}

void render_snapshot(const std::vector<Lane>& lanes, const RenderOptions& options, double t,
                     const fs::path& png) {
  validate_snapshot(lanes, options, t);
  if (png.has_parent_path() && !fs::is_directory(png.parent_path()))
    throw std::runtime_error(png.parent_path().string() + ": no such directory");
  RenderOptions frame = options;
  frame.png = frame.video = false;
  FrameRenderer renderer(lanes, frame);
  Image image;
  renderer.render(t, image);
  util::StagedPath staged(png);
  write_png(image, staged.temporary());
  staged.commit();
}

std::vector<Lane> load_lanes(const std::vector<fs::path>& dirs) {
  std::vector<Lane> lanes;
  for (const fs::path& dir : dirs) {
    if (fs::is_regular_file(dir)) {
      // a trace file named directly: its folder names the lane
      lanes.push_back({lane_label(fs::absolute(dir).parent_path()), read_run_trace(dir)});
      continue;
    }
    if (!fs::exists(dir / layout::kTrace) && fs::exists(dir / layout::kComparisonTable)) {
      // a compare output: the known cases in their order, then any others by name
      std::vector<std::string> cases(std::begin(kCaseOrder), std::end(kCaseOrder));
      std::vector<std::string> others;
      for (const fs::directory_entry& entry : fs::directory_iterator(dir)) {
        const std::string name = entry.path().filename().string();
        if (entry.is_directory() && fs::exists(entry.path() / layout::kTrace) &&
            std::find(cases.begin(), cases.end(), name) == cases.end())
          others.push_back(name);
      }
      std::sort(others.begin(), others.end());
      cases.insert(cases.end(), others.begin(), others.end());
      const size_t before = lanes.size();
      for (const std::string& name : cases)
        if (fs::exists(dir / name / layout::kTrace))
          lanes.push_back({name, read_run_trace(dir / name / layout::kTrace)});
      if (lanes.size() == before)
        throw std::runtime_error((dir / layout::kComparisonTable).string() +
                                 ": no case subdirectory holds a trace.csv");
      continue;
    }
    if (!fs::exists(dir / layout::kTrace) && fs::exists(dir / layout::kSweepTable)) {
      const std::vector<Lane> points = load_sweep(dir);
      lanes.insert(lanes.end(), points.begin(), points.end());
      continue;
    }
    if (!fs::exists(dir)) throw std::runtime_error(dir.string() + ": no such directory");
    lanes.push_back({lane_label(dir), read_run_trace(dir / layout::kTrace)});
  }
  return lanes;
}

}  // namespace sliderlab::render
