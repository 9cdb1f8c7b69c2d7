#include "cli/merge_command.h"

#include <filesystem>
#include <iostream>

#include "app/sweep.h"
#include "cli/command_line.h"
#include "cli/exit_codes.h"
#include "report/folder_layout.h"

namespace sliderlab::cli {
namespace po = boost::program_options;

int merge_main(const std::vector<std::string>& args) {
  po::options_description options("merge options");
  options.add_options()("help,h", "this help")("out,o", po::value<std::string>(),
                                               "output folder (required)")(
      "rank", po::value<std::string>(), "METRIC: print the 10 best points by METRIC, lowest first")(
      "no-plot", po::bool_switch(), "skip the gnuplot figure")("quiet,q", po::bool_switch(),
                                                               "print nothing but errors");
  const CommandLine line = parse_command_line(args, options, Positionals::files_only);
  const po::variables_map& vm = line.options;
  if (vm.count("help")) {
    std::cout << "usage: sliderlab merge OUT_1 ... OUT_N --out OUT [options]\n\n"
                 "Joins the folders of `sliderlab sweep --shard I/N` (one per I = 0..N-1) into\n"
                 "OUT/sweep.csv, sweep.json, sweep.md and sweep.png, the bytes one unsharded\n"
                 "sweep writes. The shards must come from the same scenario, keys, grid and\n"
                 "sliderlab version, each finished, none missing or given twice.\n\n"
              << options << "\nexit codes: 0 ok, 2 bad input\n";
    return kExitOk;
  }
  if (line.files.empty()) throw UsageError("no shard folders given (see --help)");
  if (!vm.count("out")) throw UsageError("command line: --out: the merged folder is required");
  app::MergeRequest request{.shards = {line.files.begin(), line.files.end()},
                            .out = vm["out"].as<std::string>()};
  if (vm.count("rank")) request.rank = vm["rank"].as<std::string>();
  request.plot = !vm["no-plot"].as<bool>();
  const app::SweepResult merged = app::merge(request);
  if (!vm["quiet"].as<bool>())
    std::cout << "merged " << request.shards.size() << " shards: " << merged.summary.points
              << " points, " << merged.summary.diverged << " diverged -> "
              << (request.out / report::layout::kSweepTable).string() << "\n";
  std::cout << merged.summary.ranking;
  return kExitOk;
}

}  // namespace sliderlab::cli
