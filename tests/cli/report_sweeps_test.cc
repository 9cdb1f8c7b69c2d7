// The report's sweeps file: what it accepts and the one line naming what it refuses.
#include "app/report_sweeps.h"

#include <gtest/gtest.h>

#include "app/input_error.h"

namespace sliderlab::app {
namespace {

TEST(ReportSweeps, ReadsSectionsInOrder) {
  const std::vector<ReportSweep> sweeps = parse_report_sweeps(
      "# comment\n[4_1_step.ini k]  # why\ntitle = Figs. 4.6-4.8: k\ngrid = observer.k=1,2,5\n"
      "set = observer.mu=1\noverlay = true\n\n[4_1_step.ini k_mu]\ngrid = observer.k=1:20:12\n"
      "grid = observer.mu=1:2:11\n",
      "f.cfg");
  ASSERT_EQ(sweeps.size(), 2u);
  EXPECT_EQ(sweeps[0].scenario, "4_1_step.ini");
  EXPECT_EQ(sweeps[0].name, "k");
  EXPECT_EQ(sweeps[0].title, "Figs. 4.6-4.8: k");
  EXPECT_EQ(sweeps[0].grid, std::vector<std::string>{"observer.k=1,2,5"});
  EXPECT_EQ(sweeps[0].set, std::vector<std::string>{"observer.mu=1"});
  EXPECT_TRUE(sweeps[0].overlay);
  EXPECT_EQ(sweeps[0].points, 3u);
  EXPECT_EQ(sweeps[1].points, 12u * 11u);
  EXPECT_FALSE(sweeps[1].overlay);
}

TEST(ReportSweeps, RefusesWithFileLineAndKey) {
  const auto refused = [](const std::string& text, const std::string& fragment) {
    try {
      parse_report_sweeps(text, "f.cfg");
      ADD_FAILURE() << "accepted: " << text;
    } catch (const InputError& e) {
      EXPECT_NE(std::string(e.what()).find(fragment), std::string::npos) << e.what();
      // the words are the file's: the command line is not blamed, nor --force suggested
      EXPECT_EQ(std::string(e.what()).find("command line"), std::string::npos) << e.what();
      EXPECT_EQ(std::string(e.what()).find("--force"), std::string::npos) << e.what();
    }
  };
  refused("title = x\n", "f.cfg:1: a key before");
  refused("[a.ini]\n", "f.cfg:1: a section is");
  refused("[a.ini k/../x]\ngrid = observer.k=1\n", "NAME of");
  refused("[a.ini k]\ngrid = observer.k=1\n[a.ini k]\ngrid = observer.k=1\n", "f.cfg:3:");
  refused("[a.ini k]\ncolour = red\n", "f.cfg:2: unknown key 'colour'");
  refused("[a.ini k]\njust words\n", "f.cfg:2: expected key = value");
  refused("[a.ini k]\ntitle = t\n", "f.cfg:1: grid: one or two axes, not 0");
  refused("[a.ini k]\ngrid = a.b=1\ngrid = c.d=1\ngrid = e.f=1\n", "one or two axes, not 3");
  // the file's words are named as the file's: no "command line", no --force to suggest
  refused("[a.ini k]\ngrid = observer.k\n",
          "f.cfg:1: grid: 'observer.k': not KEY=V1,V2,..., KEY=START:STOP:N or "
          "KEY=log:START:STOP:N");
  refused("[a.ini k]\ngrid = observer.k=1:2:401\n",
          "f.cfg:1: grid: 'observer.k=1:2:401': N over the limit of 400 points");
  refused("[a.ini k]\ngrid = observer.k=1:2:21\ngrid = observer.mu=1:2:20\n",
          "420 points; a report sweep runs at most 400");
  refused("[a.ini k]\ngrid = observer.k=1:2:401\n", "grid:");
  refused("[a.ini k]\ngrid = observer.k=1:2:9\noverlay = true\n", "overlay: needs one axis");
  refused("[a.ini k]\ngrid = observer.k=1,2\ngrid = observer.mu=1,2\noverlay = true\n",
          "overlay: needs one axis");
  refused("[a.ini k]\noverlay = yes\n", "overlay: true or false");
  refused("[a.ini k]\nset = --observer.k=1\n", "set: write section.key=value");
}

}  // namespace
}  // namespace sliderlab::app
