#include "sweep/manifest.h"

#include <cstdint>
#include <cstdio>
#include <fstream>
#include <nlohmann/json.hpp>

#include "sweep/sweep_error.h"

#ifndef SLIDERLAB_VERSION
#error "SLIDERLAB_VERSION is defined by CMakeLists.txt"
#endif

namespace sliderlab::sweep {
namespace {

using json = nlohmann::ordered_json;

json axes_json(const std::vector<Axis>& axes) {
  json list = json::array();
  for (const Axis& axis : axes) list.push_back({{"key", axis.key}, {"values", axis.values}});
  return list;
}

}  // namespace

std::string build_version() {
  return SLIDERLAB_VERSION;
}

std::string content_hash(const std::string& bytes) {
  std::uint64_t hash = 14695981039346656037ull;
  for (const char c : bytes) {
    hash ^= static_cast<unsigned char>(c);
    hash *= 1099511628211ull;
  }
  char text[17];
  std::snprintf(text, sizeof text, "%016llx", static_cast<unsigned long long>(hash));
  return text;
}

std::string manifest_json(const Manifest& m) {
  json j;
  j["sliderlab_version"] = m.version;
  j["scenario"] = {
      {"name", m.scenario_name}, {"file_hash", m.scenario_hash}, {"resolved_ini", m.resolved_ini}};
  j["grid"] = {{"axes", axes_json(m.axes)}, {"zip", m.zip}, {"points", m.total}};
  j["shard"] = {{"index", m.shard.index},
                {"count", m.shard.count},
                {"points",
                 {{"first", m.shard.index},
                  {"stride", m.shard.count},
                  {"count", m.shard.row_count(m.total)}}}};
  return j.dump(2) + "\n";
}

Manifest read_manifest(const std::filesystem::path& path) {
  std::ifstream in(path, std::ios::binary);
  if (!in) throw SweepInputError(path.string() + ": missing: not a sweep output folder");
  try {
    const json j = json::parse(in);
    Manifest m;
    // the text fields by where they sit in the JSON
    const std::pair<const char*, std::string Manifest::*> texts[] = {
        {"/sliderlab_version", &Manifest::version},
        {"/scenario/name", &Manifest::scenario_name},
        {"/scenario/file_hash", &Manifest::scenario_hash},
        {"/scenario/resolved_ini", &Manifest::resolved_ini}};
    for (const auto& [where, field] : texts)
      m.*field = j.at(json::json_pointer(where)).get<std::string>();
    for (const json& axis : j.at("grid").at("axes"))
      m.axes.push_back(
          {axis.at("key").get<std::string>(), axis.at("values").get<std::vector<std::string>>()});
    m.zip = j.at("grid").at("zip").get<bool>();
    m.total = j.at("grid").at("points").get<size_t>();
    // a hand-edited grid is refused here, naming this file, not where it is first used
    const Grid grid(m.axes, m.zip, GridSource::in_file("grid"));
    if (grid.size() != m.total)
      throw SweepInputError("grid: " + std::to_string(m.total) + " points stated, " +
                            std::to_string(grid.size()) + " in its axes");
    m.shard = {j.at("shard").at("index").get<size_t>(), j.at("shard").at("count").get<size_t>()};
    if (m.shard.count == 0 || m.shard.index >= m.shard.count)
      throw SweepInputError("shard " + m.shard.text() + " is not I/N with 0 <= I < N");
    return m;
  } catch (const json::exception& e) {
    throw SweepInputError(path.string() + ": not a sweep manifest: " + e.what());
  } catch (const SweepInputError& e) {
    throw SweepInputError(path.string() + ": " + e.what());
  }
}

std::string first_difference(const Manifest& a, const Manifest& b, bool with_shard) {
  if (a.version != b.version) return "sliderlab version (" + a.version + " vs " + b.version + ")";
  if (a.scenario_hash != b.scenario_hash) return "scenario file (its contents differ)";
  if (a.resolved_ini != b.resolved_ini) return "scenario keys (as resolved)";
  if (axes_json(a.axes) != axes_json(b.axes) || a.zip != b.zip || a.total != b.total) return "grid";
  if (with_shard && (a.shard.index != b.shard.index || a.shard.count != b.shard.count))
    return "shard (" + a.shard.text() + " vs " + b.shard.text() + ")";
  return "";
}

}  // namespace sliderlab::sweep
