// A Markdown table cell keeps its text whole: every '|' is escaped, nothing else changes.
#include "util/markdown_cell.h"

#include <gtest/gtest.h>

namespace sliderlab::util {
namespace {

TEST(MarkdownCell, EscapesEveryBarAndNothingElse) {
  EXPECT_EQ(markdown_cell("integral of |e| over the run"), "integral of \\|e\\| over the run");
  EXPECT_EQ(markdown_cell("a || b"), "a \\|\\| b");
  EXPECT_EQ(markdown_cell("plain `code` text"), "plain `code` text");
  EXPECT_EQ(markdown_cell(""), "");
}

}  // namespace
}  // namespace sliderlab::util
