#include "railfreq/report/stability_report.h"

#include <algorithm>
#include <array>
#include <atomic>
#include <cerrno>
#include <cmath>
#include <cstddef>
#include <cstdio>
#include <cstring>
#include <limits>
#include <random>
#include <set>
#include <stdexcept>
#include <string_view>
#include <system_error>

#include <fmt/format.h>

#include "report/internal/svg_text.h"

namespace railfreq::report {
namespace {

using internal::Px;
using internal::TextWidth;
using internal::ValidId;

namespace fs = std::filesystem;

// --- Plan view layout (px) ---------------------------------------------------------
constexpr double kPlanPad = 16.0;
constexpr double kPlanTop = 28.0;            // room for the "forward" arrow
constexpr double kPlanTargetWidth = 880.0;   // drawing width for the x extent
constexpr double kPlanMaxHeight = 420.0;     // drawing height cap
constexpr double kPlanMargin = 12.0;        // around the outlines
constexpr double kLabelFont = 11.0;
constexpr double kLabelRow = 15.0;
constexpr double kNoteFont = 11.0;
constexpr double kNoteRow = 15.0;
constexpr double kMaxScaleFraction = 10.0;
// The plot palette (Okabe & Ito) without black, which reads as an outline at rest.
constexpr const char* kColours[] = {"#0072B2", "#D55E00", "#009E73", "#CC79A7",
                                    "#E69F00", "#56B4E9", "#8C564B"};
constexpr std::size_t kNumColours = sizeof(kColours) / sizeof(kColours[0]);

constexpr int kTempAttempts = 100;

struct Point {
  double x, y;
};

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

std::string RandomSuffix() {
  static std::atomic<unsigned> counter{0};
  std::random_device device;
  return fmt::format("{:08x}{:04x}", device(), counter.fetch_add(1) & 0xFFFFu);
}

}  // namespace

std::string RenderPlanView(const std::vector<PlanViewBody>& bodies, const std::string& id,
                           double scale_fraction) {
  if (!ValidId(id)) throw std::invalid_argument(fmt::format("RenderPlanView: id \"{}\" is invalid", id));
  if (!(scale_fraction > 0.0 && scale_fraction <= kMaxScaleFraction)) {
    throw std::invalid_argument(
        fmt::format("RenderPlanView: scale_fraction {} is not in (0, {}]", scale_fraction,
                    kMaxScaleFraction));
  }
  for (const PlanViewBody& b : bodies) {
    if (!(std::isfinite(b.length_m) && b.length_m > 0.0 && std::isfinite(b.width_m) &&
          b.width_m > 0.0)) {
      throw std::invalid_argument(fmt::format(
          "RenderPlanView: body \"{}\": length {} m and width {} m must be > 0 and finite",
          b.name, b.length_m, b.width_m));
    }
    if (!(std::isfinite(b.x_m) && std::isfinite(b.y_m) && std::isfinite(b.lateral_m.real()) &&
          std::isfinite(b.lateral_m.imag()) && std::isfinite(b.yaw_rad.real()) &&
          std::isfinite(b.yaw_rad.imag()))) {
      throw std::invalid_argument(
          fmt::format("RenderPlanView: body \"{}\": position and shape must be finite", b.name));
    }
  }

  // --- Geometry (m, vehicle frame) --------------------------------------------------
  const auto corners_of = [](const PlanViewBody& b) {
    const double hx = b.length_m / 2.0, hy = b.width_m / 2.0;
    return std::array<Point, 4>{{{hx, hy}, {-hx, hy}, {-hx, -hy}, {hx, -hy}}};
  };
  double x_lo = 0.0, x_hi = 0.0, y_lo = 0.0, y_hi = 0.0;
  double largest = 0.0;
  bool first = true;
  for (const PlanViewBody& b : bodies) {
    for (const Point& r : corners_of(b)) {
      const double x = b.x_m + r.x, y = b.y_m + r.y;
      if (first) {
        x_lo = x_hi = x;
        y_lo = y_hi = y;
        first = false;
      }
      x_lo = std::min(x_lo, x);
      x_hi = std::max(x_hi, x);
      y_lo = std::min(y_lo, y);
      y_hi = std::max(y_hi, y);
      const double psi = b.yaw_rad.real();
      largest = std::max(largest, std::hypot(-psi * r.y, b.lateral_m.real() + psi * r.x));
    }
  }
  const double vehicle_width = y_hi - y_lo;
  const double scale = largest > 0.0 ? scale_fraction * vehicle_width / largest : 0.0;

  std::vector<std::array<Point, 4>> rest(bodies.size()), moved(bodies.size());
  std::vector<Point> moved_centre(bodies.size());
  double bx_lo = x_lo, bx_hi = x_hi, by_lo = y_lo, by_hi = y_hi;
  for (std::size_t i = 0; i < bodies.size(); ++i) {
    const PlanViewBody& b = bodies[i];
    const double angle = scale * b.yaw_rad.real();
    const double c = std::cos(angle), s = std::sin(angle);
    const Point centre{b.x_m, b.y_m + scale * b.lateral_m.real()};
    moved_centre[i] = centre;
    const auto corners = corners_of(b);
    for (std::size_t k = 0; k < 4; ++k) {
      const Point& r = corners[k];
      rest[i][k] = {b.x_m + r.x, b.y_m + r.y};
      moved[i][k] = {centre.x + c * r.x - s * r.y, centre.y + s * r.x + c * r.y};
      bx_lo = std::min(bx_lo, moved[i][k].x);
      bx_hi = std::max(bx_hi, moved[i][k].x);
      by_lo = std::min(by_lo, moved[i][k].y);
      by_hi = std::max(by_hi, moved[i][k].y);
    }
  }
  if (bodies.empty()) {
    bx_lo = -1.0, bx_hi = 1.0, by_lo = -0.5, by_hi = 0.5;
  }
  // --- Pixel mapping (equal scales, y up, a fixed margin around the outlines) -------
  double k = (kPlanTargetWidth - 2.0 * kPlanMargin) / (bx_hi - bx_lo);
  if ((by_hi - by_lo) * k > kPlanMaxHeight - 2.0 * kPlanMargin) {
    k = (kPlanMaxHeight - 2.0 * kPlanMargin) / (by_hi - by_lo);
  }
  bx_lo -= kPlanMargin / k;
  bx_hi += kPlanMargin / k;
  by_lo -= kPlanMargin / k;
  by_hi += kPlanMargin / k;
  const double draw_w = (bx_hi - bx_lo) * k, draw_h = (by_hi - by_lo) * k;
  const double left = kPlanPad, top = kPlanTop;
  const auto map = [&](const Point& p) {
    return Point{left + (p.x - bx_lo) * k, top + (by_hi - p.y) * k};
  };
  const auto points = [&](const std::array<Point, 4>& corners) {
    std::string s;
    for (std::size_t j = 0; j < corners.size(); ++j) {
      const Point p = map(corners[j]);
      if (j > 0) s += ' ';
      s += Px(p.x) + "," + Px(p.y);
    }
    return s;
  };

  // Name labels below the drawing, in rows so they do not overlap.
  struct Label {
    std::size_t body;
    double x, w;
    int row;
  };
  std::vector<Label> labels;
  for (std::size_t i = 0; i < bodies.size(); ++i) {
    if (bodies[i].name.empty()) continue;
    labels.push_back({i, map({bodies[i].x_m, 0.0}).x, TextWidth(bodies[i].name, kLabelFont), 0});
  }
  std::stable_sort(labels.begin(), labels.end(),
                   [](const Label& a, const Label& b) { return a.x < b.x; });
  std::vector<double> row_end;  // right edge of the last label in each row
  for (Label& l : labels) {
    const double lo = l.x - l.w / 2.0 - 4.0;
    std::size_t r = 0;
    while (r < row_end.size() && row_end[r] > lo) ++r;
    if (r == row_end.size()) row_end.push_back(0.0);
    row_end[r] = l.x + l.w / 2.0 + 4.0;
    l.row = static_cast<int>(r);
  }
  const double labels_top = top + draw_h + 14.0;
  const double notes_top = labels_top + static_cast<double>(row_end.size()) * kLabelRow + 10.0;

  std::vector<std::string> notes;
  notes.push_back("Plan view: forward (x) to the right, left (y) up; grey: at rest.");
  if (scale > 0.0) {
    notes.push_back(fmt::format(
        "Real part of the mode shape, magnified {:.3g}\u00d7: the largest displacement is "
        "drawn as {:.0f} % of the vehicle width ({:.3g} m).",
        scale, scale_fraction * 100.0, scale_fraction * vehicle_width));
  } else {
    notes.push_back("The shape has no lateral or yaw displacement (real part).");
  }
  double width = left + draw_w + kPlanPad;
  for (const std::string& n : notes) width = std::max(width, left + TextWidth(n, kNoteFont) + kPlanPad);
  for (const Label& l : labels) width = std::max(width, l.x + l.w / 2.0 + kPlanPad);
  const double height = notes_top + static_cast<double>(notes.size()) * kNoteRow + kPlanPad;

  // --- Document ----------------------------------------------------------------------
  std::string out;
  out += "<?xml version=\"1.0\" encoding=\"UTF-8\"?>\n";
  out += fmt::format(
      "<svg xmlns=\"http://www.w3.org/2000/svg\" version=\"1.1\" id=\"{2}\" width=\"{0}\" "
      "height=\"{1}\" viewBox=\"0 0 {0} {1}\" font-family=\"DejaVu Sans, Arial, Helvetica, "
      "sans-serif\">\n",
      Px(width), Px(height), id);
  out += "<title>Mode shape, plan view</title>\n";
  out += fmt::format(
      "<rect class=\"background\" x=\"0\" y=\"0\" width=\"{}\" height=\"{}\" fill=\"#ffffff\"/>\n",
      Px(width), Px(height));
  // Forward arrow and track centre line.
  {
    const double ax1 = left + draw_w, ax0 = ax1 - 60.0, ay = 14.0;
    out += fmt::format(
        "<g class=\"orientation\" stroke=\"#404040\" fill=\"#404040\">"
        "<line x1=\"{0}\" y1=\"{2}\" x2=\"{1}\" y2=\"{2}\" stroke-width=\"1.2\"/>"
        "<polygon points=\"{1},{2} {3},{4} {3},{5}\" stroke=\"none\"/>"
        "<text x=\"{6}\" y=\"{7}\" font-size=\"{8}\" text-anchor=\"end\" stroke=\"none\">forward</text>"
        "</g>\n",
        Px(ax0), Px(ax1), Px(ay), Px(ax1 - 7.0), Px(ay - 3.5), Px(ay + 3.5), Px(ax0 - 6.0),
        Px(ay + 4.0), Px(kLabelFont));
    if (0.0 >= by_lo && 0.0 <= by_hi) {
      const double y0 = map({0.0, 0.0}).y;
      out += fmt::format(
          "<line class=\"centre-line\" x1=\"{0}\" y1=\"{2}\" x2=\"{1}\" y2=\"{2}\" stroke=\"#b0b0b0\" "
          "stroke-width=\"0.8\" stroke-dasharray=\"10 4 2 4\"/>\n",
          Px(left), Px(left + draw_w), Px(y0));
    }
  }
  out += "<g class=\"rest\" fill=\"none\" stroke=\"#9e9e9e\" stroke-width=\"0.8\">\n";
  for (std::size_t i = 0; i < bodies.size(); ++i) {
    out += fmt::format("<polygon class=\"rest-outline\" data-body=\"{}\" points=\"{}\"/>\n", i,
                       points(rest[i]));
  }
  out += "</g>\n<g class=\"shape\" stroke-width=\"1.6\" stroke-linejoin=\"round\">\n";
  for (std::size_t i = 0; i < bodies.size(); ++i) {
    const char* colour = kColours[i % kNumColours];
    const Point c = map(moved_centre[i]);
    out += fmt::format(
        "<polygon class=\"displaced\" data-body=\"{}\" points=\"{}\" fill=\"{}\" "
        "fill-opacity=\"0.1\" stroke=\"{}\"/>\n"
        "<circle class=\"centre\" data-body=\"{}\" cx=\"{}\" cy=\"{}\" r=\"2\" fill=\"{}\" stroke=\"none\"/>\n",
        i, points(moved[i]), colour, colour, i, Px(c.x), Px(c.y), colour);
  }
  out += "</g>\n";
  if (!labels.empty()) {
    out += "<g class=\"labels\">\n";
    for (const Label& l : labels) {
      const double ty = labels_top + (static_cast<double>(l.row) + 0.8) * kLabelRow;
      out += fmt::format(
          "<line x1=\"{0}\" y1=\"{1}\" x2=\"{0}\" y2=\"{2}\" stroke=\"#d0d0d0\" stroke-width=\"0.8\"/>"
          "<text x=\"{0}\" y=\"{3}\" font-size=\"{4}\" text-anchor=\"middle\" fill=\"{5}\">{6}</text>\n",
          Px(l.x), Px(top + draw_h), Px(ty - kLabelFont), Px(ty), Px(kLabelFont),
          kColours[l.body % kNumColours], XmlEscape(bodies[l.body].name));
    }
    out += "</g>\n";
  }
  out += "<g class=\"notes\" fill=\"#000000\">\n";
  for (std::size_t i = 0; i < notes.size(); ++i) {
    out += fmt::format("<text x=\"{}\" y=\"{}\" font-size=\"{}\" text-anchor=\"start\">{}</text>\n",
                       Px(left), Px(notes_top + (static_cast<double>(i) + 0.8) * kNoteRow),
                       Px(kNoteFont), XmlEscape(notes[i]));
  }
  out += "</g>\n</svg>\n";
  return out;
}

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
    out += fmt::format("<figure id=\"figure-{}\">\n", p.id);
    out += InlineSvg(RenderSvg(p));
    std::string caption = fmt::format("Figure {}", i + 1);
    if (!p.title.empty()) caption += ". " + p.title;
    if (!p.subtitle.empty()) caption += " \u2014 " + p.subtitle;
    out += fmt::format("\n<figcaption>{}</figcaption>\n</figure>\n", XmlEscape(caption));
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
    out += "<figure id=\"figure-onset-shape\">\n";
    out += InlineSvg(RenderPlanView(report.onset_shape, report.plan_view_id));
    const std::string caption = report.onset_caption.empty()
                                    ? std::string("Mode shape at onset, plan view.")
                                    : report.onset_caption;
    out += fmt::format("\n<figcaption>{}</figcaption>\n</figure>\n", XmlEscape(caption));
  }
  if (!report.nonlinear_comparison.rows.empty()) {
    out += "<h3 id=\"nonlinear-critical-speed\">Nonlinear critical speed (time domain)</h3>\n";
    if (!report.nonlinear_statement.empty()) {
      out += fmt::format("<p>{}</p>\n", XmlEscape(report.nonlinear_statement));
    }
    AppendTable(out, report.nonlinear_comparison, "Linear against time domain");
    if (report.nonlinear_plot) {
      const PlotSpec& p = *report.nonlinear_plot;
      out += fmt::format("<figure id=\"figure-{}\">\n", p.id);
      out += InlineSvg(RenderSvg(p));
      out += fmt::format("\n<figcaption>{}</figcaption>\n</figure>\n", XmlEscape(p.title));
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
  const std::string html = RenderStabilityReportHtml(report);

  const fs::path target = fs::absolute(file).lexically_normal();
  if (target.filename().empty()) {
    throw std::runtime_error(
        fmt::format("WriteStabilityReport: {} is not a file name", file.string()));
  }
  const fs::path dir = target.parent_path();
  {
    std::error_code ec;
    if (!fs::is_directory(dir, ec)) {
      throw std::runtime_error(fmt::format("WriteStabilityReport: directory {} does not exist",
                                           dir.string()));
    }
    if (fs::is_directory(target, ec)) {
      throw std::runtime_error(
          fmt::format("WriteStabilityReport: {} is a directory", target.string()));
    }
  }

  // Exclusive creation of the temporary file ("x": fails if it exists).
  fs::path temp;
  std::FILE* f = nullptr;
  for (int attempt = 0; attempt < kTempAttempts && f == nullptr; ++attempt) {
    temp = dir / ("." + target.filename().string() + ".tmp-" + RandomSuffix());
    f = std::fopen(temp.c_str(), "wbx");
    if (f == nullptr && errno != EEXIST) {
      throw std::runtime_error(
          fmt::format("cannot create {}: {}", temp.string(), std::strerror(errno)));
    }
  }
  if (f == nullptr) {
    throw std::runtime_error(fmt::format("cannot create a temporary file in {}", dir.string()));
  }
  const auto fail = [&](const std::string& what, int err) {
    std::error_code ec;
    fs::remove(temp, ec);
    throw std::runtime_error(fmt::format("{} {}: {}", what, temp.string(), std::strerror(err)));
  };
  const bool written = std::fwrite(html.data(), 1, html.size(), f) == html.size();
  const int write_errno = errno;
  const bool flushed = std::fflush(f) == 0;
  const int flush_errno = errno;
  const bool closed = std::fclose(f) == 0;
  const int close_errno = errno;
  if (!written) fail("cannot write", write_errno);
  if (!flushed) fail("cannot write", flush_errno);
  if (!closed) fail("cannot close", close_errno);

  std::error_code ec;
  fs::rename(temp, target, ec);
  if (ec) {
    std::error_code ignore;
    fs::remove(temp, ignore);
    throw std::runtime_error(fmt::format("cannot rename {} to {}: {}", temp.string(),
                                         target.string(), ec.message()));
  }
}

}  // namespace railfreq::report
