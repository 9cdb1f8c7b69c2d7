// `sliderlab report` in process over a small folder of short scenarios: the page links only
// files that were written, lists each experiment in order, is the same bytes twice, and a
// report that fails leaves its output folder as it was.
#include "cli/report_command.h"

#include <gtest/gtest.h>

#include <cstdio>
#include <fstream>

#include "app/report.h"
#include "app/runs.h"
#include "check/check.h"
#include "cli/cli_support.h"
#include "cli/command_line.h"
#include "cli/sweep_command.h"
#include "report/html_page.h"
#include "report/metric_table.h"
#include "report/plot.h"
#include "scenario/load.h"
#include "scenario/measure.h"
#include "util/natural_order.h"

namespace sliderlab::cli {
namespace {

namespace fs = std::filesystem;
using testing::slurp;

class ReportCommand : public testing::CommandTest {
 protected:
  // the thesis scenarios, shortened to 3 s, with the rig found from the copy
  fs::path scenarios(const std::string& sweeps) {
    const fs::path folder = dir_ / "scenarios";
    fs::create_directories(folder);
    for (const char* stem : {"4_2_pp", "4_1_step"}) {
      std::ofstream(folder / (std::string(stem) + ".ini"))
          << testing::relocated_thesis_scenario(stem, "3");
    }
    std::ofstream(folder / "report_sweeps.cfg") << sweeps;
    return folder;
  }
  static constexpr const char* kSweeps =
      "[4_1_step.ini k]\ntitle = effect of k\ngrid = observer.k=1,10\nset = observer.mu=1\n"
      "overlay = true\n";
};

TEST_F(ReportCommand, EveryLinkIsAWrittenFileOrASection) {
  const fs::path out = dir_ / "out";
  const fs::path folder = scenarios(kSweeps);
  ASSERT_EQ(report_main({folder.string(), "--out", out.string(), "-q"}), 0);
  const std::string html = slurp(out / "index.html");
  const std::vector<std::string> links = report::page_links(html);
  ASSERT_FALSE(links.empty());
  size_t files = 0;
  for (const std::string& link : links) {
    if (link.front() == '#') {
      EXPECT_NE(html.find("id=\"" + link.substr(1) + "\""), std::string::npos) << link;
      continue;
    }
    EXPECT_TRUE(report::is_relative_link(link)) << link;
    EXPECT_TRUE(fs::is_regular_file(out / link)) << link;
    ++files;
  }
  EXPECT_GE(files, 6u);
  // natural order: 4.1 before 4.2; the P-P baseline alone has its analysis
  EXPECT_LT(html.find("<section id=\"4_1_step\">"), html.find("<section id=\"4_2_pp\">"));
  EXPECT_TRUE(fs::exists(out / "4_2_pp/analysis/margins.csv"));
  EXPECT_FALSE(fs::exists(out / "4_1_step/analysis"));
  EXPECT_NE(html.find("critical gain"), std::string::npos);  // analyze's words, on the page
  EXPECT_TRUE(fs::exists(out / "4_1_step/sweep_k/sweep.csv"));
  EXPECT_FALSE(fs::exists(out / "4_2_pp/sweep_k"));
  if (report::plotting_available()) {
    EXPECT_NE(html.find("src=\"4_1_step/sweep_k/overlay.png\""), std::string::npos);
    EXPECT_NE(html.find("src=\"4_2_pp/analysis/bode.png\""), std::string::npos);
  }
  // the metrics table: one row per case compare ran, from its comparison.csv
  for (const char* c : {"no_friction", "uncompensated", "compensated"})
    EXPECT_NE(html.find("<tr><td>" + std::string(c) + "</td>"), std::string::npos) << c;
  // the claims: each one check evaluates on the same file, and the same count as expected
  for (const std::string stem : {"4_1_step", "4_2_pp"}) {
    const check::ScenarioCheck checked = check::check_scenario(folder / (stem + ".ini"));
    ASSERT_FALSE(checked.claims.empty()) << stem;
    size_t as_expected = 0;
    for (const check::ClaimResult& c : checked.claims) {
      EXPECT_NE(html.find(c.name), std::string::npos) << c.name;
      as_expected += c.as_expected() ? 1 : 0;
    }
    const std::string count =
        std::to_string(as_expected) + " / " + std::to_string(checked.claims.size());
    EXPECT_NE(html.find("<td>" + count + "</td>"), std::string::npos) << stem << ": " << count;
  }
  EXPECT_EQ(html.find("<video"), std::string::npos);  // no --render
}

// each case runs once: the claims read the metrics compare measured, the same numbers a
// check measuring every case on its own finds, and an imported case is read from the
// experiment that ran it
TEST_F(ReportCommand, ClaimsReadTheMetricsCompareMeasured) {
  const fs::path folder = dir_ / "thesis";
  fs::create_directories(folder);
  for (const char* stem : {"4_5_step_disturbance", "4_8_sine_disturbance"}) {
    std::ofstream(folder / (std::string(stem) + ".ini"))
        << testing::relocated_thesis_scenario(stem, "4");
  }
  app::ComparedMetrics compared;
  size_t compare_cases_run = 0;
  for (const char* stem : {"4_5_step_disturbance", "4_8_sine_disturbance"}) {
    const fs::path file = folder / (std::string(stem) + ".ini");
    app::CompareRequest request;
    request.scenario = file;
    request.out = dir_ / stem;
    request.plot = false;
    request.trace_every = 10;
    const std::vector<app::Run> measured = app::compare(request).runs;
    compare_cases_run += measured.size();
    // compare's metrics, on every tick whatever --trace-every keeps, are a lone run's
    const scenario::CaseSet set = scenario::cases_of(file);
    for (const app::Run& c : measured)
      EXPECT_EQ(
          report::metrics_json(c.metrics),
          report::metrics_json(
              scenario::measure(scenario::load(file, scenario::with_case({}, *set.find(c.name))))
                  .metrics))
          << stem << "/" << c.name;
    compared.add(file, measured);
  }
  const fs::path sine = folder / "4_8_sine_disturbance.ini";
  const app::ReportExperiment e{
      sine, "4_8_sine_disturbance", scenario::load(sine), {}, check::prepare_check(sine)};
  const std::vector<report::ClaimRow> rows = app::experiment_claims(e, std::cref(compared)).rows;
  EXPECT_EQ(compared.measured(), 0u);  // nothing ran twice, the imported case neither
  EXPECT_EQ(compared.reused(), e.claims.cases.size());
  EXPECT_GT(e.claims.cases.size(), 5u);  // 4.8's five and 4.5's uncompensated
  const check::ScenarioCheck alone = check::check_scenario(sine);
  ASSERT_EQ(rows.size(), alone.claims.size());
  for (size_t i = 0; i < rows.size(); ++i) {
    EXPECT_EQ(rows[i].observed_holds, alone.claims[i].observed_holds) << rows[i].claim;
    EXPECT_EQ(rows[i].margin, alone.claims[i].margin) << rows[i].claim;
  }
  EXPECT_GT(compare_cases_run, 0u);
}

// a claim over a [sweep] shows the points it read: a table with a row per point (the
// metric as measured at that point alone), the points' CSV (the rows `sliderlab sweep`
// writes for the same grid) and, with gnuplot, a figure per metric read
TEST_F(ReportCommand, AClaimOverASweepShowsThePointsItRead) {
  const fs::path folder = scenarios("");
  std::ofstream(folder / "4_1_step.ini", std::ios::app)
      << "\n[sweep k]\nmeaning = two gains\nfigure = Fig. 4.6\ngrid = observer.k=1,20\n"
         "[claim k_helps]\nref = 4.1\nexpr = k.iae.decreasing == 1\nexpect = holds\n";
  const fs::path out = dir_ / "out";
  ASSERT_EQ(report_main({folder.string(), "--out", out.string(), "-q"}), 0);
  const std::string html = slurp(out / "index.html");
  EXPECT_NE(html.find("points the claims read: sweep k (Fig. 4.6): two gains; observer.k, 2 "
                      "points"),
            std::string::npos);
  const fs::path file = folder / "4_1_step.ini";
  for (const char* k : {"1", "20"}) {
    scenario::LoadOptions load;
    load.overrides = {{"observer.k", k}};
    char iae[32];
    std::snprintf(iae, sizeof iae, "%.4g",
                  scenario::measure(scenario::load(file, load)).metrics.iae);
    EXPECT_NE(html.find("<tr><td>" + std::string(k) + "</td><td>" + iae + "</td></tr>"),
              std::string::npos)
        << "k = " << k << ", iae " << iae;
  }
  ASSERT_EQ(sweep_main({file.string(), "--grid", "observer.k=1,20", "--out",
                        (dir_ / "swept").string(), "-q", "--no-plot", "--jobs", "1"}),
            0);
  EXPECT_EQ(slurp(out / "4_1_step/claim_sweeps/k.csv"), slurp(dir_ / "swept/sweep.csv"));
  EXPECT_NE(html.find("href=\"4_1_step/claim_sweeps/k.csv\""), std::string::npos);
  if (report::plotting_available()) {
    EXPECT_TRUE(fs::is_regular_file(out / "4_1_step/claim_sweeps/k_iae.png"));
  }
}

TEST_F(ReportCommand, SameInputSameBytes) {
  const fs::path folder = scenarios(kSweeps);
  ASSERT_EQ(report_main({folder.string(), "--out", (dir_ / "a").string(), "-q"}), 0);
  ASSERT_EQ(report_main({folder.string(), "--out", (dir_ / "a").string(), "-q"}), 0);  // again
  ASSERT_EQ(report_main({folder.string(), "--out", (dir_ / "b").string(), "-q"}), 0);
  for (const char* file : {"index.html", "4_1_step/compare/comparison.csv",
                           "4_1_step/sweep_k/sweep.csv", "4_2_pp/analysis/margins.csv"})
    EXPECT_EQ(slurp(dir_ / "a" / file), slurp(dir_ / "b" / file)) << file;
}

TEST_F(ReportCommand, AFailedReportLeavesTheFolderAsItWas) {
  const fs::path out = dir_ / "out";
  fs::create_directories(out);
  std::ofstream(out / ".sliderlab") << "written by sliderlab\n";
  std::ofstream(out / "earlier.txt") << "earlier";
  // the sweep of the second experiment refuses its key, after the first one ran
  const fs::path folder =
      scenarios("[4_2_pp.ini bad]\ntitle = t\ngrid = observer.k=1,2\nset = plant.mass=-1\n");
  EXPECT_THROW(report_main({folder.string(), "--out", out.string(), "-q"}), std::exception);
  std::vector<std::string> left;
  for (const fs::directory_entry& entry : fs::directory_iterator(out))
    left.push_back(entry.path().filename().string());
  std::sort(left.begin(), left.end());
  EXPECT_EQ(left, (std::vector<std::string>{".sliderlab", "earlier.txt"}));
  EXPECT_EQ(slurp(out / "earlier.txt"), "earlier");
  for (const fs::directory_entry& entry : fs::directory_iterator(dir_))
    EXPECT_EQ(entry.path().filename().string().find(".out.earlier"), std::string::npos);
}

TEST_F(ReportCommand, AnInterruptedReportLeavesTheFolderAsItWas) {
  const fs::path out = dir_ / "out";
  fs::create_directories(out);
  std::ofstream(out / ".sliderlab") << "written by sliderlab\n";
  std::ofstream(out / "earlier.txt") << "earlier";
  // SIGINT 2 s in, while the thesis scenarios run (the whole report takes far longer)
  const fs::path err = dir_ / "report.err";
  const testing::CommandResult r =
      sliderlab("report scenarios/thesis --out '" + out.string() + "' -q 2>'" + err.string() +
                "' & pid=$!; sleep 2; kill -INT $pid; wait $pid");
  EXPECT_EQ(r.exit_code, 130) << slurp(err);
  EXPECT_NE(slurp(err).find("sliderlab report: interrupted (SIGINT)"), std::string::npos)
      << slurp(err);
  std::vector<std::string> left;
  for (const fs::directory_entry& entry : fs::directory_iterator(out))
    left.push_back(entry.path().filename().string());
  std::sort(left.begin(), left.end());
  EXPECT_EQ(left, (std::vector<std::string>{".sliderlab", "earlier.txt"}));
  for (const fs::directory_entry& entry : fs::directory_iterator(dir_))
    EXPECT_EQ(entry.path().filename().string().find(".out.earlier"), std::string::npos);
}

// a key the run does not read: compare, the sweep and analyze each notice it
fs::path with_unused_key(const fs::path& folder) {
  const fs::path file = folder / "4_1_step.ini";
  const std::string text = slurp(file);  // read before the stream truncates the file
  std::ofstream(file) << testing::replace_all(text, "\nshape = step\n",
                                              "\nshape = step\nperiod = 3\n");
  return file;
}

TEST_F(ReportCommand, QuietMeansNoWarningsAndOtherwiseEachOnce) {
  const fs::path folder = scenarios(kSweeps);
  const fs::path file = with_unused_key(folder);
  const auto quiet =
      sliderlab("report '" + folder.string() + "' -q --out '" + (dir_ / "a").string() + "'");
  ASSERT_EQ(quiet.exit_code, 0) << quiet.err;
  EXPECT_EQ(quiet.err, "");
  const auto loud = sliderlab("report '" + folder.string() + "' --out '" + (dir_ / "b").string() +
                              "' 2>&1 >/dev/null | grep warning");
  const std::string warning = file.string() +
                              ": position_reference.period: warning: not used: "
                              "position_reference.shape = step does not read it\n";
  EXPECT_EQ(loud.out, warning);
}

// the sweep's "--resume continues" hint is the sweep command's: a report starts afresh
TEST_F(ReportCommand, AReportStoppedDuringASweepSaysNothingOfResuming) {
  const fs::path folder = scenarios(
      "[4_1_step.ini big]\ntitle = t\ngrid = observer.k=1:20:20\ngrid = observer.mu=1:2:20\n");
  const fs::path out = dir_ / "out";
  const fs::path partial = out / "4_1_step/sweep_big/sweep.csv.partial";
  const fs::path err = dir_ / "report.err";
  // the stop is sent once the sweep has started writing rows
  const auto r =
      sliderlab("report '" + folder.string() + "' -q --out '" + out.string() + "' 2>'" +
                err.string() + "' & pid=$!; for i in $(seq 600); do [ -e '" + partial.string() +
                "' ] && break; sleep 0.05; done; kill -INT $pid; wait $pid");
  EXPECT_EQ(r.exit_code, 130) << slurp(err);
  EXPECT_EQ(slurp(err), "sliderlab report: interrupted (SIGINT)\n");
  EXPECT_FALSE(fs::exists(out));  // a new folder, removed again
}

TEST_F(ReportCommand, BadInputIsRefusedBeforeAnythingIsWritten) {
  const fs::path out = dir_ / "out";
  const auto refused = [&](std::vector<std::string> args, const std::string& fragment) {
    try {
      report_main(args);
      ADD_FAILURE() << "accepted: " << fragment;
    } catch (const UsageError& e) {
      EXPECT_NE(std::string(e.what()).find(fragment), std::string::npos) << e.what();
    }
    EXPECT_FALSE(fs::exists(out)) << fragment;
  };
  refused({(dir_ / "nope").string(), "--out", out.string()}, "is not a folder");
  fs::create_directories(dir_ / "empty");
  std::ofstream(dir_ / "empty/notes.txt") << "no scenario here";
  refused({(dir_ / "empty").string(), "--out", out.string()}, "holds no scenario file");
  refused({"--out", out.string()}, "missing DIR");
  const fs::path folder = scenarios("[4_9_nothing.ini k]\ntitle = t\ngrid = observer.k=1,2\n");
  refused({folder.string(), "--out", out.string()}, "no such scenario");
  refused({folder.string(), folder.string(), "--out", out.string()}, "unexpected argument");
  std::ofstream(dir_ / "a_file") << "x";
  std::ofstream(folder / "report_sweeps.cfg") << "";
  refused({folder.string(), "--out", (dir_ / "a_file").string()}, "--out");
}

TEST(NaturalOrder, SectionNumbersAsNumbers) {
  std::vector<std::string> names = {
      "4_10_fixed.ini",     "4_2_pp.ini",         "4_1_step.ini",        "4_11_velocity.ini",
      "4_6_logcosh_k5.ini", "4_6_logcosh_k1.ini", "4_9_time_varying.ini"};
  std::sort(names.begin(), names.end(), util::natural_less);
  EXPECT_EQ(names, (std::vector<std::string>{"4_1_step.ini", "4_2_pp.ini", "4_6_logcosh_k1.ini",
                                             "4_6_logcosh_k5.ini", "4_9_time_varying.ini",
                                             "4_10_fixed.ini", "4_11_velocity.ini"}));
  EXPECT_FALSE(util::natural_less("a", "a"));
  EXPECT_TRUE(util::natural_less("a", "ab"));
  EXPECT_TRUE(util::natural_less("a2", "a010"));
}

}  // namespace
}  // namespace sliderlab::cli
