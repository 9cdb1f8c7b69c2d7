// Text as one Markdown table cell: a '|' would end the cell, so it is escaped.
#pragma once

#include <string>

namespace sliderlab::util {

std::string markdown_cell(const std::string& text);

}  // namespace sliderlab::util
