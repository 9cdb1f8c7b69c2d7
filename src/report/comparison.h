// Side-by-side metrics of several cases of one scenario, as CSV and as a Markdown table.
#pragma once

#include <string>
#include <vector>

#include "report/metrics.h"

namespace sliderlab::report {

struct CaseMetrics {
  std::string name;
  Metrics metrics;
};

std::string comparison_csv(const std::vector<CaseMetrics>& cases);
std::string comparison_markdown(const std::string& title, const std::vector<CaseMetrics>& cases);

}  // namespace sliderlab::report
