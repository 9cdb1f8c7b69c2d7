#include "cli/metrics_command.h"

#include <iostream>

#include "cli/command_line.h"
#include "cli/exit_codes.h"
#include "report/metric_table.h"

namespace sliderlab::cli {

int metrics_main(const std::vector<std::string>& args) {
  // --help shows the same table: it is the description
  const bool markdown = !args.empty() && args[0] == "--markdown";
  if (args.size() > 1 || (!args.empty() && !markdown && args[0] != "--help" && args[0] != "-h"))
    throw UsageError("unexpected argument '" + args.back() +
                     "' (metrics takes --markdown or nothing)");
  std::cout << (markdown ? report::metric_reference_markdown() : report::metric_reference_text());
  return kExitOk;
}

}  // namespace sliderlab::cli
