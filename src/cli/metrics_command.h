// `sliderlab metrics`: every metric of a run with its unit, kind and meaning, from the
// metric table (report/metric_table.h) that also writes metrics.json and the CSV columns;
// `--markdown` gives the same as the reference page docs/reference/metrics.md.
#pragma once

#include <string>
#include <vector>

namespace sliderlab::cli {

// args are the words after "metrics" (none, --markdown or --help); throws UsageError for
// any other.
int metrics_main(const std::vector<std::string>& args);

}  // namespace sliderlab::cli
