#pragma once
/// An SVG bar graph of n-th octave band values (psd::Bands, psd::BandMeanSquares), in the
/// axes-and-legend layout of svg_plot.h.
#include <optional>
#include <string>
#include <utility>
#include <vector>

#include "railfreq/psd/octave_bands.h"

namespace railfreq::report {

struct BandBarGraphSpec {
  std::string title;
  std::string subtitle;
  std::string y_label;                ///< with unit, e.g. "Mean square ((m/s²)²)"
  std::vector<psd::OctaveBand> bands;
  std::vector<double> values;         ///< one per band (mean square)
  bool log_y = false;                 ///< linear from 0 by default
  std::optional<std::pair<double, double>> y_range;
  std::vector<std::string> notes;     ///< conventions and inputs, one line each
  double plot_width_px = 560.0;
  double plot_height_px = 400.0;
  std::string id = "railfreq-bars";   ///< element-id prefix; letters, digits, '-', '_'
};

/// Standalone SVG bar graph: log frequency axis "Frequency (Hz)" (decades from
/// AxisScale::FromData of the band edges), one bar per band from its lower to its upper
/// edge and from the bottom of the y axis to its value, with the conventions of
/// svg_plot.h (px formula, two-decimal coordinates, XML-escaped text). Structure:
///   <rect class="plot-frame"/>, <g class="grid">, <g class="ticks">, <g class="tick-labels">,
///   <g class="bars"> <rect class="bar" data-index="k" data-centre-hz data-value …/>…
///   <g class="notes"> (below the plot). A value that cannot be shown (≤ 0 on a log axis,
///   not finite) has no bar.
/// @throws std::invalid_argument if bands and values differ in size, there are no bands,
///         the id or plot size is invalid, or y_range is invalid (see AxisScale).
std::string RenderBandBarGraphSvg(const BandBarGraphSpec& spec);

}  // namespace railfreq::report
