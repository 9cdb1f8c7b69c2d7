#include "app/check.h"

#include "app/input_error.h"
#include "app/output_folder.h"
#include "app/run.h"
#include "check/check_table.h"
#include "util/atomic_file.h"

namespace sliderlab::app {
namespace fs = std::filesystem;

namespace {

// a folder for the JSON that does not exist is bad input, found before any case runs
void check_json_path(const fs::path& json) {
  std::error_code error;
  const fs::path parent = json.has_parent_path() ? json.parent_path() : fs::path(".");
  if (json.empty() || !fs::is_directory(parent, error))
    throw InputError("command line: --json: '" + json.string() + "': no such folder", "json");
  if (fs::is_directory(json, error))
    throw InputError("command line: --json: '" + json.string() + "' is a folder", "json");
}

}  // namespace

CheckResult check(const CheckRequest& request, Listener& listener) {
  check::CheckOptions chosen;
  chosen.command_line = request.keys;
  if (request.cases) chosen.cases = *request.cases;
  if (request.json) check_json_path(*request.json);
  // every scenario prepared before any runs: bad input is reported with nothing done
  std::vector<check::PreparedCheck> prepared;
  size_t cases = 0;
  for (const std::string& given : request.inputs)
    for (const fs::path& file : check::scenario_files(given)) {
      prepared.push_back(check::prepare_check(file, chosen));
      cases += prepared.back().cases.size();
      for (const check::PreparedSweep& s : prepared.back().sweeps) cases += s.points.size();
    }
  std::optional<OutputFolder> folder;
  if (request.keep) {
    folder.emplace(*request.keep);
    folder->open();
  }
  listener.started("check", cases, "runs");
  CheckResult result;
  for (const check::PreparedCheck& p : prepared) {
    check::CheckOptions run = chosen;
    const fs::path dir = folder ? folder->path() / safe_folder_name(p.path.stem().string()) : "";
    run.run_case = [&](const check::PreparedCase& c) {
      Run one{c.label, c.scenario};
      if (folder)
        write_run(one, dir / c.label, {.plot = false});
      else
        measure_run(one);
      listener.advanced(1, one.metrics.diverged ? 1 : 0);
      return one.metrics;
    };
    run.point_done = [&] { listener.advanced(1, 0); };
    result.checks.push_back(check::run_check(p, run));
  }
  listener.finished();
  if (request.json) util::write_file_atomically(*request.json, check::claims_json(result.checks));
  if (folder) folder->commit();
  for (const check::ScenarioCheck& c : result.checks)
    for (const check::ClaimResult& claim : c.claims)
      if (!claim.as_expected()) result.unexpected.push_back(c.name + "/" + claim.name);
  return result;
}

}  // namespace sliderlab::app
