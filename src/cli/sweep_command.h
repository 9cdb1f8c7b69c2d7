// `sliderlab sweep SCENARIO.ini --grid KEY=V1,V2,... [--grid ...] [--traces] [options]`:
// the scenario at every point of a grid of key values.
//
// Every combination of the axes' values runs (the first axis slowest), each point's keys
// set over the scenario like command-line keys. Writes OUT/sweep.csv and OUT/sweep.md (one
// row per point, the swept keys as label columns) and with --traces OUT/point_NNN/ as
// `run` writes it. OUT defaults to out/<scenario.name>-sweep.
#pragma once

#include <string>
#include <vector>

namespace sliderlab::cli {

// args are the words after "sweep"; returns 0, or 3 when a point diverged. Throws on bad
// input and on failure, for the guarded entry to report.
int sweep_main(const std::vector<std::string>& args);

}  // namespace sliderlab::cli
