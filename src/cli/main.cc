// sliderlab: observer-based friction cancellation under transport delay, simulated.
#include <cstring>
#include <iostream>
#include <string>
#include <vector>

#include "cli/analyze_command.h"
#include "cli/design_command.h"
#include "cli/friction_command.h"
#include "cli/run_command.h"
#ifdef SLIDERLAB_HAVE_RENDER
#include "render/render.h"
#endif

namespace {

void print_help() {
  std::cout
      << "usage: sliderlab COMMAND [arguments]\n\n"
         "commands:\n"
         "  run SCENARIO      simulate one scenario headless (trace, metrics, plot)\n"
         "  compare SCENARIO  no friction / uncompensated / compensated, side by side\n"
         "  sweep SCENARIO    metrics over a grid of key values (--grid KEY=V1,V2,...)\n"
         "  design SCENARIO   the loops' internal controllers, closed loops, poles, residuals\n"
         "  analyze SCENARIO  margins, Nyquist curves and stability verdict of the loops\n"
         "  friction RIG      the rig's friction curve (and pre-sliding loop)\n"
#ifdef SLIDERLAB_HAVE_RENDER
         "  render DIR...     replay run folders (or a compare folder) to PNG frames and mp4\n"
#endif
         "  keys              every scenario key with its default, unit and meaning\n"
         "\n`sliderlab COMMAND --help` describes a command.\n";
}

}  // namespace

int main(int argc, char** argv) {
  using namespace sliderlab::cli;
  if (argc < 2 || !std::strcmp(argv[1], "--help") || !std::strcmp(argv[1], "-h") ||
      !std::strcmp(argv[1], "help")) {
    print_help();
    return argc < 2 ? kExitBadInput : kExitOk;
  }
  const std::string command = argv[1];
  const std::vector<std::string> args(argv + 2, argv + argc);
  if (command == "run") return run_main(args);
  if (command == "compare") return compare_main(args);
  if (command == "sweep") return sweep_main(args);
  if (command == "keys") return keys_main(args);
  if (command == "design") return design_main(args);
  if (command == "friction") return friction_main(args);
  if (command == "analyze") return analyze_main(args);
#ifdef SLIDERLAB_HAVE_RENDER
  if (command == "render") return sliderlab::render::render_main(args);
#endif
  std::cerr << "sliderlab: unknown command '" << command << "' (see sliderlab --help)\n";
  return kExitBadInput;
}
