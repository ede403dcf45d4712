#include "report/internal/plot_axes.h"

#include <algorithm>
#include <stdexcept>

#include <fmt/format.h>

#include "report/internal/svg_text.h"

#include "railfreq/report/svg_plot.h"

namespace railfreq::report::internal {

const char* ColourWithoutBlack(std::size_t index) {
  const std::size_t k = index % (kPaletteSize - 1);
  return kPalette[k < 4 ? k : k + 1];  // kPalette[4] is black
}

void ValidatePlotBox(const char* who, double width_px, double height_px, std::string_view id) {
  if (!(width_px > 0.0 && width_px <= kMaxPlotSize && height_px > 0.0 &&
        height_px <= kMaxPlotSize)) {
    throw std::invalid_argument(
        fmt::format("{}: plot size {} x {} px is invalid", who, width_px, height_px));
  }
  if (!ValidId(id)) throw std::invalid_argument(fmt::format("{}: id \"{}\" is invalid", who, id));
}

Frame PlaceFrame(double widest_y_tick_label_px, bool has_subtitle, double width_px,
                 double height_px) {
  const double left = std::max(kMinLeft, kYLabelX + kYLabelToTicks + widest_y_tick_label_px + 8.0);
  double top = kTitleBaseline + kFrameTopBelowTitle;
  if (has_subtitle) top += kSubtitleStep;
  return Frame{left, top, width_px, height_px};
}

Frame PlaceFrameForTicks(const std::vector<AxisTick>& y_ticks, bool has_subtitle,
                         double width_px, double height_px) {
  double widest = 0.0;
  for (const AxisTick& t : y_ticks) widest = std::max(widest, TextWidth(t.label, kTickFont));
  return PlaceFrame(widest, has_subtitle, width_px, height_px);
}

std::function<double(double)> XPixels(const Frame& frame, const AxisScale& scale) {
  return [frame, scale](double v) { return frame.x + scale.Fraction(v) * frame.w; };
}

std::function<double(double)> YPixels(const Frame& frame, const AxisScale& scale) {
  return [frame, scale](double v) { return frame.y + (1.0 - scale.Fraction(v)) * frame.h; };
}

double TitlesWidth(std::string_view title, std::string_view subtitle) {
  return std::max(TextWidth(title, kTitleFont) * 1.1, TextWidth(subtitle, kSubtitleFont)) +
         2 * kOuterPad;
}

double ColumnWidth(const std::vector<std::string>& legend_labels, double sample_px,
                   const std::vector<std::string>& notes) {
  double width = 0.0;
  for (const std::string& l : legend_labels) {
    width = std::max(width, kLegendPad * 3 + sample_px + TextWidth(l, kLegendFont));
  }
  for (const std::string& n : notes) width = std::max(width, TextWidth(n, kNotesFont));
  return std::clamp(width, kMinColumnWidth, kMaxColumnWidth);
}

double LegendHeight(std::size_t entries) {
  return static_cast<double>(entries) * kLegendRow + kLegendPad;
}

void AppendTitles(std::string& out, double cx, std::string_view title, std::string_view subtitle) {
  if (!title.empty()) {
    AppendText(out, cx, kTitleBaseline, kTitleFont, "middle", title,
               " font-weight=\"bold\" class=\"title\"");
  }
  if (!subtitle.empty()) {
    AppendText(out, cx, kTitleBaseline + kSubtitleStep, kSubtitleFont, "middle", subtitle,
               " class=\"subtitle\"");
  }
}

void AppendPlotTitles(std::string& out, const Frame& frame, double width, std::string_view title,
                      std::string_view subtitle) {
  const double half = TextWidth(title, kTitleFont) * 0.55;
  double cx = std::min(frame.x + frame.w / 2.0, width - kOuterPad - half);
  cx = std::max(cx, kOuterPad + half);
  AppendTitles(out, cx, title, subtitle);
}

std::string FrameClipPath(std::string_view id, const Frame& frame) {
  return fmt::format(
      "<clipPath id=\"{}-clip\"><rect x=\"{}\" y=\"{}\" width=\"{}\" height=\"{}\"/></clipPath>",
      id, Px(frame.x), Px(frame.y), Px(frame.w), Px(frame.h));
}

void AppendBackground(std::string& out, double width, double height) {
  out += fmt::format(
      "<rect class=\"background\" x=\"0\" y=\"0\" width=\"{}\" height=\"{}\" fill=\"#ffffff\"/>\n",
      Px(width), Px(height));
}

void AppendPlotFrame(std::string& out, const Frame& frame) {
  out += fmt::format(
      "<rect class=\"plot-frame\" x=\"{}\" y=\"{}\" width=\"{}\" height=\"{}\" fill=\"none\" "
      "stroke=\"#000000\" stroke-width=\"1\"/>\n",
      Px(frame.x), Px(frame.y), Px(frame.w), Px(frame.h));
}

std::vector<AxisMark> TickMarks(const std::vector<AxisTick>& ticks,
                                const std::function<double(double)>& to_px) {
  std::vector<AxisMark> marks;
  for (const AxisTick& t : ticks) {
    marks.push_back({to_px(t.value), t.major ? kMajorTick : kMinorTick, t.major, t.label});
  }
  return marks;
}

void AppendGrid(std::string& out, const Frame& frame, const std::vector<AxisMark>& x,
                const std::vector<AxisMark>& y, bool minor_lines) {
  out += "<g class=\"grid\" fill=\"none\">\n";
  for (int pass = minor_lines ? 0 : 1; pass < 2; ++pass) {
    const bool major = pass == 1;
    const char* stroke = major ? "stroke=\"#bdbdbd\" stroke-width=\"0.8\""
                               : "stroke=\"#e6e6e6\" stroke-width=\"0.6\"";
    for (const AxisMark& m : x) {
      if (m.major != major) continue;
      out += fmt::format("<line x1=\"{0}\" y1=\"{1}\" x2=\"{0}\" y2=\"{2}\" {3}/>\n", Px(m.px),
                         Px(frame.y), Px(frame.Bottom()), stroke);
    }
    for (const AxisMark& m : y) {
      if (m.major != major) continue;
      out += fmt::format("<line x1=\"{1}\" y1=\"{0}\" x2=\"{2}\" y2=\"{0}\" {3}/>\n", Px(m.px),
                         Px(frame.x), Px(frame.Right()), stroke);
    }
  }
  out += "</g>\n";
}

void AppendTicks(std::string& out, const Frame& frame, const std::vector<AxisMark>& x,
                 const std::vector<AxisMark>& y, double label_offset) {
  out += "<g class=\"ticks\" stroke=\"#000000\" stroke-width=\"1\">\n";
  for (const AxisMark& m : x) {
    out += fmt::format("<line x1=\"{0}\" y1=\"{1}\" x2=\"{0}\" y2=\"{2}\"/>\n", Px(m.px),
                       Px(frame.Bottom()), Px(frame.Bottom() + m.length));
  }
  for (const AxisMark& m : y) {
    out += fmt::format("<line x1=\"{1}\" y1=\"{0}\" x2=\"{2}\" y2=\"{0}\"/>\n", Px(m.px),
                       Px(frame.x - m.length), Px(frame.x));
  }
  out += "</g>\n";
  out += "<g class=\"tick-labels\" fill=\"#000000\">\n";
  for (const AxisMark& m : x) {
    if (m.label.empty()) continue;
    AppendText(out, m.px, frame.Bottom() + label_offset + kTickFont + 2.0, kTickFont, "middle",
               m.label);
  }
  for (const AxisMark& m : y) {
    if (m.label.empty()) continue;
    AppendText(out, frame.x - label_offset - 3.0, m.px + kTickFont * 0.35, kTickFont, "end",
               m.label);
  }
  out += "</g>\n";
}

void AppendRotatedLabel(std::string& out, const char* cls, double x, double y,
                        std::string_view text) {
  out += fmt::format(
      "<text class=\"{}\" x=\"0\" y=\"0\" font-size=\"{}\" text-anchor=\"middle\" "
      "transform=\"translate({},{}) rotate(-90)\">{}</text>\n",
      cls, Px(kAxisLabelFont), Px(x), Px(y), XmlEscape(text));
}

void AppendAxisLabels(std::string& out, const Frame& frame, std::string_view x_label,
                      std::string_view y_label) {
  if (!x_label.empty()) {
    AppendText(out, frame.x + frame.w / 2.0, frame.Bottom() + kBottom - 14.0, kAxisLabelFont,
               "middle", x_label, " class=\"x-label\"");
  }
  if (!y_label.empty())
    AppendRotatedLabel(out, "y-label", kYLabelX, frame.y + frame.h / 2.0, y_label);
}

void AppendLegend(std::string& out, double x, double top, double width, double sample_px,
                  const std::vector<LegendEntry>& entries) {
  out += "<g class=\"legend\">\n";
  out += fmt::format(
      "<rect x=\"{}\" y=\"{}\" width=\"{}\" height=\"{}\" fill=\"#ffffff\" stroke=\"#808080\" "
      "stroke-width=\"0.8\"/>\n",
      Px(x), Px(top), Px(width), Px(LegendHeight(entries.size())));
  for (std::size_t i = 0; i < entries.size(); ++i) {
    const double row_y = top + kLegendPad / 2.0 + (static_cast<double>(i) + 0.5) * kLegendRow;
    const double x0 = x + kLegendPad;
    out += "<g class=\"legend-entry\">";
    out += entries[i].sample(x0, row_y);
    out += fmt::format("<text x=\"{}\" y=\"{}\" font-size=\"{}\" text-anchor=\"start\">{}</text>",
                       Px(x0 + sample_px + kLegendPad), Px(row_y + kLegendFont * 0.35),
                       Px(kLegendFont), XmlEscape(entries[i].label));
    out += "</g>\n";
  }
  out += "</g>\n";
}

void AppendNotes(std::string& out, double x, double top, const std::vector<std::string>& notes) {
  if (notes.empty()) return;
  out += "<g class=\"notes\" fill=\"#000000\">\n";
  for (std::size_t i = 0; i < notes.size(); ++i) {
    AppendText(out, x, top + (static_cast<double>(i) + 0.8) * kNotesRow, kNotesFont, "start",
               notes[i]);
  }
  out += "</g>\n";
}

FrameAxes MapFrame(const Frame& frame, const AxisScale& xs, const AxisScale& ys,
                   const std::vector<AxisTick>& y_ticks) {
  FrameAxes a;
  a.map_x = XPixels(frame, xs);
  a.map_y = YPixels(frame, ys);
  a.x_marks = TickMarks(xs.Ticks(), a.map_x);
  a.y_marks = TickMarks(y_ticks, a.map_y);
  return a;
}

void AppendFramedPlotStart(std::string& out, std::string_view id, const Frame& frame,
                           double width, double height, std::string_view title,
                           std::string_view subtitle) {
  AppendSvgOpening(out, width, height, title, subtitle);
  out += "<defs>" + FrameClipPath(id, frame) + "</defs>\n";
  AppendBackground(out, width, height);
}

}  // namespace railfreq::report::internal
