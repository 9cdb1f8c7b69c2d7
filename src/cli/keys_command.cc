#include "cli/keys_command.h"

#include <cstdio>

#include "cli/command_line.h"
#include "cli/exit_codes.h"
#include "scenario/scenario.h"
#include "scenario/sections.h"

namespace sliderlab::cli {

int keys_main(const std::vector<std::string>& args) {
  // --help shows the same table: it is the description
  if (!args.empty() && args[0] != "--help" && args[0] != "-h")
    throw UsageError("unexpected argument '" + args[0] + "' (keys takes none)");
  std::printf("%-34s %-12s %-10s %s\n", "key", "default", "unit", "meaning");
  for (const auto& key : scenario::all_keys())
    std::printf("%-34s %-12s %-10s %s\n", key.key.c_str(),
                key.default_value.empty() ? "-" : key.default_value.c_str(),
                key.unit.empty() ? "-" : key.unit.c_str(), key.meaning.c_str());
  // the named sections a scenario file may add (scenario/sections.h)
  struct Named {
    const char* header;
    const std::vector<scenario::SectionKey>& keys;
  };
  const Named sections[] = {
      {"\n[case NAME]: a variant run by compare and check, keys set over the scenario\n",
       scenario::case_section_keys()},
      {"[claim NAME]: a thesis claim about the cases, evaluated by check\n",
       scenario::claim_section_keys()},
      {"[import NAME]: another file's cases, for claims across experiments\n",
       scenario::import_section_keys()},
      {"[sweep NAME]: a small grid over the scenario, read whole by claims\n",
       scenario::sweep_section_keys()},
  };
  for (const Named& section : sections) {
    std::printf("%s", section.header);
    for (const auto& key : section.keys)
      std::printf("  %-32s %s\n", key.key.c_str(), key.meaning.c_str());
  }
  return kExitOk;
}

}  // namespace sliderlab::cli
