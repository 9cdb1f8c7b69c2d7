// `sliderlab report DIR [--out OUT] [--render] [-q]`: every scenario of a folder as one
// self-contained HTML page (app/report.h).
#pragma once

#include <string>
#include <vector>

namespace sliderlab::cli {

// args are the words after "report"; returns 0. Throws on bad input and on failure, for
// the guarded entry.
int report_main(const std::vector<std::string>& args);

}  // namespace sliderlab::cli
