// The manifest reads back as written, and each field that makes two sweeps different is
// the one named.
#include "sweep/manifest.h"

#include <gtest/gtest.h>
#include <unistd.h>

#include <filesystem>
#include <fstream>

#include "sweep/sweep_error.h"

namespace sliderlab::sweep {
namespace {

namespace fs = std::filesystem;

Manifest example() {
  return {.version = build_version(),
          .scenario_name = "4_1_step",
          .scenario_hash = content_hash("[scenario]\nname = 4_1_step\n"),
          .resolved_ini = "[observer]\nk = 5\n",
          .axes = {{"observer.k", {"1", "5"}}, {"observer.mu", {"1", "1.2", "1.5"}}},
          .zip = false,
          .total = 6,
          .shard = {1, 4}};
}

TEST(Manifest, ContentHashIsFnv1a64) {
  // FNV-1a 64 test vectors: "" and "a"
  EXPECT_EQ(content_hash(""), "cbf29ce484222325");
  EXPECT_EQ(content_hash("a"), "af63dc4c8601ec8c");
}

TEST(Manifest, ReadsBackAsWrittenAndStatesTheShardsPoints) {
  const Manifest m = example();
  const std::string json = manifest_json(m);
  // shard 1/4 of 6 points covers points 1 and 5
  EXPECT_NE(json.find("\"first\": 1"), std::string::npos) << json;
  EXPECT_NE(json.find("\"stride\": 4"), std::string::npos) << json;
  EXPECT_NE(json.find("\"count\": 2\n"), std::string::npos) << json;
  const fs::path path = fs::temp_directory_path() /
                        ("sliderlab_manifest_test_" + std::to_string(::getpid()) + ".json");
  std::ofstream(path) << json;
  const Manifest back = read_manifest(path);
  fs::remove(path);
  EXPECT_EQ(manifest_json(back), json);
  EXPECT_EQ(first_difference(m, back, true), "");
}

TEST(Manifest, NamesTheFirstFieldThatDiffers) {
  const Manifest m = example();
  Manifest other = m;
  other.shard = {2, 4};
  EXPECT_EQ(first_difference(m, other, false), "");
  EXPECT_NE(first_difference(m, other, true).find("shard"), std::string::npos);
  other = m;
  other.axes[1].values[2] = "1.6";
  EXPECT_EQ(first_difference(m, other, false), "grid");
  other = m;
  other.resolved_ini += "n = 2\n";
  EXPECT_NE(first_difference(m, other, false).find("scenario keys"), std::string::npos);
  other = m;
  other.scenario_hash = content_hash("changed");
  EXPECT_NE(first_difference(m, other, false).find("scenario file"), std::string::npos);
  other = m;
  other.version = "0.0.1";
  EXPECT_NE(first_difference(m, other, false).find("version"), std::string::npos);
}

TEST(Manifest, AMissingOrForeignFileIsBadInput) {
  const fs::path path = fs::temp_directory_path() /
                        ("sliderlab_manifest_foreign_" + std::to_string(::getpid()) + ".json");
  EXPECT_THROW(read_manifest(path), SweepInputError);
  std::ofstream(path) << "{\"iae\": 1}";
  EXPECT_THROW(read_manifest(path), SweepInputError);
  fs::remove(path);
}

// a grid edited by hand is refused where it is read, naming the file and what is wrong
TEST(Manifest, AnEditedGridIsRefusedNamingTheFile) {
  const fs::path path = fs::temp_directory_path() /
                        ("sliderlab_manifest_grid_" + std::to_string(::getpid()) + ".json");
  const auto error_of = [&](const Manifest& m) {
    std::ofstream(path) << manifest_json(m);
    try {
      read_manifest(path);
    } catch (const SweepInputError& e) {
      return std::string(e.what());
    }
    return std::string("accepted");
  };
  Manifest twice = example();
  twice.axes[1].key = "observer.k";
  EXPECT_EQ(error_of(twice), path.string() + ": grid: key 'observer.k' given twice");
  Manifest miscounted = example();
  miscounted.total = 7;
  EXPECT_EQ(error_of(miscounted), path.string() + ": grid: 7 points stated, 6 in its axes");
  Manifest none = example();
  none.axes.clear();
  EXPECT_EQ(error_of(none), path.string() + ": grid: at least one axis is needed");
  fs::remove(path);
}

}  // namespace
}  // namespace sliderlab::sweep
