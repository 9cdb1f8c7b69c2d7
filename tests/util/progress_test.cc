// The progress line on a clock the test moves: nothing in the first second, a live line
// at most ten times a second on a terminal, a whole line every five seconds otherwise, and
// the rate and ETA of the items done since the start.
#include "util/progress.h"

#include <gtest/gtest.h>

#include <algorithm>
#include <sstream>

namespace sliderlab::util {
namespace {

struct Clock {
  double now = 100;
};

ProgressOptions options(Clock& clock, std::ostringstream& out, int terminal) {
  ProgressOptions o;
  o.terminal = terminal;
  o.out = &out;
  o.clock = [&clock] { return clock.now; };
  return o;
}

TEST(Progress, LineStatesDoneRateEtaAndDiverged) {
  Clock clock;
  std::ostringstream out;
  Progress progress("sweep", 1600, "points", options(clock, out, 0));
  clock.now += 10;
  progress.advance(200, 3);
  // 200 in 10 s: 20/s, 1400 left: 70 s
  EXPECT_EQ(progress.line(), "sweep: 200/1600 points (12.5 %), 20/s, ETA 1 min 10 s, 3 diverged");
}

TEST(Progress, TheRateCountsOnlyThisProcesssItems) {
  Clock clock;
  std::ostringstream out;
  Progress progress("sweep", 100, "points", options(clock, out, 0), 60);
  clock.now += 4;
  progress.advance(2);
  // 2 in 4 s: 0.5/s, 38 left: 76 s
  EXPECT_EQ(progress.line(), "sweep: 62/100 points (62.0 %), 0.5/s, ETA 1 min 16 s");
}

TEST(Progress, NotOnATerminalOneWholeLineEveryFiveSeconds) {
  Clock clock;
  std::ostringstream out;
  {
    Progress progress("sweep", 1000, "points", options(clock, out, 0));
    for (int step = 0; step < 96; ++step) {  // 12 s in steps of 1/8 s (exact in binary)
      clock.now += 0.125;
      progress.advance();
    }
    // lines at 5 s and 10 s, then the final one
  }
  const std::string text = out.str();
  EXPECT_EQ(std::count(text.begin(), text.end(), '\n'), 3) << text;
  EXPECT_EQ(text.find('\r'), std::string::npos);
  EXPECT_NE(text.find("sweep: 40/1000 points (4.0 %), 8/s"), std::string::npos) << text;
  EXPECT_NE(text.find("sweep: 80/1000 points"), std::string::npos) << text;
  EXPECT_NE(text.find("sweep: 96/1000 points (9.6 %), 8/s"), std::string::npos) << text;
}

TEST(Progress, OnATerminalALiveLineRedrawnInPlace) {
  Clock clock;
  std::ostringstream out;
  Progress progress("compare", 3, "cases", options(clock, out, 1));
  clock.now += 0.5;
  progress.advance();
  EXPECT_EQ(out.str(), "");                // the first second shows nothing
  for (int step = 0; step < 16; ++step) {  // to 1.5 s in steps of 1/16 s
    clock.now += 0.0625;
    progress.update();
  }
  // from 1 s on, at most every 0.1 s: at 1, 1.125, 1.25, 1.375 and 1.5 s
  const std::string live = out.str();
  EXPECT_EQ(std::count(live.begin(), live.end(), '\r'), 5) << live;
  EXPECT_EQ(live.find('\n'), std::string::npos);
  progress.advance(2);
  progress.finish();
  EXPECT_EQ(out.str().back(), '\n');
  EXPECT_NE(out.str().find("compare: 3/3 cases (100.0 %)"), std::string::npos) << out.str();
}

TEST(Progress, AShortLoopOrQuietShowsNothing) {
  Clock clock;
  std::ostringstream out;
  {
    Progress quick("sweep", 4, "points", options(clock, out, 1));
    clock.now += 0.9;
    quick.advance(4);
  }
  ProgressOptions quiet = options(clock, out, 1);
  quiet.quiet = true;
  {
    Progress silenced("sweep", 4, "points", quiet);
    clock.now += 30;
    silenced.advance(4);
  }
  EXPECT_EQ(out.str(), "");
}

}  // namespace
}  // namespace sliderlab::util
