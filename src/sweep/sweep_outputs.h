// What a finished sweep shows, made from its CSV alone (so a merge of shards gives the
// same files as one process), in one pass over the rows, holding one row at a time:
//
//   OUT/sweep.csv + the manifest's grid → OUT/sweep.md (the table)
//     → OUT/sweep.png (with gnuplot; one or two axes, or zipped): the 2 % settling time
//       where any point has one (Fig. 4.12), else IAE; a diverged point or one without a
//       value is left empty
//     → the count of points and of diverged ones, and the --rank lines
#pragma once

#include <cstddef>
#include <filesystem>
#include <string>

#include "sweep/manifest.h"

namespace sliderlab::sweep {

// a table worth reading on a screen; a bigger one is in the files only
inline constexpr std::size_t kSmallTableRows = 24;

struct SweepSummary {
  std::size_t points = 0;
  std::size_t diverged = 0;
  std::string ranking = {};      // empty without a rank metric
  std::string small_table = {};  // sweep.md's text, when it has at most kSmallTableRows rows
};

// Reads OUT/sweep.csv, writes sweep.md and, when plot and gnuplot is there, sweep.png.
// Throws std::runtime_error when a file cannot be read or written.
SweepSummary write_sweep_outputs(const std::filesystem::path& out, const Manifest& manifest,
                                 bool plot, const std::string& rank_metric = "");

}  // namespace sliderlab::sweep
