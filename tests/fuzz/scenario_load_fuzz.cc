// Fuzzes scenario::load_text: INI text, then (after a NUL byte) one source line per line,
// "--section.key=value" for the command line or "section.key=value" for an override.
// The loader may refuse an input only with ScenarioError; anything else escaping, a crash
// or a sanitizer report is a finding. The text is read as a file in scenarios/thesis/, so
// the seeds' relative rig paths (../../models/...) resolve to the real rig files.
#include <cstddef>
#include <cstdint>
#include <cstdio>
#include <string>
#include <string_view>

#include "scenario/load.h"

namespace {

// the first line names the rig file the keys came from, if any
std::string without_rig_note(const std::string& ini) {
  return ini.starts_with("# rig ") ? ini.substr(ini.find('\n') + 1) : ini;
}

}  // namespace

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  using namespace sliderlab::scenario;
  const std::string_view input(reinterpret_cast<const char*>(data), size);
  const std::size_t split = input.find('\0');
  const std::string ini(input.substr(0, split));
  LoadOptions options;
  if (split != std::string_view::npos) {
    std::string_view rest = input.substr(split + 1);
    while (!rest.empty()) {
      const std::string_view line = rest.substr(0, rest.find('\n'));
      rest.remove_prefix(std::min(rest.size(), line.size() + 1));
      const std::size_t equals = line.find('=');
      if (line.starts_with("--") || equals == std::string_view::npos)
        options.command_line.emplace_back(line);
      else
        options.overrides.emplace_back(line.substr(0, equals), line.substr(equals + 1));
    }
  }
  try {
    const Scenario scenario =
        load_text(ini, SLIDERLAB_SOURCE_DIR "/scenarios/thesis/fuzz_input.ini", options);
    // a loaded scenario prints back as INI that loads to the same text (its rig inline)
    const Scenario again = load_text(scenario.resolved_ini, "resolved.ini");
    if (without_rig_note(again.resolved_ini) != without_rig_note(scenario.resolved_ini)) {
      std::fprintf(stderr, "resolved INI:\n%s\nloaded back:\n%s\n", scenario.resolved_ini.c_str(),
                   again.resolved_ini.c_str());
      __builtin_trap();
    }
  } catch (const ScenarioError&) {
  }
  return 0;
}
