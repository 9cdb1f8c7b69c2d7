#include "report/html_page.h"

#include <algorithm>
#include <cctype>
#include <cstdio>
#include <iterator>
#include <stdexcept>
#include <utility>

namespace sliderlab::report {

ClaimsSummary summarise(const std::vector<ClaimRow>& claims) {
  ClaimsSummary s;
  for (const ClaimRow& c : claims) {
    ++s.claims;
    s.as_expected += c.as_expected() ? 1 : 0;
    s.held += c.observed_holds ? 1 : 0;
    s.expected_to_hold += c.expected_holds ? 1 : 0;
  }
  return s;
}

ClaimsSummary& operator+=(ClaimsSummary& total, const ClaimsSummary& more) {
  total.claims += more.claims;
  total.as_expected += more.as_expected;
  total.held += more.held;
  total.expected_to_hold += more.expected_to_hold;
  return total;
}

namespace {

// the characters markup gives a meaning, as entities (both quotes: any attribute is safe)
constexpr std::pair<char, std::string_view> kEntities[] = {
    {'&', "&amp;"}, {'<', "&lt;"}, {'>', "&gt;"}, {'"', "&quot;"}, {'\'', "&#39;"}};

}  // namespace

std::string html_escape(std::string_view text) {
  std::string out;
  out.reserve(text.size());
  for (const char c : text) {
    const unsigned char byte = static_cast<unsigned char>(c);
    const auto entity = std::find_if(std::begin(kEntities), std::end(kEntities),
                                     [c](const auto& e) { return e.first == c; });
    if (entity != std::end(kEntities))
      out += entity->second;
    else if ((byte < 0x20 && c != '\t' && c != '\n') || byte == 0x7f)
      out += "\xEF\xBF\xBD";  // a control character has no place in the text
    else
      out += c;
  }
  return out;
}

bool is_relative_link(std::string_view link) {
  if (link.empty() || link.front() == '/' || link.find('\\') != std::string_view::npos)
    return false;
  const size_t colon = link.find(':');
  if (colon != std::string_view::npos && link.find('/') > colon) return false;  // a scheme
  size_t start = 0;
  while (start <= link.size()) {
    const size_t end = std::min(link.find('/', start), link.size());
    const std::string_view segment = link.substr(start, end - start);
    if (segment == ".." || (segment.empty() && end < link.size())) return false;
    start = end + 1;
  }
  return true;
}

namespace {

bool is_plain_link_char(char c) {
  return (c >= 'a' && c <= 'z') || (c >= 'A' && c <= 'Z') || (c >= '0' && c <= '9') || c == '.' ||
         c == '_' || c == '~' || c == '/' || c == '-';
}

}  // namespace

std::string link_href(std::string_view link) {
  std::string out;
  for (const char c : link) {
    if (is_plain_link_char(c)) {
      out += c;
    } else {
      char hex[4];
      std::snprintf(hex, sizeof hex, "%%%02X", static_cast<unsigned char>(c));
      out += hex;
    }
  }
  return out;
}

namespace {

// the link as an attribute value, refused unless relative
std::string href(const std::string& link) {
  if (!is_relative_link(link))
    throw std::invalid_argument("report page: link '" + link + "' is not a relative path");
  return html_escape(link_href(link));
}

void check_id(const std::string& id) {
  bool ok = !id.empty();
  for (const char c : id) ok = ok && is_plain_link_char(c) && c != '/' && c != '~';
  if (!ok) throw std::invalid_argument("report page: section id '" + id + "' is not plain");
}

std::string element(const std::string& tag, const std::string& text,
                    const std::string& attributes = "") {
  return "<" + tag + (attributes.empty() ? "" : " " + attributes) + ">" + html_escape(text) + "</" +
         tag + ">";
}

std::string table_html(const Table& table, const std::string& css_class) {
  std::string html = "<table class=\"" + css_class + "\"><thead><tr>";
  for (const std::string& column : table.columns) html += element("th", column);
  html += "</tr></thead><tbody>\n";
  for (const std::vector<std::string>& row : table.rows) {
    html += "<tr>";
    for (const std::string& cell : row) html += element("td", cell);
    html += "</tr>\n";
  }
  return html + "</tbody></table>\n";
}

std::string verdict(bool holds) {
  return holds ? "holds" : "does not hold";
}

std::string margin_text(const std::optional<double>& margin) {
  if (!margin) return "-";
  char buffer[32];
  std::snprintf(buffer, sizeof buffer, "%+.3g", *margin);
  return buffer;
}

std::string claims_html(const std::vector<ClaimRow>& claims) {
  if (claims.empty()) return "<p class=\"none\">no claims encoded</p>\n";
  std::string html =
      "<table class=\"claims\"><thead><tr><th>claim</th><th>thesis</th><th>expression</th>"
      "<th>expected</th><th>observed</th><th>margin</th></tr></thead><tbody>\n";
  for (const ClaimRow& c : claims) {
    const std::string words = c.text.empty() ? c.claim : c.claim + ": " + c.text;
    html += "<tr class=\"" + std::string(c.as_expected() ? "as-expected" : "unexpected") + "\">" +
            element("td", words) + element("td", c.reference) +
            element("td", c.expression, "class=\"expr\"") +
            element("td", verdict(c.expected_holds)) + element("td", verdict(c.observed_holds)) +
            element("td", margin_text(c.margin)) + "</tr>\n";
  }
  return html + "</tbody></table>\n";
}

std::string figures_html(const std::vector<Link>& links) {
  std::string html;
  for (const Link& link : links)
    html += "<figure><a href=\"" + href(link.path) + "\"><img src=\"" + href(link.path) +
            "\" alt=\"" + html_escape(link.caption) + "\" loading=\"eager\"></a>" +
            element("figcaption", link.caption) + "</figure>\n";
  return html;
}

std::string files_html(const std::vector<Link>& links) {
  if (links.empty()) return "";
  std::string html = "<p class=\"files\">data:";
  for (const Link& link : links)
    html += " <a href=\"" + href(link.path) + "\">" + html_escape(link.caption) + "</a>";
  return html + "</p>\n";
}

// "as expected / claims" and "held / expected to hold", or no claims
std::string count_cells(const ClaimsSummary& s) {
  if (s.claims == 0) return "<td>no claims encoded</td><td>no claims encoded</td>";
  return element("td", std::to_string(s.as_expected) + " / " + std::to_string(s.claims)) +
         element("td", std::to_string(s.held) + " / " + std::to_string(s.expected_to_hold));
}

std::string summary_html(const Page& page) {
  std::string html =
      "<table class=\"summary\"><thead><tr><th>experiment</th><th>thesis figures</th>"
      "<th>claims as expected</th><th>claims held / expected to hold</th></tr></thead>"
      "<tbody>\n";
  ClaimsSummary total;
  for (const Section& section : page.sections) {
    const ClaimsSummary s = summarise(section.claims);
    total += s;
    // green only where claims were checked and every verdict was the expected one
    const char* verdict_class = s.claims == 0               ? "unchecked"
                                : s.as_expected == s.claims ? "as-expected"
                                                            : "unexpected";
    html += "<tr class=\"" + std::string(verdict_class) + "\"><td><a href=\"#" + section.id +
            "\">" + html_escape(section.title) + "</a></td>" + element("td", section.figures) +
            count_cells(s) + "</tr>\n";
  }
  return html + "</tbody><tfoot><tr><td>all " + std::to_string(page.sections.size()) +
         " experiments</td><td></td>" + count_cells(total) + "</tr></tfoot></table>\n";
}

std::string video_html(const Section& section) {
  if (!section.video) return section.video_note.empty() ? "" : element("p", section.video_note);
  const std::string src = href(section.video->path);
  return "<figure><video controls preload=\"metadata\" width=\"640\" src=\"" + src + "\"></video>" +
         element("figcaption", section.video->caption) +
         "<p class=\"files\">if the video does not play here: <a href=\"" + src + "\">" +
         html_escape(section.video->path) + "</a> (H.264 mp4)</p></figure>\n";
}

std::string section_html(const Section& s) {
  check_id(s.id);
  std::string html = "<section id=\"" + s.id + "\">\n" + element("h2", s.title) + "\n";
  if (!s.figures.empty()) html += element("p", "thesis: " + s.figures, "class=\"figs\"") + "\n";
  if (!s.description.empty()) html += element("p", s.description, "class=\"desc\"") + "\n";
  if (!s.comment.empty()) html += element("p", s.comment, "class=\"comment\"") + "\n";
  html += element("h3", "cases overlaid") + "\n" + figures_html(s.panels);
  html += element("h3", "metrics") + "\n" + table_html(s.metrics, "metrics");
  html += element("h3", "claims") + "\n" + claims_html(s.claims);
  for (const ClaimSweep& sweep : s.claim_sweeps)
    html += element("h4", "points the claims read: " + sweep.caption) + "\n" +
            figures_html(sweep.figures) + table_html(sweep.points, "metrics");
  if (!s.sweeps.empty()) html += element("h3", "sweeps") + "\n" + figures_html(s.sweeps);
  if (!s.stability.empty() || !s.stability_text.empty())
    html += element("h3", "stability of the linear loops") + "\n" +
            element("pre", s.stability_text) + "\n" + figures_html(s.stability);
  if (s.video || !s.video_note.empty()) html += element("h3", "video") + "\n" + video_html(s);
  html += files_html(s.files);
  return html + "<p class=\"top\"><a href=\"#summary\">back to the summary</a></p>\n</section>\n";
}

// marks what did not load and counts it, for a reader and for a headless browser
constexpr const char* kLoadScript = R"(<script>
(function () {
  var status = document.getElementById('load-status');
  function mark(el, state) { el.setAttribute('data-load', state); update(); }
  function count(selector, state) {
    return document.querySelectorAll(selector + '[data-load="' + state + '"]').length;
  }
  function update() {
    var n = {img: document.images.length, video: document.querySelectorAll('video').length};
    status.setAttribute('data-images', n.img);
    status.setAttribute('data-images-ok', count('img', 'ok'));
    status.setAttribute('data-images-missing', count('img', 'missing'));
    status.setAttribute('data-videos', n.video);
    status.setAttribute('data-videos-ok', count('video', 'ok'));
    status.setAttribute('data-videos-failed', count('video', 'failed'));
    var missing = count('img', 'missing') + count('video', 'failed');
    status.textContent = missing ? missing + ' figure(s) or video(s) did not load' :
        count('img', 'ok') + ' figures and ' + count('video', 'ok') + ' of ' + n.video +
        ' videos loaded';
    status.className = missing ? 'unexpected' : 'as-expected';
  }
  window.addEventListener('load', function () {
    Array.prototype.forEach.call(document.images, function (img) {
      mark(img, img.complete && img.naturalWidth > 0 ? 'ok' : 'missing');
    });
    Array.prototype.forEach.call(document.querySelectorAll('video'), function (v) {
      function decoded() {  // metadata with a picture size: the codec is understood
        v.setAttribute('data-size', v.videoWidth + 'x' + v.videoHeight);
        mark(v, v.videoWidth > 0 ? 'ok' : 'failed');
      }
      if (v.readyState >= 1) { decoded(); return; }
      if (v.error) { v.setAttribute('data-error', v.error.code); mark(v, 'failed'); return; }
      v.addEventListener('loadedmetadata', decoded);
      v.addEventListener('error', function () {
        v.setAttribute('data-error', v.error ? v.error.code : 0); mark(v, 'failed');
      });
    });
    update();
  });
})();
</script>
)";

constexpr const char* kStyle = R"(<style>
body { font-family: sans-serif; margin: 1.5em auto; max-width: 1250px; color: #222; }
h1 { font-size: 1.6em; } h2 { border-top: 2px solid #888; padding-top: 0.6em; }
table { border-collapse: collapse; margin: 0.5em 0; font-size: 0.9em; }
th, td { border: 1px solid #bbb; padding: 0.2em 0.5em; text-align: left; }
th { background: #eee; } td.expr { font-family: monospace; }
tr.as-expected td:first-child, p.as-expected { border-left: 6px solid #2a2; }
tr.unexpected td:first-child, p.unexpected { border-left: 6px solid #c22; }
tr.unchecked td:first-child { border-left: 6px solid #bbb; }
p.as-expected, p.unexpected { padding-left: 0.5em; }
figure { margin: 0.5em 0; } figcaption { font-size: 0.9em; color: #555; }
img { max-width: 100%; height: auto; border: 1px solid #ddd; }
img[data-load="missing"], video[data-load="failed"] { outline: 4px solid #c22; }
pre { background: #f6f6f6; padding: 0.5em; font-size: 0.8em; overflow-x: auto; }
p.none { color: #777; font-style: italic; } p.comment { color: #444; }
p.files, p.top { font-size: 0.85em; }
</style>
)";

}  // namespace

std::string page_html(const Page& page) {
  std::string html = "<!DOCTYPE html>\n<html lang=\"en\">\n<head>\n<meta charset=\"utf-8\">\n" +
                     element("title", page.title) + "\n" + kStyle + "</head>\n<body>\n" +
                     element("h1", page.title) + "\n" + element("p", page.subtitle) + "\n";
  html += "<p id=\"load-status\">figures not checked (scripts off)</p>\n";
  html += "<section id=\"summary\">\n" + element("h2", "summary") + "\n" + summary_html(page) +
          "</section>\n";
  for (const Section& section : page.sections) html += section_html(section);
  return html + kLoadScript + "</body>\n</html>\n";
}

namespace {

std::string unescaped(std::string_view text) {
  std::string out;
  for (size_t i = 0; i < text.size(); ++i) {
    const auto entity =
        std::find_if(std::begin(kEntities), std::end(kEntities),
                     [&](const auto& e) { return text.substr(i).starts_with(e.second); });
    if (entity == std::end(kEntities)) {
      out += text[i];
    } else {
      out += entity->first;
      i += entity->second.size() - 1;
    }
  }
  return out;
}

std::string percent_decoded(const std::string& text) {
  std::string out;
  for (size_t i = 0; i < text.size(); ++i) {
    if (text[i] == '%' && i + 2 < text.size() &&
        std::isxdigit(static_cast<unsigned char>(text[i + 1])) &&
        std::isxdigit(static_cast<unsigned char>(text[i + 2]))) {
      out += static_cast<char>(std::stoi(text.substr(i + 1, 2), nullptr, 16));
      i += 2;
    } else {
      out += text[i];
    }
  }
  return out;
}

}  // namespace

std::vector<std::string> page_links(const std::string& html) {
  std::vector<std::string> links;
  size_t at = 0;
  while (true) {
    const size_t src = html.find(" src=\"", at);
    const size_t href_at = html.find(" href=\"", at);
    const size_t next = std::min(src, href_at);
    if (next == std::string::npos) break;
    const size_t start = html.find('"', next) + 1;
    const size_t end = html.find('"', start);
    if (end == std::string::npos) break;
    links.push_back(percent_decoded(unescaped(std::string_view(html).substr(start, end - start))));
    at = end + 1;
  }
  return links;
}

}  // namespace sliderlab::report
