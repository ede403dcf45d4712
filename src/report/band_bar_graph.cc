#include "railfreq/report/band_bar_graph.h"

#include <algorithm>
#include <cmath>
#include <functional>
#include <stdexcept>

#include <fmt/format.h>

#include "report/internal/plot_axes.h"
#include "report/internal/svg_text.h"

#include "railfreq/report/axis_scale.h"

namespace railfreq::report {
namespace {

using internal::AxisMark;
using internal::Frame;
using internal::Px;
using internal::TextWidth;

constexpr const char* kWho = "RenderBandBarGraphSvg";
constexpr const char* kBarFill = "#56B4E9";
constexpr const char* kBarStroke = "#0072B2";

AxisScale ValueScale(const BandBarGraphSpec& spec) {
  if (spec.y_range) {
    try {
      return AxisScale(spec.y_range->first, spec.y_range->second, spec.log_y);
    } catch (const std::invalid_argument& e) {
      throw std::invalid_argument(fmt::format("{}: y range: {}", kWho, e.what()));
    }
  }
  std::vector<double> shown;
  if (!spec.log_y) shown.push_back(0.0);
  for (double v : spec.values) {
    if (std::isfinite(v) && (!spec.log_y || v > 0.0)) shown.push_back(v);
  }
  return AxisScale::FromData(shown, spec.log_y);
}

}  // namespace

std::string RenderBandBarGraphSvg(const BandBarGraphSpec& spec) {
  if (spec.bands.size() != spec.values.size()) {
    throw std::invalid_argument(
        fmt::format("{}: {} bands but {} values", kWho, spec.bands.size(), spec.values.size()));
  }
  if (spec.bands.empty()) throw std::invalid_argument(fmt::format("{}: no bands", kWho));
  internal::ValidatePlotBox(kWho, spec.plot_width_px, spec.plot_height_px, spec.id);
  std::vector<double> edges;
  for (const psd::OctaveBand& band : spec.bands) {
    edges.push_back(band.lower_hz);
    edges.push_back(band.upper_hz);
  }
  const AxisScale xs = AxisScale::FromData(edges, true);
  const AxisScale ys = ValueScale(spec);
  const std::vector<AxisTick> y_ticks = ys.Ticks();

  // --- Layout: the frame, the notes below it ---------------------------------------------
  const Frame frame = internal::PlaceFrameForTicks(y_ticks, !spec.subtitle.empty(),
                                                   spec.plot_width_px, spec.plot_height_px);
  double width = std::max(frame.Right() + 2 * internal::kOuterPad,
                          internal::TitlesWidth(spec.title, spec.subtitle));
  for (const std::string& n : spec.notes)
    width = std::max(width, internal::kOuterPad * 2 + TextWidth(n, internal::kNotesFont));
  const double notes_top = frame.Bottom() + internal::kBottom;
  const double height = notes_top + static_cast<double>(spec.notes.size()) * internal::kNotesRow +
                        internal::kOuterPad;
  const internal::FrameAxes axes = internal::MapFrame(frame, xs, ys, y_ticks);
  const std::function<double(double)>& map_x = axes.map_x;
  const std::function<double(double)>& map_y = axes.map_y;

  // --- Document ---------------------------------------------------------------------------
  std::string out;
  internal::AppendFramedPlotStart(out, spec.id, frame, width, height, spec.title, spec.subtitle);
  internal::AppendTitles(out, frame.x + frame.w / 2.0, spec.title, spec.subtitle);
  internal::AppendGrid(out, frame, axes.x_marks, axes.y_marks, false);

  // Bars (under the frame and ticks).
  out += fmt::format(
      "<g class=\"bars\" clip-path=\"url(#{}-clip)\" fill=\"{}\" stroke=\"{}\" "
      "stroke-width=\"0.8\">\n",
      spec.id, kBarFill, kBarStroke);
  const double base_px = frame.Bottom();
  for (std::size_t i = 0; i < spec.bands.size(); ++i) {
    const double v = spec.values[i];
    if (!ys.Representable(v)) continue;
    const double x0 = map_x(spec.bands[i].lower_hz);
    const double x1 = map_x(spec.bands[i].upper_hz);
    const double y = std::min(map_y(v), base_px);
    out += fmt::format(
        "<rect class=\"bar\" data-index=\"{}\" data-centre-hz=\"{:.6g}\" data-value=\"{:.6g}\" "
        "x=\"{}\" y=\"{}\" width=\"{}\" height=\"{}\"/>\n",
        spec.bands[i].index, spec.bands[i].centre_hz, v, Px(x0), Px(y), Px(x1 - x0),
        Px(base_px - y));
  }
  out += "</g>\n";

  internal::AppendPlotFrame(out, frame);
  internal::AppendTicks(out, frame, axes.x_marks, axes.y_marks, internal::kMajorTick);
  internal::AppendAxisLabels(out, frame, "Frequency (Hz)", spec.y_label);
  internal::AppendNotes(out, internal::kOuterPad, notes_top, spec.notes);
  out += "</svg>\n";
  return out;
}

}  // namespace railfreq::report
