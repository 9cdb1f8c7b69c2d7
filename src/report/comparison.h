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
};

std::string comparison_csv(const std::vector<std::string>& label_columns,
                           const std::vector<CaseMetrics>& cases);
std::string comparison_markdown(const std::string& title,
                                const std::vector<std::string>& label_columns,
                                const std::vector<CaseMetrics>& cases);

}  // namespace sliderlab::report
