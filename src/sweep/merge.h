// Shards of one sweep joined into the CSV a single process would have written:
//
//   OUT_1 ... OUT_N (each sweep.json + a finished sweep.csv) → [the same version,
//   scenario, keys and grid; shards I/N for every I once] → point p from shard p % N,
//   its row p / N → OUT/sweep.csv, sweep.json (shard 0/1), sweep.md, sweep.png
//
// Every check runs before anything is written; a row out of place on the way aborts the
// merge with no file left under a final name (util/atomic_file).
#pragma once

#include <filesystem>
#include <vector>

#include "sweep/manifest.h"

namespace sliderlab::sweep {

// Throws SweepInputError naming the folder for a shard that is missing, given twice,
// unfinished or from another sweep. Returns the merged sweep's manifest.
Manifest merge_shards(const std::vector<std::filesystem::path>& shards,
                      const std::filesystem::path& out);

}  // namespace sliderlab::sweep
