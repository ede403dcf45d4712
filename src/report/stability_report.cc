#include "railfreq/report/stability_report.h"

#include <algorithm>
#include <array>
#include <cstddef>
#include <set>
#include <stdexcept>
#include <string_view>

#include <fmt/format.h>

#include "railfreq/core/atomic_output.h"

namespace railfreq::report {
namespace {

// --- HTML helpers ------------------------------------------------------------------

/// True if the cell reads as a number: a digit, sign or point first, at least one digit,
/// and only digits, signs, points, commas, blanks, e/E, i/j, %, ±, −, × otherwise.
bool IsNumericCell(std::string_view cell) {
  if (cell.empty()) return false;
  bool digit = false;
  for (std::size_t i = 0; i < cell.size();) {
    const unsigned char c = static_cast<unsigned char>(cell[i]);
    if (c >= '0' && c <= '9') {
      digit = true;
      ++i;
      continue;
    }
    if (std::string_view(".,+- eEij%").find(static_cast<char>(c)) != std::string_view::npos) {
      ++i;
      continue;
    }
    // Multi-byte: − (U+2212), ± (U+00B1), × (U+00D7), thin/narrow spaces (U+2009, U+202F).
    bool matched = false;
    for (std::string_view symbol : {"\u2212", "\u00b1", "\u00d7", "\u2009", "\u202f"}) {
      if (cell.substr(i, symbol.size()) == symbol) {
        i += symbol.size();
        matched = true;
        break;
      }
    }
    if (!matched) return false;
  }
  const unsigned char first = static_cast<unsigned char>(cell[0]);
  const bool good_start = (first >= '0' && first <= '9') || first == '+' || first == '-' ||
                          first == '.' || cell.substr(0, 3) == "\u2212" ||
                          cell.substr(0, 2) == "\u00b1";
  return digit && good_start;
}

/// A cell standing for "no value" ("—", "–", "-", "n/a"): ignored when deciding whether
/// a column holds numbers, and aligned with the numbers of such a column.
bool IsPlaceholderCell(std::string_view cell) {
  return cell.empty() || cell == "\u2014" || cell == "\u2013" || cell == "-" || cell == "n/a";
}

void AppendTable(std::string& out, const ReportTable& table, const char* what) {
  const std::size_t columns = table.header.size();
  for (std::size_t r = 0; r < table.rows.size(); ++r) {
    if (columns > 0 && table.rows[r].size() > columns) {
      throw std::invalid_argument(fmt::format(
          "stability report: {} table \"{}\": row {} has {} cells for {} columns", what,
          table.caption, r + 1, table.rows[r].size(), columns));
    }
  }
  if (table.rows.empty()) {
    if (table.caption.empty() && table.header.empty()) return;
    out += fmt::format("<p class=\"empty\">{}: none.</p>\n",
                       XmlEscape(table.caption.empty() ? std::string(what) : table.caption));
    return;
  }
  std::size_t width = columns;
  for (const auto& row : table.rows) width = std::max(width, row.size());
  // A column is numeric when every non-empty cell in it is.
  std::vector<bool> numeric_column(width, true);
  std::vector<bool> any(width, false);
  for (const auto& row : table.rows) {
    for (std::size_t c = 0; c < row.size(); ++c) {
      if (IsPlaceholderCell(row[c])) continue;
      any[c] = true;
      if (!IsNumericCell(row[c])) numeric_column[c] = false;
    }
  }
  out += "<div class=\"table-wrap\"><table class=\"data\">\n";
  if (!table.caption.empty()) out += fmt::format("<caption>{}</caption>\n", XmlEscape(table.caption));
  if (columns > 0) {
    out += "<thead><tr>";
    for (std::size_t c = 0; c < columns; ++c) {
      const bool num = any[c] && numeric_column[c];
      out += fmt::format("<th scope=\"col\"{}>{}</th>", num ? " class=\"num\"" : "",
                         XmlEscape(table.header[c]));
    }
    out += "</tr></thead>\n";
  }
  out += "<tbody>\n";
  for (const auto& row : table.rows) {
    out += "<tr>";
    for (std::size_t c = 0; c < width; ++c) {
      const std::string cell = c < row.size() ? row[c] : std::string();
      const bool num = IsNumericCell(cell) ||
                       (any[c] && numeric_column[c] && IsPlaceholderCell(cell));
      out += fmt::format("<td{}>{}</td>", num ? " class=\"num\"" : "", XmlEscape(cell));
    }
    out += "</tr>\n";
  }
  out += "</tbody>\n</table></div>\n";
}

/// Finds the value of attribute `name` in a start tag, or empty.
std::string AttributeValue(std::string_view tag, std::string_view name) {
  const std::string key = " " + std::string(name) + "=\"";
  const std::size_t p = tag.find(key);
  if (p == std::string_view::npos) return "";
  const std::size_t start = p + key.size();
  const std::size_t end = tag.find('"', start);
  if (end == std::string_view::npos) return "";
  return std::string(tag.substr(start, end - start));
}

/// An SVG document ready to inline in HTML: the XML declaration removed and a viewBox
/// added from width and height when the root element has none.
std::string InlineSvg(const std::string& svg) {
  std::size_t begin = svg.find("<svg");
  if (begin == std::string::npos) throw std::invalid_argument("stability report: not an SVG document");
  std::string out = svg.substr(begin);
  const std::size_t tag_end = out.find('>');
  if (tag_end == std::string::npos) throw std::invalid_argument("stability report: malformed SVG");
  const std::string_view tag(out.data(), tag_end);
  if (tag.find(" viewBox=\"") == std::string_view::npos) {
    const std::string w = AttributeValue(tag, "width"), h = AttributeValue(tag, "height");
    if (!w.empty() && !h.empty()) {
      out.insert(4, fmt::format(" viewBox=\"0 0 {} {}\"", XmlEscape(w), XmlEscape(h)));
    }
  }
  while (!out.empty() && (out.back() == '\n' || out.back() == ' ')) out.pop_back();
  return out;
}

/// <figure id>: the SVG inlined, then its caption.
void AppendFigure(std::string& out, const std::string& id, const std::string& svg,
                  const std::string& caption) {
  out += fmt::format("<figure id=\"{}\">\n", id);
  out += InlineSvg(svg);
  out += fmt::format("\n<figcaption>{}</figcaption>\n</figure>\n", XmlEscape(caption));
}

constexpr const char* kStyle = R"css(
:root { color-scheme: light; }
html { -webkit-text-size-adjust: 100%; }
body { margin: 0; background: #ffffff; color: #1b1b1b;
  font-family: system-ui, -apple-system, "Segoe UI", Roboto, "Helvetica Neue", Arial, "Liberation Sans", "DejaVu Sans", sans-serif;
  font-size: 16px; line-height: 1.5; }
main { max-width: 60rem; margin: 0 auto; padding: 2rem 1.25rem 3rem; }
h1 { font-size: 1.75rem; line-height: 1.25; margin: 0 0 0.3rem; }
h2 { font-size: 1.3rem; margin: 2.2rem 0 0.8rem; padding-bottom: 0.25rem; border-bottom: 2px solid #d9d9d9; }
p { margin: 0.5rem 0 0.9rem; }
code { font-family: "DejaVu Sans Mono", Menlo, Consolas, monospace; font-size: 0.92em; background: #f3f3f3; padding: 0 0.2em; border-radius: 3px; }
.generated { color: #555555; font-size: 0.92rem; margin-top: 0; }
nav.contents { font-size: 0.92rem; margin: 1rem 0 0; padding: 0.5rem 0; border-top: 1px solid #e3e3e3; border-bottom: 1px solid #e3e3e3; }
nav.contents ol { list-style: none; margin: 0; padding: 0; display: flex; flex-wrap: wrap; gap: 0.3rem 1.4rem; }
nav.contents a { color: #0b5cab; text-decoration: none; }
nav.contents a:hover { text-decoration: underline; }
.table-wrap { overflow-x: auto; margin: 0.8rem 0 1.4rem; }
table { border-collapse: collapse; font-size: 0.9rem; }
table.data { min-width: 50%; }
caption { caption-side: top; text-align: left; font-weight: 600; padding: 0 0 0.35rem; }
th, td { border: 1px solid #c9c9c9; padding: 0.28rem 0.6rem; text-align: left; vertical-align: top; }
thead th { background: #eef1f4; font-weight: 600; }
tbody tr:nth-child(even) td { background: #fafafa; }
th.num, td.num { text-align: right; font-variant-numeric: tabular-nums; white-space: nowrap; }
table.summary th { background: #eef1f4; font-weight: 600; white-space: nowrap; }
table.summary td { min-width: 16rem; }
.empty { color: #555555; font-style: italic; }
figure { margin: 1.2rem 0 1.8rem; }
figure svg { display: block; max-width: 100%; height: auto; border: 1px solid #e3e3e3; }
figcaption { font-size: 0.9rem; color: #333333; margin-top: 0.4rem; }
.critical { font-size: 1.08rem; font-weight: 600; padding: 0.6rem 0.9rem; border-left: 4px solid #D55E00; background: #fff3ea; }
.no-critical { font-size: 1.05rem; padding: 0.6rem 0.9rem; border-left: 4px solid #009E73; background: #eefaf5; }
@media print {
  body { font-size: 10pt; }
  main { max-width: none; padding: 0; }
  nav.contents { display: none; }
  h2 { break-after: avoid; page-break-after: avoid; }
  figure, tr, caption { break-inside: avoid; page-break-inside: avoid; }
  .table-wrap { overflow: visible; }
  .critical, .no-critical, thead th, tbody tr:nth-child(even) td { background: none; }
  figure svg { border: none; }
  @page { margin: 15mm; }
}
)css";

struct SectionInfo {
  const char* id;
  const char* heading;
};
constexpr std::array<SectionInfo, 7> kSections = {{
    {"summary", "Summary"},
    {"model", "Model"},
    {"contact", "Wheel\u2013rail contact"},
    {"eigenvalues", "Eigenvalues"},
    {"plots", "Figures"},
    {"critical-speed", "Critical speed"},
    {"notes", "Notes"},
}};

void OpenSection(std::string& out, std::size_t index) {
  out += fmt::format("<section id=\"{}\">\n<h2>{}</h2>\n", kSections[index].id,
                     kSections[index].heading);
}

void CloseSection(std::string& out) { out += "</section>\n"; }

}  // namespace

std::string RenderStabilityReportHtml(const StabilityReport& report) {
  // Ids must be unique in the page (each plot's clip path is "<id>-clip").
  std::set<std::string> ids;
  for (const PlotSpec& p : report.plots) {
    if (!ids.insert(p.id).second) {
      throw std::invalid_argument(
          fmt::format("stability report: two plots have the id \"{}\"", p.id));
    }
  }
  if (report.nonlinear_plot && !report.nonlinear_comparison.rows.empty() &&
      !ids.insert(report.nonlinear_plot->id).second) {
    throw std::invalid_argument(fmt::format(
        "stability report: the nonlinear figure's id \"{}\" is also a plot id", report.nonlinear_plot->id));
  }
  if (!report.onset_shape.empty() && ids.count(report.plan_view_id) > 0) {
    throw std::invalid_argument(fmt::format(
        "stability report: plan view id \"{}\" is also a plot id", report.plan_view_id));
  }

  std::string out;
  const std::string title = report.title.empty() ? std::string("Linear stability report")
                                                 : report.title;
  out += "<!DOCTYPE html>\n";
  out += "<html xmlns=\"http://www.w3.org/1999/xhtml\" lang=\"en\" xml:lang=\"en\">\n<head>\n";
  out += "<meta charset=\"utf-8\"/>\n";
  out += "<meta name=\"viewport\" content=\"width=device-width, initial-scale=1\"/>\n";
  out += fmt::format("<title>{} \u2013 linear stability</title>\n", XmlEscape(title));
  out += "<style>";
  out += kStyle;
  out += "</style>\n</head>\n<body>\n<main>\n";
  out += fmt::format("<h1>{}</h1>\n", XmlEscape(title));
  {
    std::string line;
    if (!report.generated_by.empty()) line += "Generated by " + XmlEscape(report.generated_by);
    if (!report.deck_file.empty()) {
      line += line.empty() ? "Deck " : " from deck ";
      line += "<code>" + XmlEscape(report.deck_file) + "</code>";
    }
    if (!line.empty()) out += "<p class=\"generated\">" + line + ".</p>\n";
  }
  out += "<nav class=\"contents\"><ol>";
  for (const SectionInfo& s : kSections) {
    out += fmt::format("<li><a href=\"#{}\">{}</a></li>", s.id, s.heading);
  }
  out += "</ol></nav>\n";

  // Summary.
  OpenSection(out, 0);
  if (report.summary.empty()) {
    out += "<p class=\"empty\">No summary.</p>\n";
  } else {
    out += "<div class=\"table-wrap\"><table class=\"summary\"><tbody>\n";
    for (const auto& [label, value] : report.summary) {
      out += fmt::format("<tr><th scope=\"row\">{}</th><td>{}</td></tr>\n", XmlEscape(label),
                         XmlEscape(value));
    }
    out += "</tbody></table></div>\n";
  }
  CloseSection(out);

  // Model.
  OpenSection(out, 1);
  AppendTable(out, report.bodies, "Bodies");
  AppendTable(out, report.suspension, "Suspension elements");
  CloseSection(out);

  // Contact.
  OpenSection(out, 2);
  AppendTable(out, report.contact, "Contact inputs");
  CloseSection(out);

  // Eigenvalues.
  OpenSection(out, 3);
  AppendTable(out, report.eigen_table, "Eigenvalues");
  AppendTable(out, report.real_roots, "Real roots");
  CloseSection(out);

  // Figures.
  OpenSection(out, 4);
  if (report.plots.empty()) out += "<p class=\"empty\">No figures.</p>\n";
  for (std::size_t i = 0; i < report.plots.size(); ++i) {
    const PlotSpec& p = report.plots[i];
    std::string caption = fmt::format("Figure {}", i + 1);
    if (!p.title.empty()) caption += ". " + p.title;
    if (!p.subtitle.empty()) caption += " \u2014 " + p.subtitle;
    AppendFigure(out, "figure-" + p.id, RenderSvg(p), caption);
  }
  CloseSection(out);

  // Critical speed.
  OpenSection(out, 5);
  if (report.has_critical_speed) {
    out += fmt::format("<p class=\"critical\">{}</p>\n", XmlEscape(report.critical_statement));
  } else {
    out += fmt::format("<p class=\"no-critical\">{}</p>\n",
                       XmlEscape(report.critical_statement.empty()
                                     ? std::string("No critical speed in the speed range.")
                                     : report.critical_statement));
  }
  AppendTable(out, report.crossings, "Threshold crossings");
  if (!report.onset_shape.empty()) {
    AppendFigure(out, "figure-onset-shape", RenderPlanView(report.onset_shape, report.plan_view_id),
                 report.onset_caption.empty() ? std::string("Mode shape at onset, plan view.")
                                              : report.onset_caption);
  }
  if (!report.nonlinear_comparison.rows.empty()) {
    out += "<h3 id=\"nonlinear-critical-speed\">Nonlinear critical speed (time domain)</h3>\n";
    if (!report.nonlinear_statement.empty()) {
      out += fmt::format("<p>{}</p>\n", XmlEscape(report.nonlinear_statement));
    }
    AppendTable(out, report.nonlinear_comparison, "Linear against time domain");
    if (report.nonlinear_plot) {
      const PlotSpec& p = *report.nonlinear_plot;
      AppendFigure(out, "figure-" + p.id, RenderSvg(p), p.title);
    }
  }
  CloseSection(out);

  // Notes.
  OpenSection(out, 6);
  if (report.notes.empty()) out += "<p class=\"empty\">No notes.</p>\n";
  for (const std::string& n : report.notes) out += fmt::format("<p>{}</p>\n", XmlEscape(n));
  CloseSection(out);

  out += "</main>\n</body>\n</html>\n";
  return out;
}

void WriteStabilityReport(const StabilityReport& report, const std::filesystem::path& file) {
  core::WriteFileAtomically(file, RenderStabilityReportHtml(report));
}

}  // namespace railfreq::report
