#include "cli/metrics_command.h"

#include <iostream>

#include "cli/command_line.h"
#include "cli/exit_codes.h"
#include "report/metric_table.h"

namespace sliderlab::cli {

int metrics_main(const std::vector<std::string>& args) {
  std::cout << (wants_markdown_table("metrics", args) ? report::metric_reference_markdown()
                                                      : report::metric_reference_text());
  return kExitOk;
}

}  // namespace sliderlab::cli
