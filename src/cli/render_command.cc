#include "cli/render_command.h"

#ifdef SLIDERLAB_HAVE_RENDER
#include <cstdio>
#include <iostream>

#include "cli/command_line.h"
#include "cli/exit_codes.h"
#include "render/render.h"

namespace sliderlab::cli {
namespace po = boost::program_options;
namespace fs = std::filesystem;

namespace {

const char* kUsage =
    "usage: sliderlab render DIR [DIR ...] [options]\n"
    "Renders runs to DIR/render/frame_000000.png ... and video.mp4, one lane per DIR.\n"
    "Each DIR holds a trace.csv, or is a compare output (its cases become the lanes) or a\n"
    "sweep output written with --traces (its points become the lanes).\n"
    "With --at T it writes the one frame at T s instead, to DIR/frame_at_T.png (T to the\n"
    "millisecond) or to --out (a .png file, or a folder to put frame_at_T.png in).\n";

po::options_description render_options() {
  const render::RenderOptions defaults;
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

int render_snapshot_main(const po::variables_map& vm, const std::vector<render::Lane>& lanes,
                         const render::RenderOptions& options, const std::string& out,
                         const std::string& first) {
  for (const char* unused : {"fps", "speed", "no-png", "no-video"})
    if (!vm[unused].defaulted())
      throw UsageError(std::string("--at writes one PNG; --") + unused + " does not apply to it");
  const double t = vm["at"].as<double>();
  fs::path png;
  try {
    render::validate_snapshot(lanes, options, t);
    png = snapshot_path(out, first, t);
  } catch (const std::exception& e) {
    throw UsageError(e.what());  // a time outside the traces, a bad size: bad input
  }
  render::render_snapshot(lanes, options, t, png);
  std::cout << "rendered the frame at " << t << " s of " << lanes.size() << " lane"
            << (lanes.size() == 1 ? "" : "s") << " to " << png.string() << "\n";
  return kExitOk;
}

}  // namespace

int render_main(const std::vector<std::string>& args) {
  const po::options_description described = render_options();
  const CommandLine line = parse_command_line(args, described, Positionals::files_only);
  const po::variables_map& vm = line.options;
  if (vm.count("help")) {
    std::cout << kUsage << described;
    return kExitOk;
  }
  if (line.files.empty()) throw UsageError("no run directory given (see --help)");
  render::RenderOptions options;
  options.width = vm["width"].as<int>();
  options.height = vm["height"].as<int>();
  options.fps = vm["fps"].as<double>();
  options.speed = vm["speed"].as<double>();
  options.start = vm["start"].as<double>();
  options.end = vm["end"].as<double>();
  options.png = !vm["no-png"].as<bool>();
  options.video = !vm["no-video"].as<bool>();
  const std::string out = vm.count("out") ? vm["out"].as<std::string>() : "";
  if (vm.count("out") && out.empty())
    throw UsageError("command line: --out: empty; name a folder (or drop --out)");
  options.out_dir = out.empty() ? fs::path(line.files.front()) / "render" : fs::path(out);

  std::vector<render::Lane> lanes;
  try {
    lanes = render::load_lanes(std::vector<fs::path>(line.files.begin(), line.files.end()));
    if (!vm.count("at")) render::validate_render(lanes, options);
  } catch (const std::exception& e) {
    // a missing or malformed trace, an option the render refuses: bad input
    throw UsageError(e.what());
  }
  if (vm.count("at")) return render_snapshot_main(vm, lanes, options, out, line.files.front());
  const render::RenderResult result = render::render_lanes(lanes, options);
  if (result.ffmpeg_missing)
    std::cerr << "sliderlab render: ffmpeg is not on PATH; no video written\n";
  std::cout << "rendered " << result.frames << " frames of " << lanes.size() << " lane"
            << (lanes.size() == 1 ? "" : "s") << " to " << result.out_dir.string() << "\n";
  if (!result.video.empty()) std::cout << "video: " << result.video.string() << "\n";
  return kExitOk;
}

}  // namespace sliderlab::cli
#endif
