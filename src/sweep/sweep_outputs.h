// What a finished sweep shows, made from its CSV alone, so a merge of shards gives the
// same files as one process:
//
//   OUT/sweep.csv + the manifest's grid → OUT/sweep.md (the table)
//                                       → OUT/sweep.png (with gnuplot; one or two axes):
//     the 2 % settling time where any point has one (Fig. 4.12), else IAE; a diverged
//     point or one without a value is left empty
#pragma once

#include <filesystem>
#include <string>

#include "sweep/manifest.h"
#include "sweep/sweep_table.h"

namespace sliderlab::sweep {

// The metric the figure shows for this table.
std::string plotted_metric(const Table& table);

// Reads OUT/sweep.csv, writes sweep.md and, when plot and gnuplot is there, sweep.png;
// returns the table. Throws std::runtime_error when a file cannot be read or written.
Table write_sweep_outputs(const std::filesystem::path& out, const Manifest& manifest, bool plot);

}  // namespace sliderlab::sweep
