// sliderlab-render: the OSMesa renderer of sliderlab, in its own executable so that only a
// process that renders loads libOSMesa and LLVM. sliderlab starts it beside itself.
//
// argv → render (`sliderlab render`, as the user sees it) | lanes (run/compare --render)
//   → [the guarded entry] → exit code
#include <algorithm>
#include <iostream>
#include <string>
#include <vector>

#include "cli/exit_codes.h"
#include "cli/guarded.h"
#include "cli/render_entry.h"
#include "util/interrupt.h"

int main(int argc, char** argv) {
  using namespace sliderlab;
  const std::string command = argc >= 2 ? argv[1] : "";
  const std::vector<std::string> args(argv + std::min(argc, 2), argv + argc);
  util::install_interrupt_handlers();
  if (command == "render") return cli::run_guarded("render", render::render_command_main, args);
  if (command == "lanes") return cli::run_guarded("lanes", render::render_lanes_main, args);
  std::cerr << "usage: sliderlab-render render DIR... [options] | lanes --out=DIR --lane=LABEL "
               "--dir=DIR ...\n(started by sliderlab: `sliderlab render --help`)\n";
  return cli::kExitBadInput;
}
