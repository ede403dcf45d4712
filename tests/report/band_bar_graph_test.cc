// The octave-band bar graph (moved here from tests/psd/octave_bands_test.cc with the renderer).
#include "railfreq/report/band_bar_graph.h"

#include <cmath>
#include <iterator>
#include <regex>
#include <stdexcept>
#include <string>
#include <vector>

#include <gtest/gtest.h>

#include "railfreq/psd/octave_bands.h"
#include "support/xml_check.h"
#include "support/resonance_spectrum.h"

namespace railfreq::report {
namespace {

using psd::BandMeanSquares;
using psd::Bands;
using psd::OctaveBand;

// A response-like spectrum: log-spaced, a resonance and a zero tail sample.
void Spectrum(std::vector<double>* f, std::vector<double>* g) { testing::ResonanceSpectrum(f, g); }

TEST(BandBarGraph, OneBarPerShownBandTextEscaped) {
  std::vector<double> f, g;
  Spectrum(&f, &g);
  const std::vector<OctaveBand> bands = Bands(2.0, 0.5, 20.0);
  const std::vector<double> ms = BandMeanSquares(f, g, bands);
  BandBarGraphSpec spec;
  spec.title = "Car body <z> & ride";
  spec.y_label = "Mean square ((m/s²)²)";
  spec.bands = bands;
  spec.values = ms;
  spec.values[1] = std::nan("");
  spec.notes = {"1/2-octave bands, base 2, f_r = 1000 Hz"};
  const std::string svg = RenderBandBarGraphSvg(spec);
  EXPECT_TRUE(railfreq::testing::IsWellFormedXml(svg));
  EXPECT_NE(svg.find("Car body &lt;z&gt; &amp; ride"), std::string::npos);
  EXPECT_NE(svg.find("Frequency (Hz)"), std::string::npos);
  const std::regex bar("<rect class=\"bar\"");
  const auto n_bars =
      std::distance(std::sregex_iterator(svg.begin(), svg.end(), bar), std::sregex_iterator());
  EXPECT_EQ(static_cast<std::size_t>(n_bars), bands.size() - 1);  // the NaN has no bar
  spec.log_y = true;
  EXPECT_TRUE(railfreq::testing::IsWellFormedXml(RenderBandBarGraphSvg(spec)));
}

TEST(BandBarGraph, InvalidInputsThrowWithMessages) {
  auto message = [](auto&& call) -> std::string {
    try {
      call();
    } catch (const std::invalid_argument& e) {
      return e.what();
    }
    return "no exception";
  };
  BandBarGraphSpec spec;
  EXPECT_NE(message([&] { RenderBandBarGraphSvg(spec); }).find("no bands"), std::string::npos);
  spec.bands = Bands(1.0, 1, 10);
  spec.values.assign(spec.bands.size(), 1.0);
  spec.id = "bad id";
  EXPECT_NE(message([&] { RenderBandBarGraphSvg(spec); }).find("id"), std::string::npos);
}

}  // namespace
}  // namespace railfreq::report
