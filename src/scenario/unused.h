// Keys a scenario's sources gave that its run never reads, each with the reason.
//
//   Scenario::given (key -> source, defaults excluded) -> [the run's choices] -> UnusedKey...
//
// A setting that is given and then not used is stated, never silent. These are warnings,
// not errors: a scenario file may hold keys for its variants (the observer's gains in a
// file that `compare` also runs with the observer off). A key is unused when the run's
// choices leave it unread: the controller type and mode, the observer's switch, type and
// function, the friction model (dynamic models have no zero-speed mode), a signal's shape
// and the drive's signal.
#pragma once

#include <string>
#include <vector>

#include "scenario/spec.h"

namespace sliderlab::scenario {

struct UnusedKey {
  std::string key;     // "section.key"
  std::string source;  // the file or "command line" that gave it
  std::string why;     // "controller.mode = velocity has no position loop"
};

// The given keys the run of s does not read, in key order.
std::vector<UnusedKey> unused_keys(const Scenario& s);

// "SOURCE: KEY: warning: not used: WHY", one line without its newline.
std::string warning_line(const UnusedKey& unused);

// The keys unused in every one of the scenarios (a compare's cases): a key one case reads
// is used. Sources are taken from the first scenario.
std::vector<UnusedKey> unused_in_all(const std::vector<const Scenario*>& scenarios);

}  // namespace sliderlab::scenario
