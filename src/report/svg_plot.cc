#include "railfreq/report/svg_plot.h"

#include <algorithm>
#include <cmath>
#include <cstddef>
#include <functional>
#include <optional>
#include <stdexcept>
#include <utility>
#include <vector>

#include <fmt/format.h>

#include "report/internal/plot_axes.h"
#include "report/internal/svg_text.h"

#include "railfreq/report/axis_scale.h"

namespace railfreq::report {
namespace {

using internal::AxisMark;
using internal::Frame;
using internal::kPalette;
using internal::Px;

constexpr double kLegendSample = 32.0;
// Dash patterns keep the curves apart in greyscale.
constexpr const char* kDashes[] = {"", "8 4", "2 3", "10 3 2 3", "4 4", "12 3 2 3 2 3"};
constexpr std::size_t kNumDashes = sizeof(kDashes) / sizeof(kDashes[0]);

AxisScale MakeScale(const std::optional<std::pair<double, double>>& range,
                    const std::vector<double>& data, bool log, const char* axis) {
  if (!range) return AxisScale::FromData(data, log);
  try {
    return AxisScale(range->first, range->second, log);
  } catch (const std::invalid_argument& e) {
    throw std::invalid_argument(fmt::format("RenderSvg: {} range: {}", axis, e.what()));
  }
}

std::string StrokeAttributes(std::size_t index) {
  std::string attrs =
      fmt::format("stroke=\"{}\" stroke-width=\"1.6\"", kPalette[index % internal::kPaletteSize]);
  const char* dash = kDashes[index % kNumDashes];
  if (*dash != '\0') attrs += fmt::format(" stroke-dasharray=\"{}\"", dash);
  return attrs;
}

void AppendUtf8(std::string& out, char32_t cp) {
  if (cp < 0x80) {
    out += static_cast<char>(cp);
  } else if (cp < 0x800) {
    out += static_cast<char>(0xC0 | (cp >> 6));
    out += static_cast<char>(0x80 | (cp & 0x3F));
  } else if (cp < 0x10000) {
    out += static_cast<char>(0xE0 | (cp >> 12));
    out += static_cast<char>(0x80 | ((cp >> 6) & 0x3F));
    out += static_cast<char>(0x80 | (cp & 0x3F));
  } else {
    out += static_cast<char>(0xF0 | (cp >> 18));
    out += static_cast<char>(0x80 | ((cp >> 12) & 0x3F));
    out += static_cast<char>(0x80 | ((cp >> 6) & 0x3F));
    out += static_cast<char>(0x80 | (cp & 0x3F));
  }
}

constexpr char32_t kReplacement = 0xFFFD;

/// Decodes one UTF-8 sequence at text[i]; returns its length, or 0 if invalid
/// (overlong forms, surrogates and values above U+10FFFF are invalid).
std::size_t DecodeUtf8(std::string_view text, std::size_t i, char32_t* cp) {
  const auto byte = [&](std::size_t k) { return static_cast<unsigned char>(text[k]); };
  const unsigned char b0 = byte(i);
  std::size_t len = 0;
  char32_t value = 0;
  unsigned char lo2 = 0x80, hi2 = 0xBF;  // allowed range of the second byte
  if (b0 < 0x80) {
    *cp = b0;
    return 1;
  } else if (b0 >= 0xC2 && b0 <= 0xDF) {
    len = 2;
    value = b0 & 0x1F;
  } else if (b0 >= 0xE0 && b0 <= 0xEF) {
    len = 3;
    value = b0 & 0x0F;
    if (b0 == 0xE0) lo2 = 0xA0;
    if (b0 == 0xED) hi2 = 0x9F;
  } else if (b0 >= 0xF0 && b0 <= 0xF4) {
    len = 4;
    value = b0 & 0x07;
    if (b0 == 0xF0) lo2 = 0x90;
    if (b0 == 0xF4) hi2 = 0x8F;
  } else {
    return 0;
  }
  if (i + len > text.size()) return 0;
  for (std::size_t k = 1; k < len; ++k) {
    const unsigned char b = byte(i + k);
    const unsigned char lo = k == 1 ? lo2 : 0x80;
    const unsigned char hi = k == 1 ? hi2 : 0xBF;
    if (b < lo || b > hi) return 0;
    value = (value << 6) | (b & 0x3F);
  }
  *cp = value;
  return len;
}

/// The scales of both axes: from the explicit ranges, or from the points that can be shown
/// on both axes.
std::pair<AxisScale, AxisScale> Scales(const PlotSpec& spec) {
  for (std::size_t i = 0; i < spec.curves.size(); ++i) {
    const PlotCurve& c = spec.curves[i];
    if (c.x.size() != c.y.size()) {
      throw std::invalid_argument(
          fmt::format("RenderSvg: curve {} (\"{}\") has {} x values but {} y values", i, c.label,
                      c.x.size(), c.y.size()));
    }
  }
  internal::ValidatePlotBox("RenderSvg", spec.plot_width_px, spec.plot_height_px, spec.id);
  std::vector<double> all_x, all_y;
  for (const PlotCurve& c : spec.curves) {
    for (std::size_t j = 0; j < c.x.size(); ++j) {
      const bool x_ok = std::isfinite(c.x[j]) && (!spec.log_x || c.x[j] > 0.0);
      const bool y_ok = std::isfinite(c.y[j]) && (!spec.log_y || c.y[j] > 0.0);
      if (x_ok && y_ok) {
        all_x.push_back(c.x[j]);
        all_y.push_back(c.y[j]);
      }
    }
  }
  return {MakeScale(spec.x_range, all_x, spec.log_x, "x"),
          MakeScale(spec.y_range, all_y, spec.log_y, "y")};
}

/// <g class="curve"> of curve i: one polyline per unbroken run of shown points, a circle for
/// an isolated point.
void AppendCurve(std::string& out, std::size_t i, const PlotCurve& c, const AxisScale& xs,
                 const AxisScale& ys, const std::function<double(double)>& map_x,
                 const std::function<double(double)>& map_y) {
  out += fmt::format("<g class=\"curve\" data-index=\"{}\" {}>\n", i, StrokeAttributes(i));
  std::vector<std::string> run;
  const auto flush = [&]() {
    if (run.size() == 1) {
      const std::size_t comma = run[0].find(',');
      out += fmt::format(
          "<circle class=\"curve-point\" cx=\"{}\" cy=\"{}\" r=\"2\" fill=\"{}\" "
          "stroke=\"none\"/>\n",
          run[0].substr(0, comma), run[0].substr(comma + 1), kPalette[i % internal::kPaletteSize]);
    } else if (run.size() > 1) {
      out += "<polyline class=\"curve-segment\" points=\"";
      for (std::size_t k = 0; k < run.size(); ++k) {
        if (k > 0) out += ' ';
        out += run[k];
      }
      out += "\"/>\n";
    }
    run.clear();
  };
  for (std::size_t j = 0; j < c.x.size(); ++j) {
    if (xs.Representable(c.x[j]) && ys.Representable(c.y[j])) {
      run.push_back(Px(map_x(c.x[j])) + "," + Px(map_y(c.y[j])));
    } else {
      flush();
    }
  }
  flush();
  out += "</g>\n";
}

}  // namespace

std::string XmlEscape(std::string_view text) {
  std::string out;
  out.reserve(text.size() + text.size() / 8);
  for (std::size_t i = 0; i < text.size();) {
    char32_t cp = 0;
    const std::size_t len = DecodeUtf8(text, i, &cp);
    if (len == 0) {
      AppendUtf8(out, kReplacement);
      ++i;
      continue;
    }
    i += len;
    switch (cp) {
      case '&': out += "&amp;"; break;
      case '<': out += "&lt;"; break;
      case '>': out += "&gt;"; break;
      case '"': out += "&quot;"; break;
      case '\'': out += "&apos;"; break;
      default:
        if ((cp < 0x20 && cp != '\t' && cp != '\n' && cp != '\r') || cp == 0xFFFE ||
            cp == 0xFFFF) {
          AppendUtf8(out, kReplacement);
        } else {
          AppendUtf8(out, cp);
        }
    }
  }
  return out;
}

std::string RenderSvg(const PlotSpec& spec) {
  const std::pair<AxisScale, AxisScale> scales = Scales(spec);
  const AxisScale& xs = scales.first;
  const AxisScale& ys = scales.second;
  const std::vector<AxisTick> y_ticks = ys.Ticks();

  // --- Layout: the frame, then the legend-and-notes column right of it -----------------
  const Frame frame = internal::PlaceFrameForTicks(y_ticks, !spec.subtitle.empty(),
                                                   spec.plot_width_px, spec.plot_height_px);
  const bool has_column = !spec.curves.empty() || !spec.notes.empty();
  std::vector<std::string> labels;
  for (const PlotCurve& c : spec.curves) labels.push_back(c.label);
  const double column_width =
      has_column ? internal::ColumnWidth(labels, kLegendSample, spec.notes) : 0.0;
  const double column_x = frame.Right() + internal::kColumnGap;
  double width = has_column ? column_x + column_width + internal::kOuterPad
                            : frame.Right() + internal::kColumnGap;
  width = std::max(width, internal::TitlesWidth(spec.title, spec.subtitle));
  const double legend_height =
      spec.curves.empty() ? 0.0 : internal::LegendHeight(spec.curves.size());
  const double notes_top =
      frame.y + legend_height + (spec.curves.empty() ? 0.0 : internal::kNotesGap);
  const double notes_bottom =
      notes_top + static_cast<double>(spec.notes.size()) * internal::kNotesRow;
  const double height =
      std::max(frame.Bottom() + internal::kBottom, notes_bottom + internal::kOuterPad);
  const internal::FrameAxes axes = internal::MapFrame(frame, xs, ys, y_ticks);
  const std::function<double(double)>& map_x = axes.map_x;
  const std::function<double(double)>& map_y = axes.map_y;

  // --- Document -------------------------------------------------------------------------
  std::string out;
  internal::AppendFramedPlotStart(out, spec.id, frame, width, height, spec.title, spec.subtitle);
  internal::AppendPlotTitles(out, frame, width, spec.title, spec.subtitle);
  internal::AppendGrid(out, frame, axes.x_marks, axes.y_marks, true);
  internal::AppendPlotFrame(out, frame);
  internal::AppendTicks(out, frame, axes.x_marks, axes.y_marks, internal::kMajorTick);
  internal::AppendAxisLabels(out, frame, spec.x_label, spec.y_label);
  out += fmt::format("<g class=\"curves\" clip-path=\"url(#{}-clip)\" fill=\"none\" "
                     "stroke-linejoin=\"round\">\n",
                     spec.id);
  for (std::size_t i = 0; i < spec.curves.size(); ++i) {
    AppendCurve(out, i, spec.curves[i], xs, ys, map_x, map_y);
  }
  out += "</g>\n";
  if (!spec.curves.empty()) {
    std::vector<internal::LegendEntry> legend;
    for (std::size_t i = 0; i < spec.curves.size(); ++i) {
      legend.push_back({[i](double x0, double row_y) {
                          return fmt::format(
                              "<line x1=\"{0}\" y1=\"{2}\" x2=\"{1}\" y2=\"{2}\" {3}/>", Px(x0),
                              Px(x0 + kLegendSample), Px(row_y), StrokeAttributes(i));
                        },
                        spec.curves[i].label});
    }
    internal::AppendLegend(out, column_x, frame.y, column_width, kLegendSample, legend);
  }
  internal::AppendNotes(out, column_x, notes_top, spec.notes);
  out += "</svg>\n";
  return out;
}

}  // namespace railfreq::report
