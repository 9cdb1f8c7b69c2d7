// Golden traces: every thesis scenario's trace CSV, byte for byte, as a pinned hash.
//
// Each case is run through the library as `sliderlab run` does (scenario::load,
// scenario::build_simulation, sim::Simulation::run, report::write_trace_csv) and the
// file's bytes hashed with FNV-1a 64. The hashes in tests/golden/traces.txt hold for the
// toolchain named there (Debian 12, GCC 12, Bullet float64); on another one the cases
// skip, since another compiler or libm may round differently. A change of behaviour
// fails here; a change made on purpose is pinned again with scripts/update_golden.sh
// (this binary run with UPDATE_GOLDEN=1, which rewrites the data file).
#include <gtest/gtest.h>
#include <unistd.h>

#include <algorithm>
#include <cctype>
#include <cstdint>
#include <cstdio>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <iterator>
#include <map>
#include <ostream>
#include <sstream>
#include <string>
#include <vector>

#include "report/trace.h"
#include "scenario/scenario.h"
#include "sim/simulation.h"

namespace sliderlab {
namespace {

namespace fs = std::filesystem;

const fs::path kSourceDir = SLIDERLAB_SOURCE_DIR;
const fs::path kGoldenFile = kSourceDir / "tests/golden/traces.txt";
constexpr const char* kToolchain = "Debian 12, GCC 12, Bullet float64";

// One pinned run: a scenario file (relative to the source folder) and its command line.
struct GoldenCase {
  std::string scenario;
  std::vector<std::string> command_line;

  std::string key() const {
    std::string k = scenario;
    for (const std::string& argument : command_line) k += " " + argument;
    return k;
  }
  // a test name: the file's stem, then the values of the keys
  std::string name() const {
    std::string n = fs::path(scenario).stem().string();
    for (const std::string& argument : command_line) {
      n += '_';  // appended apart: GCC 12 warns falsely on "_" + string here (bug 105329)
      n += argument.substr(argument.find('=') + 1);
    }
    std::replace_if(
        n.begin(), n.end(), [](char c) { return !std::isalnum(static_cast<unsigned char>(c)); },
        '_');
    return n;
  }
};

// gtest prints a case by its key
void PrintTo(const GoldenCase& c, std::ostream* out) {
  *out << c.key();
}

// every thesis scenario, and stick mode for the two the friction at rest matters to
std::vector<GoldenCase> golden_cases() {
  std::vector<GoldenCase> cases;
  for (const auto& entry : fs::directory_iterator(kSourceDir / "scenarios/thesis"))
    if (entry.path().extension() == ".ini")
      cases.push_back({fs::relative(entry.path(), kSourceDir).string(), {}});
  std::sort(cases.begin(), cases.end(),
            [](const GoldenCase& a, const GoldenCase& b) { return a.scenario < b.scenario; });
  for (const char* stem : {"4_1_step", "4_5_step_disturbance"})
    cases.push_back(
        {"scenarios/thesis/" + std::string(stem) + ".ini", {"--friction.zero_speed=stick"}});
  return cases;
}

// FNV-1a, 64 bits: small, fixed and enough to tell traces apart
std::uint64_t fnv1a64(const std::string& bytes) {
  std::uint64_t hash = 0xcbf29ce484222325ULL;
  for (const char c : bytes) {
    hash ^= static_cast<unsigned char>(c);
    hash *= 0x100000001b3ULL;
  }
  return hash;
}

std::string hex(std::uint64_t value) {
  char buffer[17];
  std::snprintf(buffer, sizeof buffer, "%016llx", static_cast<unsigned long long>(value));
  return buffer;
}

std::string trace_hash(const GoldenCase& c) {
  scenario::LoadOptions options;
  options.command_line = c.command_line;
  const scenario::Scenario s = scenario::load(kSourceDir / c.scenario, options);
  const sim::RunResult result = sim::Simulation(scenario::build_simulation(s)).run();
  const fs::path file =
      fs::temp_directory_path() /
      ("sliderlab_golden_" + std::to_string(::getpid()) + "_" + c.name() + ".csv");
  report::write_trace_csv(result.trace, file);
  std::ifstream in(file, std::ios::binary);
  const std::string bytes{std::istreambuf_iterator<char>(in), std::istreambuf_iterator<char>()};
  in.close();
  fs::remove(file);
  return hex(fnv1a64(bytes));
}

// "" when this build is the toolchain the hashes hold for, else what it is instead
std::string toolchain_difference() {
  std::string os = "an unknown system";
  std::ifstream release("/etc/os-release");
  std::string id, version, line;
  while (std::getline(release, line)) {
    if (line.rfind("ID=", 0) == 0) id = line.substr(3);
    if (line.rfind("VERSION_ID=", 0) == 0) version = line.substr(11);
  }
  version.erase(std::remove(version.begin(), version.end(), '"'), version.end());
  if (!id.empty()) os = id + " " + version;
  const bool debian_12 = id == "debian" && version == "12";
#if defined(__clang__)
  const std::string compiler = "clang " + std::to_string(__clang_major__);
  const bool gcc_12 = false;
#elif defined(__GNUC__)
  const std::string compiler = "GCC " + std::to_string(__GNUC__);
  const bool gcc_12 = __GNUC__ == 12;
#else
  const std::string compiler = "an unknown compiler";
  const bool gcc_12 = false;
#endif
#ifdef BT_USE_DOUBLE_PRECISION
  const std::string bullet = "Bullet float64";
  const bool float64 = true;
#else
  const std::string bullet = "Bullet float32";
  const bool float64 = false;
#endif
  if (debian_12 && gcc_12 && float64) return "";
  return os + ", " + compiler + ", " + bullet;
}

bool updating() {
  const char* update = std::getenv("UPDATE_GOLDEN");
  return update && std::string(update) == "1";
}

// scenario key -> hash; lines are "SCENARIO [--key=value ...] HASH", # starts a comment
std::map<std::string, std::string> pinned_hashes() {
  std::map<std::string, std::string> hashes;
  std::ifstream in(kGoldenFile);
  std::string line;
  while (std::getline(in, line)) {
    if (line.empty() || line[0] == '#') continue;
    const size_t last_space = line.rfind(' ');
    if (last_space == std::string::npos) continue;
    hashes[line.substr(0, last_space)] = line.substr(last_space + 1);
  }
  return hashes;
}

class GoldenTrace : public ::testing::TestWithParam<GoldenCase> {};

TEST_P(GoldenTrace, TraceBytesMatchThePinnedHash) {
  if (updating()) GTEST_SKIP() << "UPDATE_GOLDEN=1: rewriting " << kGoldenFile;
  const std::string difference = toolchain_difference();
  if (!difference.empty())
    GTEST_SKIP() << "golden hashes hold for " << kToolchain << "; this build is " << difference;
  const auto hashes = pinned_hashes();
  const auto pinned = hashes.find(GetParam().key());
  ASSERT_NE(pinned, hashes.end()) << "no golden hash for '" << GetParam().key() << "' in "
                                  << kGoldenFile << ": run scripts/update_golden.sh";
  EXPECT_EQ(trace_hash(GetParam()), pinned->second)
      << GetParam().key() << ": the trace changed. If that is meant, run scripts/update_golden.sh "
      << "and say why in the commit";
}

INSTANTIATE_TEST_SUITE_P(Thesis, GoldenTrace, ::testing::ValuesIn(golden_cases()),
                         [](const ::testing::TestParamInfo<GoldenCase>& param) {
                           return param.param.name();
                         });

TEST(GoldenTraces, EveryPinnedEntryIsACase) {
  if (updating()) GTEST_SKIP() << "UPDATE_GOLDEN=1";
  std::vector<std::string> keys;
  for (const GoldenCase& c : golden_cases()) keys.push_back(c.key());
  for (const auto& [key, hash] : pinned_hashes())
    EXPECT_NE(std::find(keys.begin(), keys.end(), key), keys.end())
        << "stale entry '" << key << "' in " << kGoldenFile << ": run scripts/update_golden.sh";
}

TEST(GoldenTraces, UpdateRewritesTheDataFileOnRequest) {
  if (!updating()) GTEST_SKIP() << "set UPDATE_GOLDEN=1 (scripts/update_golden.sh) to rewrite";
  const std::string difference = toolchain_difference();
  ASSERT_TRUE(difference.empty()) << "refusing to pin hashes for " << kToolchain << " on "
                                  << difference;
  std::ostringstream text;
  text << "# Golden trace hashes: FNV-1a 64 of each run's trace.csv bytes.\n"
       << "# Toolchain: " << kToolchain << " (other toolchains skip).\n"
       << "# Regenerate on purpose with scripts/update_golden.sh; say why in the commit.\n"
       << "# SCENARIO [--section.key=value ...] HASH\n";
  for (const GoldenCase& c : golden_cases()) text << c.key() << " " << trace_hash(c) << "\n";
  const fs::path temporary = kGoldenFile.string() + ".tmp";
  {
    std::ofstream out(temporary, std::ios::binary);
    out << text.str();
    ASSERT_TRUE(out.good()) << "cannot write " << temporary;
  }
  fs::rename(temporary, kGoldenFile);
  std::printf("%s", text.str().c_str());
}

}  // namespace
}  // namespace sliderlab
