// OUT/sweep.json: what a sweep's rows depend on, written before the first point runs so
// that --resume and merge can check they continue or join the same sweep.
//
//   scenario file (its bytes' hash) + every key as resolved + the grid + the shard
//   + the sliderlab version → JSON → resume: must equal the new command's, field by field
//                                   → merge: must agree on all but the shard
//
// The shard's points are stated as first, stride and count (point first + r stride for
// r < count), which lists them without a line per point.
#pragma once

#include <cstddef>
#include <filesystem>
#include <string>
#include <vector>

#include "sweep/grid.h"
#include "sweep/shard.h"

namespace sliderlab::sweep {

struct Manifest {
  std::string version;        // the sliderlab that wrote it
  std::string scenario_name;  // [scenario] name, the tables' title
  std::string scenario_hash;  // FNV-1a 64 of the scenario file's bytes, hex
  std::string resolved_ini;   // every key of the scenario as the points start from it (no
                              // comments: they name files by the path given)
  std::vector<Axis> axes;
  bool zip = false;
  std::size_t total = 0;  // points in the whole grid
  Shard shard;
};

// The version this build writes.
std::string build_version();
// FNV-1a 64 of bytes, 16 hex digits.
std::string content_hash(const std::string& bytes);

std::string manifest_json(const Manifest& manifest);
// Throws SweepInputError naming the file when it is missing or not a sweep manifest.
Manifest read_manifest(const std::filesystem::path& path);

// The first field in which a and b differ ("" when they agree); with_shard compares the
// shard too.
std::string first_difference(const Manifest& a, const Manifest& b, bool with_shard);

}  // namespace sliderlab::sweep
