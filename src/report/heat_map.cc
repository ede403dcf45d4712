#include "railfreq/report/heat_map.h"

#include <algorithm>
#include <array>
#include <cmath>
#include <cstddef>
#include <functional>
#include <map>
#include <stdexcept>

#include <fmt/format.h>

#include "report/internal/plot_axes.h"
#include "report/internal/svg_text.h"

#include "railfreq/report/axis_scale.h"
#include "railfreq/report/svg_plot.h"

namespace railfreq::report {
namespace {

using internal::AxisMark;
using internal::Frame;
using internal::kTickFont;
using internal::Px;
using internal::TextWidth;

// --- Layout (px) beyond the shared one of plot_axes.h ---------------------------------
constexpr double kTick = 5.0;
constexpr double kBarGap = 18.0;
constexpr double kBarWidth = 18.0;
constexpr double kBarLabelGap = 16.0;
constexpr double kLegendSample = 28.0;

// Viridis (matplotlib) at fractions 0, 0.1, …, 1.
constexpr std::array<std::array<int, 3>, 11> kViridis = {{{0x44, 0x01, 0x54},
                                                          {0x48, 0x24, 0x75},
                                                          {0x41, 0x44, 0x87},
                                                          {0x35, 0x5f, 0x8d},
                                                          {0x2a, 0x78, 0x8e},
                                                          {0x21, 0x91, 0x8c},
                                                          {0x22, 0xa8, 0x84},
                                                          {0x44, 0xbf, 0x70},
                                                          {0x7a, 0xd1, 0x51},
                                                          {0xbd, 0xdf, 0x26},
                                                          {0xfd, 0xe7, 0x25}}};

/// One axis of cells: centres and edges in axis coordinates (log10 on a log axis).
struct CellAxis {
  std::vector<double> centres;   ///< X(x_i)
  std::vector<double> edges;     ///< n + 1, increasing
  double Fraction(double axis_value) const {
    return (axis_value - edges.front()) / (edges.back() - edges.front());
  }
};

CellAxis MakeAxis(const std::vector<double>& v, bool log, const char* name) {
  if (v.empty()) throw std::invalid_argument(fmt::format("RenderHeatMap: no {} values", name));
  CellAxis a;
  for (std::size_t i = 0; i < v.size(); ++i) {
    if (!std::isfinite(v[i]) || (log && !(v[i] > 0.0))) {
      throw std::invalid_argument(fmt::format("RenderHeatMap: {}[{}] = {} cannot be shown on a {} axis",
                                              name, i, v[i], log ? "log" : "linear"));
    }
    if (i > 0 && !(v[i] > v[i - 1])) {
      throw std::invalid_argument(
          fmt::format("RenderHeatMap: {} values must increase strictly ({}[{}] = {} after {})",
                      name, name, i, v[i], v[i - 1]));
    }
    a.centres.push_back(log ? std::log10(v[i]) : v[i]);
  }
  const std::vector<double>& c = a.centres;
  const std::size_t n = c.size();
  if (n == 1) {
    const double half = log ? 0.5 : std::max(std::abs(c[0]) / 10.0, 0.5);
    a.edges = {c[0] - half, c[0] + half};
    return a;
  }
  a.edges.push_back(c[0] - (c[1] - c[0]) / 2.0);
  for (std::size_t i = 0; i + 1 < n; ++i) a.edges.push_back((c[i] + c[i + 1]) / 2.0);
  a.edges.push_back(c[n - 1] + (c[n - 1] - c[n - 2]) / 2.0);
  if (!std::isfinite(a.edges.front()) || !std::isfinite(a.edges.back())) {
    throw std::invalid_argument(fmt::format("RenderHeatMap: {} range overflows", name));
  }
  return a;
}

/// "{:.4g}" with a compact exponent: 1e+06 → "1e6", 2.5e-05 → "2.5e-5".
std::string TickLabel(double v) {
  std::string s = fmt::format("{:.4g}", v);
  const std::size_t e = s.find('e');
  if (e == std::string::npos) return s;
  std::string exponent = s.substr(e + 1);
  const bool negative = exponent[0] == '-';
  exponent.erase(0, exponent.find_first_not_of("+-0"));
  return s.substr(0, e) + "e" + (negative ? "-" : "") + (exponent.empty() ? "0" : exponent);
}

/// Every k-th centre is labelled, k the least stride at which labels of `size` px fit
/// into k cells of the smallest width.
std::size_t LabelStride(const CellAxis& a, double length_px, double label_size_px) {
  double smallest = length_px;
  for (std::size_t i = 0; i + 1 < a.edges.size(); ++i) {
    smallest = std::min(smallest, length_px * (a.edges[i + 1] - a.edges[i]) /
                                      (a.edges.back() - a.edges.front()));
  }
  if (!(smallest > 0.0)) return a.centres.size();
  return std::max<std::size_t>(1, static_cast<std::size_t>(std::ceil(label_size_px / smallest)));
}

/// The colour scale's ends: the value range, or the least and greatest finite value (a
/// constant field widened to v ± max(|v|/10, 1); none: [0, 1]).
std::pair<double, double> ValueRange(const HeatMapSpec& spec) {
  double lo = 0.0, hi = 1.0;
  if (spec.value_range) {
    lo = spec.value_range->first;
    hi = spec.value_range->second;
    if (!(std::isfinite(lo) && std::isfinite(hi) && lo < hi)) {
      throw std::invalid_argument(
          fmt::format("RenderHeatMap: value range [{}, {}] is invalid", lo, hi));
    }
    return {lo, hi};
  }
  bool any = false;
  for (double v : spec.values) {
    if (!std::isfinite(v)) continue;
    lo = any ? std::min(lo, v) : v;
    hi = any ? std::max(hi, v) : v;
    any = true;
  }
  if (!any) return {0.0, 1.0};
  if (lo == hi) {
    const double d = std::max(std::abs(lo) / 10.0, 1.0);
    lo -= d;
    hi += d;
  }
  return {lo, hi};
}

/// Everything RenderHeatMap checks besides the axes.
void Validate(const HeatMapSpec& spec) {
  const std::size_t nx = spec.x.size(), ny = spec.y.size();
  if (spec.values.size() != nx * ny) {
    throw std::invalid_argument(
        fmt::format("RenderHeatMap: {} values for a {} x {} grid", spec.values.size(), nx, ny));
  }
  internal::ValidatePlotBox("RenderHeatMap", spec.plot_width_px, spec.plot_height_px, spec.id);
  if (spec.contour_level && !std::isfinite(*spec.contour_level)) {
    throw std::invalid_argument("RenderHeatMap: contour level is not finite");
  }
}

/// The marks of one axis: a tick at every cell centre, every `stride`-th one labelled.
std::vector<AxisMark> CentreMarks(const CellAxis& a, const std::vector<double>& values,
                                  std::size_t stride, const std::function<double(double)>& to_px) {
  std::vector<AxisMark> marks;
  for (std::size_t i = 0; i < a.centres.size(); ++i) {
    marks.push_back(
        {to_px(a.centres[i]), kTick, true, i % stride == 0 ? TickLabel(values[i]) : ""});
  }
  return marks;
}

using PixelMap = std::function<double(double)>;

/// <defs>: the NaN hatch pattern, the colour-map gradient, the frame's clip path.
void AppendDefs(std::string& out, const std::string& id, const Frame& frame) {
  out += "<defs>\n";
  out += fmt::format(
      "<pattern id=\"{}-nan\" patternUnits=\"userSpaceOnUse\" width=\"6\" height=\"6\" "
      "patternTransform=\"rotate(45)\"><rect x=\"0\" y=\"0\" width=\"6\" height=\"6\" "
      "fill=\"{}\"/><line x1=\"0\" y1=\"0\" x2=\"0\" y2=\"6\" stroke=\"#737373\" "
      "stroke-width=\"1.5\"/></pattern>\n",
      id, kHeatMapNanColour);
  out += fmt::format("<linearGradient id=\"{}-cmap\" x1=\"0\" y1=\"1\" x2=\"0\" y2=\"0\">", id);
  for (std::size_t k = 0; k < kViridis.size(); ++k) {
    const double f = static_cast<double>(k) / static_cast<double>(kViridis.size() - 1);
    out += fmt::format("<stop offset=\"{}\" stop-color=\"{}\"/>", Px(f), HeatMapColour(f));
  }
  out += "</linearGradient>\n";
  out += internal::FrameClipPath(id, frame) + "\n";
  out += "</defs>\n";
}

/// <g class="cells">: one rect per sample, NaN cells hatched.
void AppendCells(std::string& out, const HeatMapSpec& spec, const CellAxis& xa, const CellAxis& ya,
                 const PixelMap& px_x, const PixelMap& px_y,
                 const std::pair<double, double>& range) {
  const std::size_t nx = spec.x.size(), ny = spec.y.size();
  out += "<g class=\"cells\" shape-rendering=\"crispEdges\" stroke=\"none\">\n";
  for (std::size_t i = 0; i < nx; ++i) {
    const double x0 = px_x(xa.edges[i]), x1 = px_x(xa.edges[i + 1]);
    for (std::size_t j = 0; j < ny; ++j) {
      const double y0 = px_y(ya.edges[j + 1]), y1 = px_y(ya.edges[j]);
      const double v = spec.values[i * ny + j];
      const bool finite = std::isfinite(v);
      out += fmt::format(
          "<rect class=\"{}\" data-ix=\"{}\" data-iy=\"{}\" data-value=\"{}\" x=\"{}\" y=\"{}\" "
          "width=\"{}\" height=\"{}\" fill=\"{}\"/>\n",
          finite ? "cell" : "cell cell-nan", i, j, finite ? fmt::format("{}", v) : "nan", Px(x0),
          Px(y0), Px(x1 - x0), Px(y1 - y0),
          finite ? HeatMapColour((v - range.first) / (range.second - range.first))
                 : fmt::format("url(#{}-nan)", spec.id));
    }
  }
  out += "</g>\n";
}

/// <g class="contour">: a white halo under each piece, then the black lines.
void AppendContour(std::string& out, const std::string& id,
                   const std::vector<std::vector<std::pair<double, double>>>& contour,
                   const PixelMap& px_x, const PixelMap& px_y) {
  if (contour.empty()) return;
  std::vector<std::string> points;
  for (const auto& line : contour) {
    std::string p;
    for (std::size_t k = 0; k < line.size(); ++k) {
      if (k > 0) p += ' ';
      p += Px(px_x(line[k].first)) + "," + Px(px_y(line[k].second));
    }
    points.push_back(std::move(p));
  }
  out += fmt::format(
      "<g class=\"contour\" clip-path=\"url(#{}-clip)\" fill=\"none\" "
      "stroke-linejoin=\"round\" stroke-linecap=\"round\">\n",
      id);
  for (const std::string& p : points) {
    out += fmt::format(
        "<polyline class=\"contour-halo\" stroke=\"#ffffff\" "
        "stroke-width=\"4\" points=\"{}\"/>\n",
        p);
  }
  for (const std::string& p : points) {
    out += fmt::format(
        "<polyline class=\"contour-line\" stroke=\"#000000\" "
        "stroke-width=\"2\" points=\"{}\"/>\n",
        p);
  }
  out += "</g>\n";
}

/// <g class="colour-bar">: the gradient at bar_x beside the frame, its ticks and label.
void AppendColourBar(std::string& out, const HeatMapSpec& spec, const Frame& frame, double bar_x,
                     double bar_label_x, const AxisScale& bar_scale) {
  out += "<g class=\"colour-bar\">\n";
  out += fmt::format(
      "<rect class=\"colour-bar-fill\" x=\"{}\" y=\"{}\" width=\"{}\" height=\"{}\" "
      "fill=\"url(#{}-cmap)\" stroke=\"#000000\" stroke-width=\"1\"/>\n",
      Px(bar_x), Px(frame.y), Px(kBarWidth), Px(frame.h), spec.id);
  for (const AxisTick& t : bar_scale.Ticks()) {
    if (!t.major) continue;
    const double ty = frame.y + (1.0 - bar_scale.Fraction(t.value)) * frame.h;
    out += fmt::format(
        "<line x1=\"{0}\" y1=\"{2}\" x2=\"{1}\" y2=\"{2}\" stroke=\"#000000\" "
        "stroke-width=\"1\"/>\n",
        Px(bar_x + kBarWidth), Px(bar_x + kBarWidth + kTick), Px(ty));
    if (!t.label.empty()) {
      internal::AppendText(out, bar_x + kBarWidth + kTick + 3.0, ty + kTickFont * 0.35, kTickFont,
                           "start", t.label);
    }
  }
  if (!spec.value_label.empty()) {
    internal::AppendRotatedLabel(out, "colour-bar-label", bar_label_x, frame.y + frame.h / 2.0,
                                 spec.value_label);
  }
  out += "</g>\n";
}

/// The legend: the NaN swatch, then the contour (if any).
std::vector<internal::LegendEntry> Legend(const HeatMapSpec& spec, bool contour_crossed) {
  const std::string id = spec.id;
  std::vector<internal::LegendEntry> legend;
  legend.push_back(
      {[id](double x0, double row_y) {
         return fmt::format(
             "<rect x=\"{}\" y=\"{}\" width=\"{}\" height=\"12\" fill=\"url(#{}-nan)\" "
             "stroke=\"#808080\" stroke-width=\"0.5\"/>",
             Px(x0), Px(row_y - 6.0), Px(kLegendSample), id);
       },
       spec.nan_label});
  if (spec.contour_level) {
    std::string label = spec.contour_label.empty() ? "v = " + fmt::format("{}", *spec.contour_level)
                                                   : spec.contour_label;
    if (!contour_crossed) label += " (not crossed)";
    legend.push_back({[](double x0, double row_y) {
                        return fmt::format(
                            "<line x1=\"{0}\" y1=\"{2}\" x2=\"{1}\" y2=\"{2}\" stroke=\"#000000\" "
                            "stroke-width=\"2\"/>",
                            Px(x0), Px(x0 + kLegendSample), Px(row_y));
                      },
                      label});
  }
  return legend;
}

}  // namespace

std::string HeatMapColour(double fraction) {
  if (std::isnan(fraction)) return kHeatMapNanColour;
  fraction = std::clamp(fraction, 0.0, 1.0);
  const double scaled = fraction * static_cast<double>(kViridis.size() - 1);
  const std::size_t k = std::min<std::size_t>(static_cast<std::size_t>(scaled), kViridis.size() - 2);
  const double t = scaled - static_cast<double>(k);
  std::array<int, 3> rgb{};
  for (int c = 0; c < 3; ++c) {
    const double v = kViridis[k][c] + t * (kViridis[k + 1][c] - kViridis[k][c]);
    rgb[c] = static_cast<int>(std::lround(v));
  }
  return fmt::format("#{:02x}{:02x}{:02x}", rgb[0], rgb[1], rgb[2]);
}

std::vector<std::vector<std::pair<double, double>>> ContourLines(const std::vector<double>& x,
                                                                 const std::vector<double>& y,
                                                                 const std::vector<double>& values,
                                                                 double level) {
  const std::size_t nx = x.size(), ny = y.size();
  if (values.size() != nx * ny) {
    throw std::invalid_argument(fmt::format("ContourLines: {} values for a {} x {} grid",
                                            values.size(), nx, ny));
  }
  if (!std::isfinite(level)) throw std::invalid_argument("ContourLines: level is not finite");
  std::vector<std::vector<std::pair<double, double>>> lines;
  if (nx < 2 || ny < 2) return lines;

  const auto v = [&](std::size_t i, std::size_t j) { return values[i * ny + j]; };
  const auto inside = [&](std::size_t i, std::size_t j) { return v(i, j) >= level; };
  // Edge keys: 2·(i·ny + j) for the edge (i, j)–(i+1, j), +1 for (i, j)–(i, j+1).
  const auto h_key = [&](std::size_t i, std::size_t j) { return 2 * (i * ny + j); };
  const auto v_key = [&](std::size_t i, std::size_t j) { return 2 * (i * ny + j) + 1; };
  const auto crossing = [&](std::size_t key) {
    const std::size_t node = key / 2;
    const std::size_t i = node / ny, j = node % ny;
    const std::size_t i2 = (key % 2 == 0) ? i + 1 : i;
    const std::size_t j2 = (key % 2 == 0) ? j : j + 1;
    const double va = v(i, j), vb = v(i2, j2);
    const double t = (level - va) / (vb - va);
    return std::make_pair(x[i] + t * (x[i2] - x[i]), y[j] + t * (y[j2] - y[j]));
  };

  std::vector<std::array<std::size_t, 2>> segments;
  for (std::size_t i = 0; i + 1 < nx; ++i) {
    for (std::size_t j = 0; j + 1 < ny; ++j) {
      // Corners c0 (i,j), c1 (i+1,j), c2 (i+1,j+1), c3 (i,j+1); edges e0 c0–c1 (bottom),
      // e1 c1–c2 (right), e2 c3–c2 (top), e3 c0–c3 (left).
      const double corner[4] = {v(i, j), v(i + 1, j), v(i + 1, j + 1), v(i, j + 1)};
      if (std::any_of(corner, corner + 4, [](double c) { return std::isnan(c); })) continue;
      const bool in[4] = {inside(i, j), inside(i + 1, j), inside(i + 1, j + 1), inside(i, j + 1)};
      const std::size_t edge[4] = {h_key(i, j), v_key(i + 1, j), h_key(i, j + 1), v_key(i, j)};
      const bool cut[4] = {in[0] != in[1], in[1] != in[2], in[3] != in[2], in[0] != in[3]};
      const int cuts = cut[0] + cut[1] + cut[2] + cut[3];
      if (cuts == 2) {
        std::array<std::size_t, 2> s{};
        int k = 0;
        for (int e = 0; e < 4; ++e) {
          if (cut[e]) s[k++] = edge[e];
        }
        segments.push_back(s);
      } else if (cuts == 4) {
        // Saddle: cut off the corners on the side the centre is not on.
        const bool centre_in = (corner[0] + corner[1] + corner[2] + corner[3]) / 4.0 >= level;
        // Corner k lies between edges (k+3)%4 and k.
        for (int k = 0; k < 4; ++k) {
          if (in[k] != centre_in) segments.push_back({edge[(k + 3) % 4], edge[k]});
        }
      }
    }
  }

  // Join segments sharing an edge key into polylines: open chains first (from their ends,
  // in segment order), then closed loops.
  std::map<std::size_t, std::vector<std::size_t>> at;
  for (std::size_t s = 0; s < segments.size(); ++s) {
    at[segments[s][0]].push_back(s);
    at[segments[s][1]].push_back(s);
  }
  std::vector<bool> used(segments.size(), false);
  const auto walk = [&](std::size_t s, std::size_t start_key) {
    std::vector<std::pair<double, double>> line{crossing(start_key)};
    std::size_t key = start_key;
    while (true) {
      used[s] = true;
      key = segments[s][0] == key ? segments[s][1] : segments[s][0];
      line.push_back(crossing(key));
      std::size_t next = segments.size();
      for (std::size_t t : at[key]) {
        if (!used[t]) next = t;
      }
      if (next == segments.size()) break;
      s = next;
    }
    lines.push_back(std::move(line));
  };
  for (std::size_t s = 0; s < segments.size(); ++s) {
    if (used[s]) continue;
    for (std::size_t end = 0; end < 2; ++end) {
      if (!used[s] && at[segments[s][end]].size() == 1) walk(s, segments[s][end]);
    }
  }
  for (std::size_t s = 0; s < segments.size(); ++s) {
    if (!used[s]) walk(s, segments[s][0]);
  }
  return lines;
}

std::string RenderHeatMap(const HeatMapSpec& spec) {
  const CellAxis xa = MakeAxis(spec.x, spec.log_x, "x");
  const CellAxis ya = MakeAxis(spec.y, spec.log_y, "y");
  Validate(spec);
  const std::pair<double, double> range = ValueRange(spec);
  const AxisScale bar_scale(range.first, range.second, false);

  // --- Layout: frame, colour bar, then the legend-and-notes column ---------------------
  double max_y_label = 0.0;
  for (double v : spec.y) max_y_label = std::max(max_y_label, TextWidth(TickLabel(v), kTickFont));
  double max_x_label = 0.0;
  for (double v : spec.x) max_x_label = std::max(max_x_label, TextWidth(TickLabel(v), kTickFont));
  const Frame frame = internal::PlaceFrame(max_y_label, !spec.subtitle.empty(), spec.plot_width_px,
                                           spec.plot_height_px);
  const double bar_x = frame.Right() + kBarGap;
  double max_bar_label = 0.0;
  for (const AxisTick& t : bar_scale.Ticks()) {
    max_bar_label = std::max(max_bar_label, TextWidth(t.label, kTickFont));
  }
  const double bar_label_x = bar_x + kBarWidth + kTick + 4.0 + max_bar_label + kBarLabelGap;
  const double column_x = bar_label_x + internal::kColumnGap;
  const std::vector<std::vector<std::pair<double, double>>> contour =
      spec.contour_level
          ? ContourLines(xa.centres, ya.centres, spec.values, *spec.contour_level)
          : std::vector<std::vector<std::pair<double, double>>>{};
  const std::vector<internal::LegendEntry> legend = Legend(spec, !contour.empty());
  std::vector<std::string> labels;
  for (const internal::LegendEntry& e : legend) labels.push_back(e.label);
  const double column_width = internal::ColumnWidth(labels, kLegendSample, spec.notes);
  const double notes_top = frame.y + internal::LegendHeight(legend.size()) + internal::kNotesGap;
  const double notes_bottom =
      notes_top + static_cast<double>(spec.notes.size()) * internal::kNotesRow;
  const double width = std::max(column_x + column_width + internal::kOuterPad,
                                internal::TitlesWidth(spec.title, spec.subtitle));
  const double height =
      std::max(frame.Bottom() + internal::kBottom, notes_bottom + internal::kOuterPad);
  const PixelMap px_x = [&](double axis_x) { return frame.x + xa.Fraction(axis_x) * frame.w; };
  const PixelMap px_y = [&](double axis_y) {
    return frame.y + (1.0 - ya.Fraction(axis_y)) * frame.h;
  };

  // --- Document -----------------------------------------------------------------------
  std::string out;
  internal::AppendSvgOpening(out, width, height, spec.title, spec.subtitle);
  AppendDefs(out, spec.id, frame);
  internal::AppendBackground(out, width, height);
  internal::AppendPlotTitles(out, frame, width, spec.title, spec.subtitle);
  AppendCells(out, spec, xa, ya, px_x, px_y, range);
  internal::AppendPlotFrame(out, frame);
  internal::AppendTicks(
      out, frame, CentreMarks(xa, spec.x, LabelStride(xa, frame.w, max_x_label + 6.0), px_x),
      CentreMarks(ya, spec.y, LabelStride(ya, frame.h, kTickFont + 3.0), px_y), kTick);
  internal::AppendAxisLabels(
      out, frame, spec.x_label.empty() ? "" : spec.x_label + (spec.log_x ? " (log scale)" : ""),
      spec.y_label.empty() ? "" : spec.y_label + (spec.log_y ? " (log scale)" : ""));
  AppendContour(out, spec.id, contour, px_x, px_y);
  AppendColourBar(out, spec, frame, bar_x, bar_label_x, bar_scale);
  internal::AppendLegend(out, column_x, frame.y, column_width, kLegendSample, legend);
  internal::AppendNotes(out, column_x, notes_top, spec.notes);
  out += "</svg>\n";
  return out;
}

}  // namespace railfreq::report
