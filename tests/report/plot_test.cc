// The plot script: one colour per case in every panel, F_hat only for a case whose
// observer ran, a y range with a margin around the reference, a force panel in position
// mode, legends right of the data, data decimated to the pixel columns; and a png of
// the requested size from gnuplot.
#include "report/plot.h"

#include <gtest/gtest.h>
#include <unistd.h>

#include <cctype>
#include <cmath>
#include <cstdint>
#include <filesystem>
#include <fstream>
#include <map>
#include <optional>
#include <set>
#include <sstream>
#include <string>
#include <vector>

namespace sliderlab::report {
namespace {

namespace fs = std::filesystem;

constexpr double kDt = 1e-3;         // s
constexpr double kDuration = 20;     // s
constexpr double kCoulomb = 6.0;     // N
constexpr double kMinMargin = 0.05;  // of the data's span, on each side

// A step response toward r_p = 1 with friction chattering at rest (chatter = true) or
// smooth; F_hat ramps to the Coulomb level.
sim::Trace synthetic(bool chatter, double reach) {
  sim::Trace trace;
  const long n = std::lround(kDuration / kDt);
  for (long k = 0; k < n; ++k) {
    sim::TraceRow r;
    r.t = static_cast<double>(k) * kDt;
    r.r_p = 1.0;
    r.p = reach * (1 - std::exp(-r.t));
    r.v = reach * std::exp(-r.t);
    r.u = 2 * std::exp(-r.t);
    r.u_delayed = r.t < 0.2 ? 0.0 : 2 * std::exp(-(r.t - 0.2));
    r.F = chatter ? (k % 2 ? kCoulomb : -kCoulomb) : kCoulomb * std::exp(-r.t);
    r.F_hat = kCoulomb * (1 - std::exp(-r.t));
    r.r_v = 0.5;
    trace.rows.push_back(r);
  }
  return trace;
}

struct Key {
  int dash;
  std::string colour, title;
};

// the text between `before` at `at` and the next `until`, advancing `at` past it; nullopt
// when `before` does not start there
std::optional<std::string> field(const std::string& text, size_t& at, const std::string& before,
                                 char until) {
  if (text.compare(at, before.size(), before) != 0) return std::nullopt;
  const size_t start = at + before.size();
  const size_t end = text.find(until, start);
  if (end == std::string::npos || end == start) return std::nullopt;
  at = end + 1;
  return text.substr(start, end - start);
}

// every "keyentry with lines lw 2 dt D lc rgb 'COLOUR' title 'TITLE'" of the script
std::vector<Key> keys_of(const std::string& script) {
  const std::string entry = "keyentry with lines lw 2 dt ";
  std::vector<Key> keys;
  for (size_t at = script.find(entry); at != std::string::npos; at = script.find(entry, at)) {
    size_t next = at;
    const auto dash = field(script, next, entry, ' ');
    const auto colour = dash ? field(script, next, "lc rgb '", '\'') : std::nullopt;
    const auto title = colour ? field(script, next, " title '", '\'') : std::nullopt;
    if (title && dash->size() == 1 && std::isdigit(static_cast<unsigned char>((*dash)[0])))
      keys.push_back({std::stoi(*dash), *colour, *title});
    at = next > at ? next : at + 1;
  }
  return keys;
}

// every "set yrange [LOW:HIGH]" of the script
std::vector<std::pair<double, double>> y_ranges(const std::string& script) {
  const std::string command = "set yrange [";
  std::vector<std::pair<double, double>> out;
  for (size_t at = script.find(command); at != std::string::npos; at = script.find(command, at)) {
    size_t next = at;
    const auto low = field(script, next, command, ':');
    const auto high = low ? field(script, --next, ":", ']') : std::nullopt;
    if (high) out.push_back({std::stod(*low), std::stod(*high)});
    at = next > at ? next : at + 1;
  }
  return out;
}

class PlotScript : public ::testing::Test {
 protected:
  sim::Trace uncompensated_ = synthetic(true, 0.07);
  sim::Trace compensated_ = synthetic(false, 1.0);
  std::vector<PlotCase> cases_ = {{"uncompensated", "", false, &uncompensated_},
                                  {"compensated", "", true, &compensated_}};
  std::string script(sim::TrackedSignal tracked, const PlotLayout& layout = {}) const {
    return plot_script(cases_, {&uncompensated_, &compensated_}, "4_1_step", tracked, layout);
  }
};

TEST_F(PlotScript, EachCaseKeepsOneColourInEveryPanel) {
  std::map<std::string, std::set<std::string>> colours;  // case -> colours it is drawn in
  for (const Key& k : keys_of(script(sim::TrackedSignal::position))) {
    if (k.title == "r_p") continue;
    colours[k.title.substr(0, k.title.find(' '))].insert(k.colour);
  }
  ASSERT_EQ(colours.size(), 2u);
  EXPECT_EQ(colours["uncompensated"].size(), 1u);
  EXPECT_EQ(colours["compensated"].size(), 1u);
  EXPECT_NE(*colours["uncompensated"].begin(), *colours["compensated"].begin());
}

TEST_F(PlotScript, EstimateOnlyForTheCaseWhoseObserverRan) {
  std::set<std::string> titles;
  for (const Key& k : keys_of(script(sim::TrackedSignal::position))) titles.insert(k.title);
  EXPECT_TRUE(titles.count("compensated F_hat"));
  EXPECT_FALSE(titles.count("uncompensated F_hat"));
  EXPECT_TRUE(titles.count("uncompensated F"));
}

TEST_F(PlotScript, PositionModeHasAForcePanelWithCommandAndDrive) {
  const std::string s = script(sim::TrackedSignal::position);
  EXPECT_NE(s.find("set ylabel 'force (N)'"), std::string::npos);
  std::set<std::string> titles;
  for (const Key& k : keys_of(s)) titles.insert(k.title);
  EXPECT_TRUE(titles.count("compensated u"));
  EXPECT_TRUE(titles.count("compensated u_delayed+F_comp"));
  EXPECT_EQ(y_ranges(s).size(), 4u);  // position, velocity, force, friction
  EXPECT_EQ(y_ranges(script(sim::TrackedSignal::velocity)).size(), 3u);
}

TEST_F(PlotScript, ReferenceSitsInsideTheYRangeWithAMargin) {
  // position panel: the data span [0, 1] (p from 0, r_p = 1)
  const auto position = y_ranges(script(sim::TrackedSignal::position)).front();
  EXPECT_GE(position.second - 1.0, kMinMargin * 1.0);
  EXPECT_GE(0.0 - position.first, kMinMargin * 1.0);
  // velocity mode: r_v = 0.5 constant, v in [0, 1]
  const auto velocity = y_ranges(script(sim::TrackedSignal::velocity)).front();
  EXPECT_GE(velocity.second - 1.0, kMinMargin);
  EXPECT_LE(velocity.first, -kMinMargin);
}

TEST_F(PlotScript, ChatterIsABandUnderTheLines) {
  const std::string s = script(sim::TrackedSignal::position);
  // friction panel (the 4th): the chattering F is a band, the smooth F a line
  const size_t friction = s.find("set ylabel 'friction (N)'");
  const size_t plot = s.find("plot ", friction);
  const std::string clauses = s.substr(plot, s.find('\n', plot) - plot);
  const size_t band = clauses.find("filledcurves");
  ASSERT_NE(band, std::string::npos);
  EXPECT_NE(clauses.find("transparent"), std::string::npos);
  EXPECT_LT(band, clauses.find("with lines"));  // drawn first, under every line
}

TEST_F(PlotScript, DataIsDecimatedToThePlotWidth) {
  const PlotLayout layout;
  const std::string s = script(sim::TrackedSignal::position, layout);
  // every data row is "t y" or "t low high"; 20 000 samples per series in the traces
  std::istringstream in(s);
  std::string line;
  size_t rows = 0, blocks = 0;
  bool inside = false;
  while (std::getline(in, line)) {
    if (line.rfind("$", 0) == 0 && line.find("<< EOD") != std::string::npos) {
      inside = true;
      ++blocks;
    } else if (line == "EOD") {
      inside = false;
    } else if (inside && !line.empty()) {
      ++rows;
    }
  }
  ASSERT_GT(blocks, 0u);
  // curves: r_p, 2 p, 2 v, 4 forces, 2 F + 1 F_hat = 12, each at most 2 rows per column
  EXPECT_LE(rows, 12u * 2u * static_cast<size_t>(layout.plot_width()));
}

TEST_F(PlotScript, LegendsSitRightOfThePlotArea) {
  const PlotLayout layout;
  const std::string s = script(sim::TrackedSignal::position, layout);
  const std::string key_at = "set key at screen ";
  const double right = static_cast<double>(layout.left + layout.plot_width()) / layout.width;
  int keys = 0;
  for (size_t at = s.find(key_at); at != std::string::npos; at = s.find(key_at, at + 1), ++keys) {
    size_t next = at;
    const auto x = field(s, next, key_at, ',');
    ASSERT_TRUE(x) << s.substr(at, 40);
    EXPECT_GT(std::stod(*x), right);
  }
  EXPECT_EQ(keys, 4);
}

TEST_F(PlotScript, GnuplotWritesAPngOfTheRequestedSize) {
  if (!plotting_available()) GTEST_SKIP() << "gnuplot not on PATH";
  const fs::path dir =
      fs::temp_directory_path() / ("sliderlab_plot_test_" + std::to_string(::getpid()));
  fs::create_directories(dir);
  const PlotLayout layout{.width = 900, .panel_height = 200};
  const fs::path png = dir / "plot.png";
  plot_cases(cases_, "4_1_step", sim::TrackedSignal::position, png, layout);
  std::ifstream in(png, std::ios::binary);
  ASSERT_TRUE(in);
  unsigned char header[24] = {};
  in.read(reinterpret_cast<char*>(header), sizeof header);
  ASSERT_EQ(in.gcount(), 24);
  EXPECT_EQ(std::string(reinterpret_cast<char*>(header) + 1, 3), "PNG");
  const auto be32 = [&](int at) {
    return static_cast<int>((uint32_t{header[at]} << 24) | (uint32_t{header[at + 1]} << 16) |
                            (uint32_t{header[at + 2]} << 8) | uint32_t{header[at + 3]});
  };
  EXPECT_EQ(be32(16), 900);               // IHDR width
  EXPECT_EQ(be32(20), layout.height(4));  // IHDR height
  fs::remove_all(dir);
}

}  // namespace
}  // namespace sliderlab::report
