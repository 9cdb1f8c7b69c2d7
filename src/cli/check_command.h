// `sliderlab check SCENARIO...|DIR [--cases A,B] [--json FILE] [--markdown] [--out DIR]
// [--section.key=value ...]`: every claim of the scenarios (check/check.h), run and
// evaluated, as one table.
//
//   files or folders + --cases (the cases of each file to run) + scenario keys (for every
//     case and sweep point) → [every scenario prepared: cases, imported cases and sweep
//     points loaded, claims' names checked] (bad input stops here, exit 2, nothing run or
//     written)
//     → [cases simulated, metrics only; with --out each case's trace, metrics and
//       scenario.ini in OUT/<scenario>/<case>/] → claims evaluated
//     → table on stdout (--markdown: the README's table), --json FILE the same as JSON
//
// Exit 0 when every claim's observed verdict is the expected one, 4 when one differs.
#pragma once

#include <string>
#include <vector>

namespace sliderlab::cli {

int check_main(const std::vector<std::string>& args);

}  // namespace sliderlab::cli
