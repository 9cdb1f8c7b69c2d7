#include "sweep/resume.h"

#include <algorithm>
#include <fstream>
#include <stdexcept>

namespace sliderlab::sweep {
namespace fs = std::filesystem;

namespace {

// a whole row: the expected point first and as many cells as the header
bool fits(const std::string& line, size_t point, size_t cells) {
  const std::string first = std::to_string(point) + ",";
  return line.compare(0, first.size(), first) == 0 &&
         static_cast<size_t>(std::count(line.begin(), line.end(), ',')) + 1 == cells;
}

}  // namespace

size_t recover_partial(const fs::path& partial, const std::string& header,
                       const std::function<size_t(size_t)>& point_of_row) {
  if (!fs::exists(partial)) return 0;
  std::ifstream in(partial, std::ios::binary);
  if (!in) throw std::runtime_error(partial.string() + ": cannot read");
  const size_t cells = static_cast<size_t>(std::count(header.begin(), header.end(), ',')) + 1;
  // line by line, so resuming a long sweep holds one row at a time
  size_t keep = 0;
  size_t rows = 0;
  std::string line;
  if (std::getline(in, line) && !in.eof() && line + "\n" == header) {
    keep = header.size();
    while (std::getline(in, line) && !in.eof() && fits(line, point_of_row(rows), cells)) {
      keep += line.size() + 1;
      ++rows;
    }
  }
  in.close();
  if (keep != fs::file_size(partial)) fs::resize_file(partial, keep);
  return rows;
}

}  // namespace sliderlab::sweep
