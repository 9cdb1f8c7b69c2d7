// The report's one HTML page, from plain data (nothing here runs a simulation):
//
//   Page {Sections: the experiment's words and figure numbers, its panels, metrics table,
//   claims and the sweep points they read, sweep figures, stability figures, video}
//     → index.html text: a summary table (experiment, claims as expected, held / expected
//       to hold, a link to its section), then one section per experiment
//
// Every text put into the page is escaped and every link is a relative path below the
// page's folder (checked: anything else throws), so the page opens from disk with no
// server and fetches nothing. A small inline script marks each image and video that did
// not load and writes the counts into the page, so a reader sees a broken figure and a
// headless browser can read the counts from the DOM.
#pragma once

#include <cstddef>
#include <optional>
#include <string>
#include <string_view>
#include <vector>

namespace sliderlab::report {

// One claim of the thesis about an experiment's cases, as a checker evaluated it.
struct ClaimRow {
  std::string claim;             // its name in the scenario file
  std::string reference;         // where the thesis makes it: "section 4.1, Fig. 4.3"
  std::string text;              // the claim in words
  std::string expression;        // over case metrics: "compensated.iae <= 0.5 * uncompensated.iae"
  bool expected_holds = true;    // the verdict this testbed expects
  bool observed_holds = false;   // the verdict of this run
  std::optional<double> margin;  // by how much it holds (> 0) or fails (< 0), if measurable
  bool as_expected() const { return expected_holds == observed_holds; }
};

struct ClaimsSummary {
  std::size_t claims = 0;
  std::size_t as_expected = 0;       // observed verdict == expected verdict
  std::size_t held = 0;              // observed to hold
  std::size_t expected_to_hold = 0;  // expected to hold
};
ClaimsSummary summarise(const std::vector<ClaimRow>& claims);
ClaimsSummary& operator+=(ClaimsSummary& total, const ClaimsSummary& more);

struct Table {
  std::vector<std::string> columns;
  std::vector<std::vector<std::string>> rows;  // each as long as columns
};

// A file beside the page: path relative to the page's folder, '/'-separated.
struct Link {
  std::string path;
  std::string caption;
};

// A sweep a claim reads (a [sweep NAME] of the scenario file): the points it read, with
// their figures, so a verdict over a grid can be seen, not only its statistic.
struct ClaimSweep {
  std::string caption;        // "sweep k_mu (Fig. 4.12): observer.k x observer.mu, 20 points"
  Table points;               // the grid's keys, then each metric the claims read
  std::vector<Link> figures;  // one a metric: a line for one axis, a heat map for two
};

struct Section {
  std::string id;            // the anchor, [A-Za-z0-9._-] (the scenario file's stem)
  std::string title;         // "4.1 step tracking"
  std::string description;   // the scenario's description key
  std::string comment;       // the scenario file's comment head, as words
  std::string figures;       // the thesis figures it reproduces: "Figs. 4.1-4.4"
  std::vector<Link> panels;  // position / velocity / friction with the cases overlaid
  Table metrics;             // case x metric
  std::vector<ClaimRow> claims;
  std::vector<ClaimSweep> claim_sweeps;  // the points of the sweeps the claims read
  std::vector<Link> sweeps;              // heat maps and k / mu figures
  std::vector<Link> stability;           // Nyquist and Bode figures
  std::string stability_text;            // the margins and verdict, as printed
  std::optional<Link> video;             // an mp4
  std::string video_note;                // shown when there is no video
  std::vector<Link> files;               // the data behind the figures (CSV, Markdown)
};

struct Page {
  std::string title;
  std::string subtitle;  // what made it: the command, the version
  std::vector<Section> sections;
};

// &, <, >, " and ' as entities; control characters other than tab and newline as U+FFFD.
std::string html_escape(std::string_view text);

// A path below the page's folder: not empty, no scheme or "//", not absolute, no ".."
// segment, no backslash.
bool is_relative_link(std::string_view link);

// The link as an href: every byte outside [A-Za-z0-9._~/-] percent-encoded.
std::string link_href(std::string_view link);

// The page. Throws std::invalid_argument naming a link that is not relative or an id
// outside [A-Za-z0-9._-].
std::string page_html(const Page& page);

// Every src="..." and href="..." value in html, entities and percent-encoding undone, in
// order of appearance (for checking the links of a written page).
std::vector<std::string> page_links(const std::string& html);

}  // namespace sliderlab::report
