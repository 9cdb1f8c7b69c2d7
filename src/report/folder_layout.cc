#include "report/folder_layout.h"

#include <algorithm>
#include <cstdio>

#include "report/metric_table.h"

namespace sliderlab::report::layout {

std::string point_folder(std::size_t index) {
  char name[32];
  std::snprintf(name, sizeof name, "point_%03zu", index);
  return name;
}

std::size_t point_index(std::string_view folder_name) {
  if (!folder_name.starts_with(kPointPrefix) || folder_name.size() == kPointPrefix.size())
    return kNotAPoint;
  std::size_t index = 0;
  for (const char c : folder_name.substr(kPointPrefix.size())) {
    if (c < '0' || c > '9' || index > (kNotAPoint - 9) / 10) return kNotAPoint;
    index = index * 10 + static_cast<std::size_t>(c - '0');
  }
  return index;
}

std::size_t sweep_label_columns(const std::vector<std::string>& header) {
  static const std::string first_metric = metric_names(kColumns).front();
  return static_cast<std::size_t>(std::find(header.begin(), header.end(), first_metric) -
                                  header.begin());
}

}  // namespace sliderlab::report::layout
