#include "cli/render_entry.h"

#include <cstdio>
#include <filesystem>
#include <iostream>

#include "cli/command_line.h"
#include "cli/exit_codes.h"
#include "render/render.h"
#include "report/folder_layout.h"

namespace sliderlab::render {
namespace po = boost::program_options;
namespace fs = std::filesystem;
using cli::UsageError;

namespace {

const char* kUsage =
    "usage: sliderlab render DIR [DIR ...] [options]\n"
    "Renders runs to DIR/render/frame_000000.png ... and video.mp4, one lane per DIR.\n"
    "Each DIR holds a trace.csv, or is a compare output (its cases become the lanes) or a\n"
    "sweep output written with --traces (its points become the lanes).\n"
    "With --at T it writes the one frame at T s instead, to DIR/frame_at_T.png (T to the\n"
    "millisecond) or to --out (a .png file, or a folder to put frame_at_T.png in).\n";

po::options_description render_options() {
  const RenderOptions defaults;
  po::options_description options("options");
  options.add_options()                                                                     //
      ("out", po::value<std::string>(), "output directory (default: first DIR/render)")     //
      ("width", po::value<int>()->default_value(defaults.width), "frame width, px")         //
      ("height", po::value<int>()->default_value(defaults.height), "frame height, px")      //
      ("fps", po::value<double>()->default_value(defaults.fps), "video frames per second")  //
      ("speed", po::value<double>()->default_value(defaults.speed),
       "sim seconds per video second (<1 slow motion, >1 time lapse)")  //
      ("start", po::value<double>()->default_value(defaults.start),
       "first frame's time, s")  //
      ("end", po::value<double>()->default_value(defaults.end),
       "last frame's time, s (<0: end of the longest trace)")                          //
      ("no-png", po::bool_switch(), "write no PNG sequence")                           //
      ("no-video", po::bool_switch(), "write no mp4")                                  //
      ("at", po::value<double>(), "write only the frame at this time, s, as one PNG")  //
      ("help,h", "show this help");
  return options;
}

// the options both entries share, as RenderOptions (out_dir left to the caller)
RenderOptions options_from(const po::variables_map& vm) {
  RenderOptions options;
  options.width = vm["width"].as<int>();
  options.height = vm["height"].as<int>();
  options.fps = vm["fps"].as<double>();
  options.speed = vm["speed"].as<double>();
  options.start = vm["start"].as<double>();
  options.end = vm["end"].as<double>();
  options.png = !vm["no-png"].as<bool>();
  options.video = !vm["no-video"].as<bool>();
  return options;
}

// Where --at T writes its PNG: --out as a file (.png) or a folder, else beside the first
// DIR's trace.
fs::path snapshot_path(const std::string& out, const std::string& first, double t) {
  char name[64];
  std::snprintf(name, sizeof name, "frame_at_%.3f.png", t);
  if (!out.empty() && fs::path(out).extension() == ".png") return out;
  if (!out.empty()) {
    fs::create_directories(out);
    return fs::path(out) / name;
  }
  const fs::path dir = fs::is_regular_file(first) ? fs::path(first).parent_path() : fs::path(first);
  return (dir.empty() ? fs::path(".") : dir) / name;
}

int render_snapshot_main(const po::variables_map& vm, const std::vector<Lane>& lanes,
                         const RenderOptions& options, const std::string& out,
                         const std::string& first) {
  for (const char* unused : {"fps", "speed", "no-png", "no-video"})
    if (!vm[unused].defaulted())
      throw UsageError(std::string("--at writes one PNG; --") + unused + " does not apply to it");
  const double t = vm["at"].as<double>();
  fs::path png;
  try {
    validate_snapshot(lanes, options, t);
    png = snapshot_path(out, first, t);
  } catch (const std::exception& e) {
    throw UsageError(e.what());  // a time outside the traces, a bad size: bad input
  }
  render_snapshot(lanes, options, t, png);
  std::cout << "rendered the frame at " << t << " s of " << lanes.size() << " lane"
            << (lanes.size() == 1 ? "" : "s") << " to " << png.string() << "\n";
  return cli::kExitOk;
}

}  // namespace

int render_command_main(const std::vector<std::string>& args) {
  const po::options_description described = render_options();
  const cli::CommandLine line =
      cli::parse_command_line(args, described, cli::Positionals::files_only);
  const po::variables_map& vm = line.options;
  if (vm.count("help")) {
    std::cout << kUsage << described;
    return cli::kExitOk;
  }
  if (line.files.empty()) throw UsageError("no run directory given (see --help)");
  RenderOptions options = options_from(vm);
  options.progress = true;
  const std::string out = vm.count("out") ? vm["out"].as<std::string>() : "";
  if (vm.count("out") && out.empty())
    throw UsageError("command line: --out: empty; name a folder (or drop --out)");
  options.out_dir = out.empty() ? fs::path(line.files.front()) / "render" : fs::path(out);

  std::vector<Lane> lanes;
  try {
    lanes = load_lanes(std::vector<fs::path>(line.files.begin(), line.files.end()));
    if (!vm.count("at")) validate_render(lanes, options);
  } catch (const std::exception& e) {
    // a missing or malformed trace, an option the render refuses: bad input
    throw UsageError(e.what());
  }
  if (vm.count("at")) return render_snapshot_main(vm, lanes, options, out, line.files.front());
  const RenderResult result = render_lanes(lanes, options);
  if (result.ffmpeg_missing)
    std::cerr << "sliderlab render: ffmpeg is not on PATH; no video written\n";
  std::cout << "rendered " << result.frames << " frames of " << lanes.size() << " lane"
            << (lanes.size() == 1 ? "" : "s") << " to " << result.out_dir.string() << "\n";
  if (!result.video.empty()) std::cout << "video: " << result.video.string() << "\n";
  return cli::kExitOk;
}

int render_lanes_main(const std::vector<std::string>& args) {
  po::options_description described = render_options();
  described.add_options()                                                        //
      ("preset", po::value<std::string>()->required(), "x264 preset")            //
      ("quiet", po::bool_switch(), "print nothing but errors")                   //
      ("lane", po::value<std::vector<std::string>>()->required(), "lane label")  //
      ("dir", po::value<std::vector<std::string>>()->required(), "run folder");
  po::variables_map vm;
  po::store(po::command_line_parser(args).options(described).run(), vm);
  po::notify(vm);
  if (!vm.count("out")) throw UsageError("lanes: --out is required");
  const auto& labels = vm["lane"].as<std::vector<std::string>>();
  const auto& dirs = vm["dir"].as<std::vector<std::string>>();
  if (labels.size() != dirs.size()) throw UsageError("lanes: one --lane for each --dir");
  RenderOptions options = options_from(vm);
  options.out_dir = vm["out"].as<std::string>();
  options.video_preset = vm["preset"].as<std::string>();

  std::vector<Lane> lanes;
  for (size_t i = 0; i < dirs.size(); ++i)
    lanes.push_back(
        {labels[i], report::read_trace_csv(fs::path(dirs[i]) / report::layout::kTrace)});
  const RenderResult result = render_lanes(lanes, options);
  if (!vm["quiet"].as<bool>())
    std::printf("rendered %d frames%s%s\n", result.frames, result.video.empty() ? "" : " -> ",
                result.video.string().c_str());
  return cli::kExitOk;
}

}  // namespace sliderlab::render
