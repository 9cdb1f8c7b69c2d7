#include "sweep/merge.h"

#include <fstream>
#include <memory>

#include "report/folder_layout.h"
#include "sweep/sweep_error.h"
#include "sweep/sweep_table.h"
#include "util/atomic_file.h"

namespace sliderlab::sweep {
namespace fs = std::filesystem;
namespace layout = report::layout;

namespace {

// the manifests, checked to be the shards 0..N-1 of one sweep, indexed by shard
std::vector<fs::path> checked_shards(const std::vector<fs::path>& dirs, const fs::path& out,
                                     Manifest& first) {
  if (dirs.empty()) throw SweepInputError("no shard folders given");
  first = read_manifest(dirs.front() / layout::kSweepManifest);
  std::vector<fs::path> by_index(first.shard.count);
  for (const fs::path& dir : dirs) {
    std::error_code error;
    if (fs::equivalent(dir, out, error))
      throw SweepInputError("command line: --out: " + out.string() +
                            " is one of the shards; merge into another folder");
    const Manifest m = read_manifest(dir / layout::kSweepManifest);
    const std::string difference = first_difference(first, m, false);
    if (!difference.empty())
      throw SweepInputError(dir.string() + ": not a shard of the sweep in " +
                            dirs.front().string() + ": its " + difference + " differs");
    if (m.shard.count != first.shard.count)
      throw SweepInputError(dir.string() + ": shard " + m.shard.text() + " of another split than " +
                            dirs.front().string() + " (shard " + first.shard.text() + ")");
    fs::path& slot = by_index[m.shard.index];
    if (!slot.empty())
      throw SweepInputError("shard " + m.shard.text() + " given twice: " + slot.string() + " and " +
                            dir.string());
    slot = dir;
    if (!fs::exists(dir / layout::kSweepTable))
      throw SweepInputError(dir.string() + ": shard " + m.shard.text() +
                            " is unfinished (no sweep.csv; finish it with --resume)");
  }
  for (size_t i = 0; i < by_index.size(); ++i)
    if (by_index[i].empty())
      throw SweepInputError("shard " + Shard{i, first.shard.count}.text() + " is missing");
  return by_index;
}

// the next line of a shard's CSV, which must hold point
std::string next_row(std::ifstream& in, const fs::path& csv, size_t point) {
  std::string line;
  if (!std::getline(in, line) || in.eof() || line.rfind(std::to_string(point) + ",", 0) != 0)
    throw SweepInputError(csv.string() + ": no row for point " + std::to_string(point) +
                          " where it belongs");
  return line + "\n";
}

}  // namespace

Manifest merge_shards(const std::vector<fs::path>& dirs, const fs::path& out) {
  Manifest merged;
  const std::vector<fs::path> shards = checked_shards(dirs, out, merged);
  const std::string grid_header = header_line(Grid(merged.axes, merged.zip).keys());
  // a benchmark's columns may follow the metrics: the first shard says which, all agree
  std::string header;
  std::vector<std::unique_ptr<std::ifstream>> inputs;
  for (const fs::path& dir : shards) {
    inputs.push_back(std::make_unique<std::ifstream>(dir / layout::kSweepTable, std::ios::binary));
    std::string line;
    const bool read = static_cast<bool>(std::getline(*inputs.back(), line));
    if (header.empty() && read &&
        (line + "\n" == grid_header ||
         line.starts_with(grid_header.substr(0, grid_header.size() - 1) + ",benchmark_")))
      header = line + "\n";
    if (!read || line + "\n" != header)
      throw SweepInputError((dir / layout::kSweepTable).string() + ": not the header of this grid");
  }
  const bool created = !fs::exists(out);
  try {
    fs::create_directories(out);
    util::AtomicFile csv(out / layout::kSweepTable);
    csv.stream() << header;
    const size_t n = shards.size();
    for (size_t p = 0; p < merged.total; ++p)
      csv.stream() << next_row(*inputs[p % n], shards[p % n] / layout::kSweepTable, p);
    for (size_t i = 0; i < n; ++i)
      if (inputs[i]->peek() != std::char_traits<char>::eof())
        throw SweepInputError((shards[i] / layout::kSweepTable).string() +
                              ": rows past the grid's end");
    merged.shard = {};
    util::write_file_atomically(out / layout::kSweepManifest, manifest_json(merged));
    csv.commit();
  } catch (...) {
    if (created) fs::remove_all(out);
    throw;
  }
  return merged;
}

}  // namespace sliderlab::sweep
