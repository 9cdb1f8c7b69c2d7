// Which points of a grid one process runs: shard I of N runs the points with index % N == I
// (I is 0-based, so a Slurm array --array=0-(N-1) passes SLURM_ARRAY_TASK_ID as it is).
// Every N-th point rather than a block, so slow corners of a grid spread over all shards.
//
//   "I/N" → Shard → its rows: row r holds point I + r N, for r < row_count(total)
#pragma once

#include <cstddef>
#include <string>

namespace sliderlab::sweep {

struct Shard {
  std::size_t index = 0;  // I, 0 <= I < count
  std::size_t count = 1;  // N >= 1

  std::size_t row_count(std::size_t total) const {
    return index < total ? (total - index + count - 1) / count : 0;
  }
  std::size_t point_of_row(std::size_t row) const { return index + row * count; }
  std::string text() const { return std::to_string(index) + "/" + std::to_string(count); }
};

// Throws SweepInputError naming --shard unless text is I/N with whole numbers 0 <= I < N.
Shard parse_shard(const std::string& text);

}  // namespace sliderlab::sweep
