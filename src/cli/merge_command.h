// `sliderlab merge OUT_1 ... OUT_N --out OUT`: the shards of one sweep (`sweep --shard I/N`,
// e.g. the tasks of a Slurm array) joined into OUT as one unsharded sweep writes it.
//
//   OUT_i/sweep.json + OUT_i/sweep.csv → [same version, scenario and grid; every shard
//   I/N once, each finished] → OUT/sweep.csv, sweep.json, sweep.md, sweep.png
//
// A shard missing, given twice, unfinished or from another sweep: one line, exit 2,
// nothing written.
#pragma once

#include <string>
#include <vector>

namespace sliderlab::cli {

// args are the words after "merge"; returns 0. Throws on bad input, for the guarded entry.
int merge_main(const std::vector<std::string>& args);

}  // namespace sliderlab::cli
