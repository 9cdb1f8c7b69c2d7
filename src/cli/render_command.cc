#include "cli/render_command.h"

#ifdef SLIDERLAB_HAVE_RENDER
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
    "Each DIR holds a trace.csv, or is a compare output (its cases become the lanes).\n";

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
       "last frame's time, s (<0: end of the longest trace)")  //
      ("no-png", po::bool_switch(), "write no PNG sequence")   //
      ("no-video", po::bool_switch(), "write no mp4")          //
      ("help,h", "show this help");
  return options;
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
  options.out_dir = out.empty() ? fs::path(line.files.front()) / "render" : fs::path(out);

  std::vector<render::Lane> lanes;
  try {
    lanes = render::load_lanes(std::vector<fs::path>(line.files.begin(), line.files.end()));
    render::validate_render(lanes, options);
  } catch (const std::exception& e) {
    // a missing or malformed trace, an option the render refuses: bad input
    throw UsageError(e.what());
  }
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
