// Where an interrupted sweep stands: the rows of OUT/sweep.csv.partial that can be kept.
//
//   sweep.csv.partial → header, whole rows in point order, maybe a torn last line
//     → keep the longest prefix that is the expected header followed by whole rows
//       (ending in '\n', the right number of cells, the expected point in its first
//       cell); cut the file there, so the rows after it are redone and appended
//
// Rows are written whole by one write each (row_writer.h), so only the last line can be
// torn by a kill; anything else that does not fit is treated the same way: cut and redone.
#pragma once

#include <cstddef>
#include <filesystem>
#include <functional>
#include <string>

namespace sliderlab::sweep {

// The number of rows kept (0 for a missing file, which stays missing; a file whose header
// differs is cut to nothing). point_of_row(r) is the point index row r must hold.
// Throws std::runtime_error when the file cannot be read or cut.
std::size_t recover_partial(const std::filesystem::path& partial, const std::string& header,
                            const std::function<std::size_t(std::size_t)>& point_of_row);

}  // namespace sliderlab::sweep
