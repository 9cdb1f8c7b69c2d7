#include "cli/report_command.h"

#include <boost/program_options.hpp>
#include <iostream>

#include "app/report.h"
#include "cli/cli_listener.h"
#include "cli/command_line.h"
#include "cli/exit_codes.h"

namespace sliderlab::cli {
namespace po = boost::program_options;

namespace {

po::options_description report_options() {
  po::options_description d("report options");
  d.add_options()("help,h", "this help")("out,o", po::value<std::string>(),
                                         "output folder (default out/report)")(
      "render", po::bool_switch(), "also render each experiment's cases to OUT/<scenario>/render")(
      "quiet,q", po::bool_switch(), "print nothing but errors");
  return d;
}

void print_usage(const po::options_description& options) {
  std::cout << "usage: sliderlab report DIR [options]\n\n"
               "Runs every scenario DIR/*.ini as `compare` does (and the sweeps of\n"
               "DIR/report_sweeps.cfg, the analysis of p-p and pi-pi baselines, with --render\n"
               "a video) under OUT/<scenario>/, and writes OUT/index.html: one section per\n"
               "experiment and a summary. The page opens from disk and fetches nothing.\n\n"
            << options << "\nexit codes: 0 ok, 2 bad input, 1 failure\n";
}

}  // namespace

int report_main(const std::vector<std::string>& args) {
  const po::options_description options = report_options();
  CommandLine line = parse_command_line(args, options, Positionals::files_only);
  if (line.options.count("help")) {
    print_usage(options);
    return kExitOk;
  }
  if (line.files.empty()) throw UsageError("missing DIR, a folder of scenario files (see --help)");
  if (line.files.size() > 1)
    throw UsageError("command line: unexpected argument '" + line.files[1] + "' (one DIR)");
  app::ReportRequest request{.dir = line.files.front()};
  if (line.options.count("out")) request.out = line.options["out"].as<std::string>();
  const bool quiet = line.options["quiet"].as<bool>();
  request.run.render = line.options["render"].as<bool>();
#ifndef SLIDERLAB_HAVE_RENDER
  if (request.run.render) throw UsageError("command line: --render: built without rendering");
#endif
  // with -q not even the experiments' warnings (unused keys)
  CliListener listener(quiet, false, !quiet);
  const app::ReportResult result = app::report(request, listener);
  if (!quiet)
    std::cout << "report: " << result.experiments << " experiments -> " << result.page.string()
              << "\n";
  return kExitOk;
}

}  // namespace sliderlab::cli
