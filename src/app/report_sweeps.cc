#include "app/report_sweeps.h"

#include <algorithm>
#include <boost/algorithm/string/classification.hpp>
#include <boost/algorithm/string/trim.hpp>
#include <fstream>
#include <sstream>

#include "app/input_error.h"
#include "sweep/grid.h"
#include "sweep/sweep_error.h"

namespace sliderlab::app {
namespace fs = std::filesystem;

namespace {

// spaces, tabs and a CR (a file saved on Windows) around a line or a value
std::string trimmed_line(const std::string& text) {
  return boost::algorithm::trim_copy_if(text, boost::algorithm::is_any_of(" \t\r"));
}

bool is_plain_name(const std::string& name) {
  return !name.empty() && name.size() <= 64 && std::all_of(name.begin(), name.end(), [](char c) {
    return (c >= 'a' && c <= 'z') || (c >= 'A' && c <= 'Z') || (c >= '0' && c <= '9') || c == '_' ||
           c == '-';
  });
}

// the grid's size and shape, checked as `sweep` would check it
void check_grid(ReportSweep& sweep, const std::string& where) {
  if (sweep.grid.empty() || sweep.grid.size() > 2)
    throw InputError(where + ": grid: one or two axes, not " + std::to_string(sweep.grid.size()));
  const sweep::GridSource source = sweep::GridSource::in_file(where + ": grid");
  std::vector<sweep::Axis> axes;
  try {
    for (const std::string& word : sweep.grid)
      axes.push_back(sweep::parse_axis(word, kMaxReportSweepPoints, source));
    sweep.points = sweep::Grid(std::move(axes), false, source).size();
  } catch (const sweep::SweepInputError& e) {
    throw InputError(e.what());
  }
  if (sweep.points > kMaxReportSweepPoints)
    throw InputError(where + ": grid: " + std::to_string(sweep.points) +
                     " points; a report sweep " + "runs at most " +
                     std::to_string(kMaxReportSweepPoints));
  if (sweep.overlay && (sweep.grid.size() != 1 || sweep.points > kMaxOverlayPoints))
    throw InputError(where + ": overlay: needs one axis of at most " +
                     std::to_string(kMaxOverlayPoints) + " values");
}

}  // namespace

std::vector<ReportSweep> parse_report_sweeps(const std::string& text, const std::string& source) {
  std::vector<ReportSweep> sweeps;
  std::vector<std::string> wheres;
  std::istringstream lines(text);
  std::string line;
  for (int number = 1; std::getline(lines, line); ++number) {
    const std::string where = source + ":" + std::to_string(number);
    line = trimmed_line(line.substr(0, line.find('#')));
    if (line.empty()) continue;
    if (line.front() == '[') {
      std::istringstream words(line.back() == ']' ? line.substr(1, line.size() - 2) : "");
      ReportSweep sweep;
      std::string extra;
      words >> sweep.scenario >> sweep.name >> extra;
      if (sweep.scenario.empty() || !is_plain_name(sweep.name) || !extra.empty())
        throw InputError(where + ": a section is [SCENARIO.ini NAME], NAME of [A-Za-z0-9_-]");
      for (const ReportSweep& earlier : sweeps)
        if (earlier.scenario == sweep.scenario && earlier.name == sweep.name)
          throw InputError(where + ": [" + sweep.scenario + " " + sweep.name + "] is given twice");
      sweeps.push_back(sweep);
      wheres.push_back(where);
      continue;
    }
    const size_t equals = line.find('=');
    if (equals == std::string::npos)
      throw InputError(where + ": expected key = value or [SCENARIO.ini NAME]");
    if (sweeps.empty()) throw InputError(where + ": a key before the first [SCENARIO.ini NAME]");
    const std::string key = trimmed_line(line.substr(0, equals));
    const std::string value = trimmed_line(line.substr(equals + 1));
    ReportSweep& sweep = sweeps.back();
    if (key == "title") {
      sweep.title = value;
    } else if (key == "grid") {
      sweep.grid.push_back(value);
    } else if (key == "set") {
      if (value.find('=') == std::string::npos || value.front() == '-')
        throw InputError(where + ": set: write section.key=value, not '" + value + "'");
      sweep.set.push_back(value);
    } else if (key == "overlay") {
      if (value != "true" && value != "false")
        throw InputError(where + ": overlay: true or false, not '" + value + "'");
      sweep.overlay = value == "true";
    } else {
      throw InputError(where + ": unknown key '" + key + "' (title, grid, set, overlay)");
    }
  }
  for (size_t i = 0; i < sweeps.size(); ++i) check_grid(sweeps[i], wheres[i]);
  return sweeps;
}

std::vector<ReportSweep> load_report_sweeps(const fs::path& dir,
                                            const std::vector<std::string>& scenario_files) {
  const fs::path file = dir / kReportSweepsFile;
  if (!fs::exists(file)) return {};
  std::ifstream in(file, std::ios::binary);
  std::ostringstream text;
  text << in.rdbuf();
  if (!in && !in.eof()) throw InputError(file.string() + ": cannot be read");
  std::vector<ReportSweep> sweeps = parse_report_sweeps(text.str(), file.string());
  for (const ReportSweep& sweep : sweeps)
    if (std::find(scenario_files.begin(), scenario_files.end(), sweep.scenario) ==
        scenario_files.end())
      throw InputError(file.string() + ": [" + sweep.scenario + " " + sweep.name +
                       "]: no such scenario in " + dir.string());
  return sweeps;
}

}  // namespace sliderlab::app
