// `sliderlab keys`: every scenario key with its default, unit and meaning, one per line,
// straight from the key table that also feeds the parser and the run record; `--markdown`
// gives the same as the reference page docs/reference/keys.md.
#pragma once

#include <string>
#include <vector>

namespace sliderlab::cli {

// args are the words after "keys" (none, --markdown or --help); throws UsageError for any
// other.
int keys_main(const std::vector<std::string>& args);

}  // namespace sliderlab::cli
