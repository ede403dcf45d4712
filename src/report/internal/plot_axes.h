#pragma once
// The one axes-and-legend layout of report's plots (RenderSvg line plots, RenderHeatMap,
// RenderBandBarGraphSvg):
//
//   title / subtitle (centred over the frame)
//   y label ┃ tick labels ┃ frame (plot_width × plot_height px) ┃ gap ┃ column: legend box,
//   (rotated)             ┃ grid, data, ticks outward           ┃     ┃ then the notes
//                           tick labels, x label (kBottom below the frame)
//
// The frame's left edge leaves room for the rotated y label and the widest y tick label;
// its top for the title block. The right-hand column (legend, then notes) is as wide as its
// widest entry, clamped to [kMinColumnWidth, kMaxColumnWidth].
#include <functional>
#include <string>
#include <string_view>
#include <vector>

#include "railfreq/report/axis_scale.h"

namespace railfreq::report::internal {

// --- Layout (px) and fonts ----------------------------------------------------------------
// Title block: baseline of the title, the subtitle's offset below it, their font sizes.
inline constexpr double kTitleBaseline = 30.0;
inline constexpr double kSubtitleStep = 18.0;
inline constexpr double kTitleFont = 16.0;
inline constexpr double kSubtitleFont = 12.0;
inline constexpr double kOuterPad = 16.0;
inline constexpr double kFrameTopBelowTitle = 20.0;
inline constexpr double kBottom = 58.0;         // frame bottom → bottom of the x label block
inline constexpr double kYLabelX = 20.0;        // baseline of the rotated y-axis label
inline constexpr double kYLabelToTicks = 16.0;  // room between that label and tick labels
inline constexpr double kMinLeft = 64.0;
inline constexpr double kColumnGap = 24.0;  // frame (or colour bar) → legend column
inline constexpr double kMinColumnWidth = 140.0;
inline constexpr double kMaxColumnWidth = 480.0;
inline constexpr double kLegendRow = 18.0;
inline constexpr double kLegendPad = 8.0;
inline constexpr double kNotesGap = 20.0;  // legend box → first note
inline constexpr double kNotesRow = 15.0;
inline constexpr double kMajorTick = 6.0;
inline constexpr double kMinorTick = 3.0;
inline constexpr double kMaxPlotSize = 1e5;
inline constexpr double kAxisLabelFont = 13.0;
inline constexpr double kTickFont = 11.0;
inline constexpr double kLegendFont = 12.0;
inline constexpr double kNotesFont = 11.0;

/// Colour-blind-safe (Okabe & Ito) plus black and brown: curve i gets kPalette[i mod 8].
inline constexpr const char* kPalette[] = {"#0072B2", "#D55E00", "#009E73", "#CC79A7",
                                           "#000000", "#E69F00", "#56B4E9", "#8C564B"};
inline constexpr std::size_t kPaletteSize = sizeof(kPalette) / sizeof(kPalette[0]);
/// The palette without black (which reads as an outline at rest): colour i mod 7.
const char* ColourWithoutBlack(std::size_t index);

/// The plot area in px.
struct Frame {
  double x, y, w, h;
  double Right() const { return x + w; }
  double Bottom() const { return y + h; }
};

/// @throws std::invalid_argument "<who>: plot size … is invalid" unless both sizes are in
///         (0, kMaxPlotSize], and "<who>: id … is invalid" for a bad id (ValidId).
void ValidatePlotBox(const char* who, double width_px, double height_px, std::string_view id);

/// The frame: left of it the y label and the widest y tick label (px), above it the title
/// and, if there is one, the subtitle.
Frame PlaceFrame(double widest_y_tick_label_px, bool has_subtitle, double width_px,
                 double height_px);

/// The frame left of which the labels of `y_ticks` fit (PlaceFrame of their widest).
Frame PlaceFrameForTicks(const std::vector<AxisTick>& y_ticks, bool has_subtitle,
                         double width_px, double height_px);

/// The px position of a data value along the frame: x_px = frame.x + Fraction(x)·frame.w,
/// y_px = frame.y + (1 − Fraction(y))·frame.h.
std::function<double(double)> XPixels(const Frame& frame, const AxisScale& scale);
std::function<double(double)> YPixels(const Frame& frame, const AxisScale& scale);

/// The least document width that shows the title and subtitle (px).
double TitlesWidth(std::string_view title, std::string_view subtitle);

/// Width of the legend-and-notes column: the widest legend entry (a `sample_px` sample and
/// its label) or note, clamped to [kMinColumnWidth, kMaxColumnWidth].
double ColumnWidth(const std::vector<std::string>& legend_labels, double sample_px,
                   const std::vector<std::string>& notes);

/// Height of a legend box of `entries` rows.
double LegendHeight(std::size_t entries);

/// Appends the title (bold, class "title") and subtitle (class "subtitle") centred at x = cx,
/// each only when not empty.
void AppendTitles(std::string& out, double cx, std::string_view title, std::string_view subtitle);

/// Appends the title and subtitle centred over the frame, kept inside the document.
void AppendPlotTitles(std::string& out, const Frame& frame, double width, std::string_view title,
                      std::string_view subtitle);

/// <clipPath id="<id>-clip"> of the frame (without the enclosing <defs>).
std::string FrameClipPath(std::string_view id, const Frame& frame);

/// The white background rect of a width × height document.
void AppendBackground(std::string& out, double width, double height);

/// <rect class="plot-frame"…/>.
void AppendPlotFrame(std::string& out, const Frame& frame);

/// A position along an axis (px) with its tick length, whether it is major, and its label.
struct AxisMark {
  double px = 0.0;
  double length = 0.0;
  bool major = true;
  std::string label;  ///< empty: no label
};

/// The marks of AxisScale ticks at to_px(value): major ones kMajorTick long, minor ones
/// kMinorTick, with the ticks' labels.
std::vector<AxisMark> TickMarks(const std::vector<AxisTick>& ticks,
                                const std::function<double(double)>& to_px);

/// The pixel maps of a frame and the tick marks of its axes (x ticks from the x scale, the
/// y ticks given: the caller may have chosen them to place the frame).
struct FrameAxes {
  std::function<double(double)> map_x, map_y;
  std::vector<AxisMark> x_marks, y_marks;
};
FrameAxes MapFrame(const Frame& frame, const AxisScale& xs, const AxisScale& ys,
                   const std::vector<AxisTick>& y_ticks);

/// The start of a framed plot: the <svg> opening, the frame's clip path in <defs> and the
/// background.
void AppendFramedPlotStart(std::string& out, std::string_view id, const Frame& frame,
                           double width, double height, std::string_view title,
                           std::string_view subtitle);

/// <g class="grid">: grid lines at the marks, the minor ones (if `minor_lines`) first, the
/// major ones over them.
void AppendGrid(std::string& out, const Frame& frame, const std::vector<AxisMark>& x,
                const std::vector<AxisMark>& y, bool minor_lines);

/// <g class="ticks"> (outward from the frame), then <g class="tick-labels"> placed
/// `label_offset` px beyond the frame plus the tick font (x) or beside it (y).
void AppendTicks(std::string& out, const Frame& frame, const std::vector<AxisMark>& x,
                 const std::vector<AxisMark>& y, double label_offset);

/// The x label centred below the frame and the y label rotated left of it (each if not empty).
void AppendAxisLabels(std::string& out, const Frame& frame, std::string_view x_label,
                      std::string_view y_label);

/// <text class="<cls>" … rotate(-90)> centred at (x, y).
void AppendRotatedLabel(std::string& out, const char* cls, double x, double y,
                        std::string_view text);

/// One legend row: its sample drawn by `sample(x0, row_y)`, then its label.
struct LegendEntry {
  std::function<std::string(double x0, double row_y)> sample;
  std::string label;
};

/// <g class="legend">: a box at (x, top) of `width`, one row per entry, the label after a
/// `sample_px` sample.
void AppendLegend(std::string& out, double x, double top, double width, double sample_px,
                  const std::vector<LegendEntry>& entries);

/// <g class="notes">: one line per note from `top` down, starting at x (if any).
void AppendNotes(std::string& out, double x, double top, const std::vector<std::string>& notes);

}  // namespace railfreq::report::internal
