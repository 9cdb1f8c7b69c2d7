// `sweep` and `merge` as typed calls: a scenario at every point of a grid, on all cores,
// one row per point (sweep/ does the blocks; this strings them together).
//
//   request → the grid, shard, rank, jobs, every axis value loaded and built   (bad input
//     stops here: InputError or ScenarioError, nothing written)
//   → OUT/sweep.json (the manifest), then rows to sweep.csv.partial as points finish
//     (report/folder_layout.h) → sweep.csv → sweep.md, sweep.png → the typed result
//
// A sweep keeps its finished rows when it fails or is interrupted, so that the same
// request with resume continues it: its folder is not rolled back like a run's.
#pragma once

#include <cstddef>
#include <filesystem>
#include <optional>
#include <string>
#include <vector>

#include "app/listener.h"
#include "sweep/manifest.h"
#include "sweep/sweep_outputs.h"

namespace sliderlab::app {

struct SweepRequest {
  std::filesystem::path scenario;                 // SCENARIO.ini
  std::vector<std::string> keys = {};             // "--section.key=value", for every point
  std::optional<std::filesystem::path> out = {};  // else out/<scenario.name>-sweep
  // axes as `sweep --grid` takes them: KEY=V1,V2,..., KEY=START:STOP:N, KEY=log:START:STOP:N
  std::vector<std::string> grid = {};
  bool zip = false;                       // pair the axes' values instead of combining them
  bool force = false;                     // more points than sweep::kPointLimit
  std::optional<unsigned> jobs = {};      // points at once; default every core
  bool traces = false;                    // each point's run folder in OUT/point_NNN/
  bool resume = false;                    // continue OUT's sweep.csv.partial
  std::optional<std::string> shard = {};  // "I/N"
  std::string rank = {};                  // METRIC: the 10 best points by it ("" none)
  bool plot = true;
};

struct SweepResult {
  std::filesystem::path out;
  sweep::Manifest manifest;
  sweep::SweepSummary summary;
};

// Throws InputError, ScenarioError, util::Interrupted (after Listener::warning said how
// many rows are kept and how to go on), or std::runtime_error on a failure.
SweepResult sweep(const SweepRequest& request, Listener& listener = silent());

struct MergeRequest {
  std::vector<std::filesystem::path> shards;  // the folders of sweep --shard I/N
  std::filesystem::path out;
  std::string rank = {};
  bool plot = true;
};

// The shards joined into OUT/sweep.csv, .json, .md and .png: the bytes one unsharded
// sweep writes. Throws InputError.
SweepResult merge(const MergeRequest& request);

}  // namespace sliderlab::app
