// sliderlab: observer-based friction cancellation under transport delay, simulated.
//
// argv → [the command of that name, through the guarded entry] → exit code
#include <cstring>
#include <iostream>
#include <string>
#include <vector>

#include "cli/analyze_command.h"
#include "cli/check_command.h"
#include "cli/compare_command.h"
#include "cli/design_command.h"
#include "cli/exit_codes.h"
#include "cli/friction_command.h"
#include "cli/guarded.h"
#include "cli/keys_command.h"
#include "cli/merge_command.h"
#include "cli/metrics_command.h"
#include "cli/render_command.h"
#include "cli/report_command.h"
#include "cli/run_command.h"
#include "cli/sweep_command.h"
#include "util/interrupt.h"

namespace {

using namespace sliderlab::cli;

struct Command {
  const char* name;
  int (*main)(const std::vector<std::string>&);
};

constexpr Command kCommands[] = {
    {"run", run_main},         {"compare", compare_main}, {"sweep", sweep_main},
    {"keys", keys_main},       {"design", design_main},   {"friction", friction_main},
    {"analyze", analyze_main}, {"merge", merge_main},     {"report", report_main},
    {"check", check_main},     {"metrics", metrics_main},
#ifdef SLIDERLAB_HAVE_RENDER
    {"render", render_main},
#endif
};

void print_help() {
  std::cout
      << "usage: sliderlab COMMAND [arguments]\n\n"
         "commands:\n"
         "  run SCENARIO      simulate one scenario headless (trace, metrics, plot)\n"
         "  compare SCENARIO  the scenario's cases (no friction / uncompensated / ...) side by "
         "side\n"
         "  sweep SCENARIO    metrics over a grid of key values (--grid KEY=V1,V2,...)\n"
         "  check SCENARIO... run the cases, evaluate the thesis' claims ([claim] sections)\n"
         "  merge OUT...      join the shards of a sweep (sweep --shard I/N) into one\n"
         "  design SCENARIO   the loops' internal controllers, closed loops, poles, residuals\n"
         "  analyze SCENARIO  margins, Nyquist curves and stability verdict of the loops\n"
         "  friction RIG      the rig's friction curve (and pre-sliding loop)\n"
         "  report DIR        every scenario of a folder as one HTML page (figures, verdicts)\n"
#ifdef SLIDERLAB_HAVE_RENDER
         "  render DIR...     replay run folders (or a compare folder) to PNG frames and mp4\n"
#endif
         "  keys              every scenario key with its default, unit and meaning\n"
         "  metrics           every metric of a run with its unit, kind and meaning\n"
         "\n`sliderlab COMMAND --help` describes a command; `sliderlab --version` the build.\n";
}

}  // namespace

int main(int argc, char** argv) {
  if (argc < 2 || !std::strcmp(argv[1], "--help") || !std::strcmp(argv[1], "-h") ||
      !std::strcmp(argv[1], "help")) {
    print_help();
    return checked_stdout("", argc < 2 ? kExitBadInput : kExitOk);
  }
  if (!std::strcmp(argv[1], "--version")) {
    std::cout << "sliderlab " << SLIDERLAB_VERSION << "\n";
    return checked_stdout("", kExitOk);
  }
  const std::string command = argv[1];
  const std::vector<std::string> args(argv + 2, argv + argc);
  sliderlab::util::install_interrupt_handlers();
  for (const Command& c : kCommands)
    if (command == c.name) return run_guarded(c.name, c.main, args);
  std::cerr << "sliderlab: unknown command '" << one_line("", command)
            << "' (see sliderlab --help)\n";
  return kExitBadInput;
}
