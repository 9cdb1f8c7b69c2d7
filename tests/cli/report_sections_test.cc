// What a report section reads from a scenario file and from compare's runs.
#include "app/report_sections.h"

#include <gtest/gtest.h>

#include "cli/cli_support.h"

namespace sliderlab::app {
namespace {

TEST(ScenarioHead, SectionAndFiguresFromTheLeadingComment) {
  const ScenarioHead head = scenario_head(
      "# Thesis section 4.5: step tracking, Figs. 4.23-4.25.\n#\n#   Fig. 4.5 too; Fig. 4.5 "
      "again.\n\n[scenario]\nname = x # Fig. 9.9 is not in the head\n");
  EXPECT_EQ(head.section, "4.5");
  EXPECT_EQ(head.figures, "Figs. 4.23-4.25, Fig. 4.5");
  EXPECT_EQ(head.comment,
            "Thesis section 4.5: step tracking, Figs. 4.23-4.25. Fig. 4.5 too; "
            "Fig. 4.5 again.");
  const ScenarioHead none = scenario_head("[scenario]\nname = y\n");
  EXPECT_EQ(none.comment, "");
  EXPECT_EQ(none.section, "");
  EXPECT_EQ(none.figures, "");
}

TEST(ScenarioHead, FigureRangesTakeAHyphenOrAnEnDashAndNoSpaceAfterTheDot) {
  const ScenarioHead head = scenario_head(
      "# Section 3.2 first, then section 4.1. Figs. 4.6\u20134.12, Fig.4.5, Figs. 4.1 - 4.3,\n"
      "# Fig. 7 and Figure 8.1 are no references.\n");
  EXPECT_EQ(head.section, "3.2");
  EXPECT_EQ(head.figures, "Figs. 4.6\u20134.12, Fig.4.5, Figs. 4.1 - 4.3");
}

TEST(ScenarioHead, EveryThesisFileNamesItsSectionAndFigures) {
  for (const char* stem :
       {"4_1_step", "4_2_pp", "4_5_step_disturbance", "4_9_time_varying", "4_11_velocity"}) {
    const ScenarioHead head =
        scenario_head(testing::slurp(std::filesystem::path(SLIDERLAB_SOURCE_DIR) /
                                     "scenarios/thesis" / (std::string(stem) + ".ini")));
    EXPECT_EQ(head.section, std::string(stem).substr(0, 1) + "." +
                                std::string(stem).substr(2, std::string(stem).find('_', 2) - 2))
        << stem;
    EXPECT_NE(head.figures.find("Fig"), std::string::npos) << stem;
  }
}

TEST(MetricsTable, PicksColumnsAndRoundsNumbers) {
  app::Run settled{"no_friction", {}};
  settled.metrics.iae = 1.5333333288302928;
  settled.metrics.ise = 0.99;
  settled.metrics.settling_time_2pct = 4.523;
  settled.metrics.overshoot_pct = 0;
  settled.metrics.steady_state_error = 1.385610935067394e-08;
  settled.metrics.max_tail_error = 3e-08;
  settled.metrics.u_rms = 1.1875;
  app::Run unsettled{"uncompensated", {}};
  unsettled.metrics.iae = 18.74472687919797;
  const report::Table table = metrics_table({settled, unsettled});
  EXPECT_EQ(table.columns, (std::vector<std::string>{"case", "iae", "ise", "settling_time_2pct",
                                                     "overshoot_pct", "steady_state_error",
                                                     "max_tail_error", "u_rms", "diverged"}));
  ASSERT_EQ(table.rows.size(), 2u);
  EXPECT_EQ(table.rows[0], (std::vector<std::string>{"no_friction", "1.533", "0.99", "4.523", "0",
                                                     "1.386e-08", "3e-08", "1.188", "false"}));
  EXPECT_EQ(table.rows[1][1], "18.74");
  EXPECT_EQ(table.rows[1][3], "-");  // never settled
  EXPECT_TRUE(metrics_table({}).rows.empty());
}

}  // namespace
}  // namespace sliderlab::app
