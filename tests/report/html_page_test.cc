// The report page builder: escaping, relative links only, the summary's counts.
#include "report/html_page.h"

#include <gtest/gtest.h>

#include <algorithm>
#include <stdexcept>

namespace sliderlab::report {
namespace {

ClaimRow claim(const std::string& name, bool expected, bool observed,
               std::optional<double> margin = {}) {
  return {name, "section 4.1", "words", "a.iae < b.iae", expected, observed, margin};
}

Section section(const std::string& id) {
  Section s;
  s.id = id;
  s.title = "title of " + id;
  s.panels = {{id + "/compare/comparison.png", "panels"}};
  s.metrics = {{"case", "iae"}, {{"compensated", "1.5"}}};
  return s;
}

// the text between <tag ...> and </tag> of every element with that id attribute
std::string element_with_id(const std::string& html, const std::string& id) {
  const size_t at = html.find("id=\"" + id + "\"");
  return at == std::string::npos ? "" : html.substr(at, html.find("</section>", at) - at);
}

TEST(HtmlEscape, EntitiesForMarkupAndQuotes) {
  EXPECT_EQ(html_escape("<a href=\"x\">Tom's & Jerry</a>"),
            "&lt;a href=&quot;x&quot;&gt;Tom&#39;s &amp; Jerry&lt;/a&gt;");
  EXPECT_EQ(html_escape("tab\tline\nend"), "tab\tline\nend");
  EXPECT_EQ(html_escape(std::string("a\x01"
                                    "b\x7f",
                                    4)),
            "a\xEF\xBF\xBD"
            "b\xEF\xBF\xBD");
  EXPECT_EQ(html_escape("μ = 1.2 ±10 %"), "μ = 1.2 ±10 %");  // UTF-8 passes through
}

TEST(HtmlPage, EveryTextIsEscaped) {
  const std::string hostile = "<script>alert('x')</script>&\"";
  Page page{hostile, hostile, {section("a")}};
  Section& s = page.sections.front();
  s.title = s.description = s.comment = s.figures = hostile;
  s.metrics = {{hostile, hostile}, {{hostile, hostile}}};
  s.claims = {{hostile, hostile, hostile, hostile, true, false, {}}};
  s.sweeps = {{"a/sweep.png", hostile}};
  s.stability_text = hostile;
  s.video = Link{"a/video.mp4", hostile};
  s.files = {{"a/x.csv", hostile}};
  const std::string html = page_html(page);
  // the page's one script is its own; the data's never appears raw
  EXPECT_EQ(html.find("<script>alert"), std::string::npos);
  EXPECT_EQ(html.find("alert('x')"), std::string::npos);
  EXPECT_EQ(html.find("</script>&"), std::string::npos);
  const std::string escaped = html_escape(hostile);
  size_t count = 0;
  for (size_t at = html.find(escaped); at != std::string::npos; at = html.find(escaped, at + 1))
    ++count;
  // title twice (title, h1), subtitle, then in the summary, section and tables
  EXPECT_GE(count, 14u);
  // one <script> element: the page's own
  EXPECT_EQ(html.find("<script>"), html.rfind("<script>"));
}

TEST(RelativeLink, OnlyPathsBelowThePage) {
  for (const char* ok : {"a.png", "4_1_step/compare/comparison.png", "a b/c#d.png", "x/./y.png"})
    EXPECT_TRUE(is_relative_link(ok)) << ok;
  for (const char* bad : {"", "/etc/passwd", "../x.png", "a/../../x.png", "a/..", "http://x/y.png",
                          "https://cdn.example/f.woff", "file:///tmp/x.png", "//host/x.png",
                          "data:image/png;base64,AAAA", "a\\b.png", "a//b.png"})
    EXPECT_FALSE(is_relative_link(bad)) << bad;
}

TEST(HtmlPage, RefusesALinkThatLeavesThePageFolder) {
  for (const char* bad : {"/tmp/x.png", "../x.png", "https://example.org/x.png"}) {
    Page page{"t", "s", {section("a")}};
    page.sections.front().stability = {{bad, "c"}};
    EXPECT_THROW(page_html(page), std::invalid_argument) << bad;
  }
  Page video{"t", "s", {section("a")}};
  video.sections.front().video = Link{"/abs/video.mp4", "v"};
  EXPECT_THROW(page_html(video), std::invalid_argument);
  Page id{"t", "s", {section("a\" onload=\"x")}};
  EXPECT_THROW(page_html(id), std::invalid_argument);
}

TEST(HtmlPage, LinksAreRelativeAndReadBackExactly) {
  Page page{"t", "s", {section("one"), section("two")}};
  page.sections[1].files = {{"two/odd name & #1%.csv", "odd"}};
  page.sections[1].video = Link{"two/render/video.mp4", "v"};
  const std::string html = page_html(page);
  const std::vector<std::string> links = page_links(html);
  const std::vector<std::string> expected = {"#one",
                                             "#two",
                                             "one/compare/comparison.png",
                                             "one/compare/comparison.png",
                                             "#summary",
                                             "two/compare/comparison.png",
                                             "two/compare/comparison.png",
                                             "two/render/video.mp4",
                                             "two/render/video.mp4",
                                             "two/odd name & #1%.csv",
                                             "#summary"};
  EXPECT_EQ(links, expected);
  // percent-encoded in the page: the '#' is not a fragment, the '%' not an escape
  EXPECT_NE(html.find("two/odd%20name%20%26%20%231%25.csv"), std::string::npos);
  // nothing fetched from elsewhere: no scheme, no protocol-relative URL, no import
  for (const std::string& link : links)
    EXPECT_TRUE(link.front() == '#' || is_relative_link(link)) << link;
  for (const char* fetch : {"http:", "https:", "@import", "url("})
    EXPECT_EQ(html.find(fetch), std::string::npos) << fetch;
  for (size_t at = html.find("//"); at != std::string::npos; at = html.find("//", at + 1))
    EXPECT_FALSE(at + 2 < html.size() && html[at + 2] >= 'a' && html[at + 2] <= 'z')
        << html.substr(at, 20);
  // every fragment names a section on the page
  for (const std::string& link : links)
    if (link.front() == '#') {
      EXPECT_NE(html.find("id=\"" + link.substr(1) + "\""), std::string::npos) << link;
    }
}

TEST(ClaimsSummary, CountsEachVerdict) {
  // held: observed holds; as expected: observed == expected
  const std::vector<ClaimRow> claims = {claim("a", true, true), claim("b", true, false),
                                        claim("c", false, false), claim("d", false, true),
                                        claim("e", true, true)};
  const ClaimsSummary s = summarise(claims);
  EXPECT_EQ(s.claims, 5u);
  EXPECT_EQ(s.as_expected, 3u);       // a, c, e
  EXPECT_EQ(s.held, 3u);              // a, d, e
  EXPECT_EQ(s.expected_to_hold, 3u);  // a, b, e
  ClaimsSummary total = summarise({claim("f", false, false)});
  total += s;
  EXPECT_EQ(total.claims, 6u);
  EXPECT_EQ(total.as_expected, 4u);
  EXPECT_EQ(total.held, 3u);
  EXPECT_EQ(total.expected_to_hold, 3u);
}

TEST(HtmlPage, SummaryRowsShowTheCounts) {
  Page page{"t", "s", {section("one"), section("two")}};
  page.sections[0].claims = {claim("a", true, true, 0.25), claim("b", true, false, -0.5),
                             claim("c", false, false)};
  const std::string html = page_html(page);
  const std::string summary = element_with_id(html, "summary");
  // one: 2 of 3 as expected (a, c), 1 held of 2 expected to hold; two has none
  EXPECT_NE(summary.find("<td>2 / 3</td><td>1 / 2</td>"), std::string::npos) << summary;
  EXPECT_NE(summary.find("no claims encoded"), std::string::npos);
  EXPECT_NE(summary.find("<tr class=\"unexpected\"><td><a href=\"#one\">"), std::string::npos);
  EXPECT_NE(summary.find("<tr class=\"unchecked\"><td><a href=\"#two\">"), std::string::npos);
  page.sections[0].claims.erase(page.sections[0].claims.begin() + 1);  // b: not as expected
  EXPECT_NE(page_html(page).find("<tr class=\"as-expected\"><td><a href=\"#one\">"),
            std::string::npos);
  // the total: the claims of every section
  EXPECT_NE(summary.find("all 2 experiments</td><td></td><td>2 / 3</td><td>1 / 2</td>"),
            std::string::npos);
  const std::string one = element_with_id(html, "one");
  EXPECT_NE(one.find("<td>+0.25</td>"), std::string::npos);
  EXPECT_NE(one.find("<td>-0.5</td>"), std::string::npos);
  EXPECT_NE(element_with_id(html, "two").find("no claims encoded"), std::string::npos);
}

}  // namespace
}  // namespace sliderlab::report
