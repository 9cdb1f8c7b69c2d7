// `sliderlab sweep SCENARIO.ini --grid AXIS [--grid ...] [--zip] [-j N] [--traces] [--resume]
// [--shard I/N] [--rank METRIC] [--force] [--no-plot] [options]`: the scenario at every
// point of a grid of key values.
//
//   --grid words → Grid (sweep/grid.h) → the shard's rows → [check every axis value, write
//   OUT/sweep.json] → points on -j threads (sweep/point_runner.h), each reduced to one CSV
//   row and its trace dropped → OUT/sweep.csv.partial in point order, one write per row
//   → renamed to OUT/sweep.csv → sweep.md, sweep.png; --rank prints the best points
//
// --resume continues from sweep.csv.partial after a kill, redoing only the rows missing
// (a torn last one included); --traces writes OUT/point_NNN/ as `run` does, as each point
// finishes. OUT defaults to out/<scenario.name>-sweep.
#pragma once

#include <string>
#include <vector>

namespace sliderlab::cli {

// args are the words after "sweep"; returns 0 once every point ran, diverged or not.
// Throws on bad input (exit 2, nothing written) and on failure, for the guarded entry.
int sweep_main(const std::vector<std::string>& args);

}  // namespace sliderlab::cli
