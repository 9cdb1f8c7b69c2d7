// The folder names every writer and reader share: a point folder's name and index are
// inverse, and a sweep header's label columns end where the metric table's first column is.
#include "report/folder_layout.h"

#include <gtest/gtest.h>

#include "report/metric_table.h"

namespace sliderlab::report::layout {
namespace {

TEST(FolderLayout, PointFoldersRoundTrip) {
  for (const std::size_t i : {0u, 7u, 999u, 1000u, 123456u})
    EXPECT_EQ(point_index(point_folder(i)), i) << i;
  EXPECT_EQ(point_folder(7), "point_007");
  EXPECT_EQ(point_folder(1000), "point_1000");
  for (const char* other :
       {"point_", "point_1a", "points_1", "render", "point_-1", "point_99999999999999999999999"})
    EXPECT_EQ(point_index(other), kNotAPoint) << other;
}

TEST(FolderLayout, SweepLabelColumnsEndAtTheFirstMetric) {
  const std::vector<std::string> metrics = metric_names(kColumns);
  std::vector<std::string> header{"point", "observer.k", "observer.mu"};
  header.insert(header.end(), metrics.begin(), metrics.end());
  EXPECT_EQ(sweep_label_columns(header), 3u);
  const std::vector<std::string> no_metrics{"point", "observer.k"};
  EXPECT_EQ(sweep_label_columns(no_metrics), 2u);
}

}  // namespace
}  // namespace sliderlab::report::layout
