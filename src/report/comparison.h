// Side-by-side metrics of several cases of one scenario, as CSV and as a Markdown table.
// Each case is labelled by one or more columns: its name (compare), or the values of
// the swept keys (sweep).
#pragma once

#include <string>
#include <vector>

#include "report/metrics.h"

namespace sliderlab::report {

struct CaseMetrics {
  std::vector<std::string> labels;  // one per label column
  Metrics metrics;
  std::vector<std::string> extra = {};  // one per extra column: a number, or "" for none
};

// extra_columns (e.g. a benchmark's quantities) follow the metrics, each case's cells in
// its `extra`
std::string comparison_csv(const std::vector<std::string>& label_columns,
                           const std::vector<CaseMetrics>& cases,
                           const std::vector<std::string>& extra_columns = {});
std::string comparison_markdown(const std::string& title,
                                const std::vector<std::string>& label_columns,
                                const std::vector<CaseMetrics>& cases,
                                const std::vector<std::string>& extra_columns = {});

}  // namespace sliderlab::report
