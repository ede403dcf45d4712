#include "tsc/internal/random_track.h"

#include <cctype>
#include <cmath>
#include <stdexcept>

#include <fmt/format.h>
#include <fmt/ostream.h>

#include "railfreq/psd/comfort_filters.h"
#include "railfreq/psd/octave_bands.h"
#include "railfreq/report/band_bar_graph.h"
#include "railfreq/psd/ride_indices.h"
#include "railfreq/psd/spectral_integrals.h"
#include "railfreq/psd/sperling.h"

namespace railfreq::tsc::internal {

void AddVerticalRandomResponse(const psd::TrackSpectrum& spectrum, double speed_mps,
                               const std::vector<double>& f, const std::vector<RandomPoint>& points,
                               std::optional<double> beta, const std::string& figure,
                               const std::string& file_tag, report::Results* res) {
  if (!(speed_mps > 0.0)) throw std::invalid_argument("random response needs a speed > 0");
  nlohmann::json entry;
  entry["spectrum"] = spectrum.description();
  entry["convention"] =
      "one-sided PSDs; temporal S_t(f) = S(n = f/V)/V; acceleration PSD (2 pi f)^4 |H|^2 S_t in (m/s^2)^2/Hz";
  entry["speed_mps"] = speed_mps;
  if (beta) entry["beta"] = *beta;
  entry["band_hz"] = {f.front(), f.back()};
  nlohmann::json table = nlohmann::json::array();
  for (size_t p = 0; p < points.size(); ++p) {
    const RandomPoint& pt = points[p];
    std::vector<double> g(f.size());
    for (size_t k = 0; k < f.size(); ++k) {
      const double w = 2.0 * M_PI * f[k];
      g[k] = std::pow(w, 4) * std::norm(pt.h[k]) * spectrum.Temporal(f[k], speed_mps);
    }
    report::ResponseCurve c;
    c.family = "psd";
    c.figure = figure;
    c.title = "Acceleration PSD on random track";
    c.variable = "PSD of vertical acceleration, " + pt.name;
    c.unit = "(m/s^2)^2/Hz";
    c.beta = beta;
    c.magnitude = g;
    res->responses.push_back(c);
    const double rms = psd::Rms(f, g, 0.0, INFINITY);
    const double rms_band = psd::Rms(f, g, 0.4, 10.0);
    const double wb = psd::WeightedRms(psd::Weighting::kWb, f, g);
    const double wz = psd::SperlingIndex(f, g, psd::SperlingDirection::kVertical);
    table.push_back({{"point", pt.name},
                     {"rms_m_s2", rms},
                     {"rms_0_4_10_hz_m_s2", rms_band},
                     {"en14363_limit_m_s2", kEn14363VerticalRmsLimit},
                     {"en14363_pass", rms_band <= kEn14363VerticalRmsLimit},
                     {"wb_weighted_rms_m_s2", wb},
                     {"mean_comfort_estimate_vertical_only", psd::MeanComfortEstimate(0.0, 0.0, wb)},
                     {"sperling_wz_vertical", wz}});
    if (p == 0) {
      const std::vector<psd::OctaveBand> bands = psd::Bands(3.0, f.front(), f.back());
      std::vector<double> ms = psd::BandMeanSquares(f, g, bands);
      const std::string stem = file_tag + "_octaves";
      res->extra_files.push_back(
          {stem + ".csv", psd::BandMeanSquaresCsv(bands, ms, "(m/s2)2", "m/s2")});
      report::BandBarGraphSpec bar;
      bar.title = "Mean square per 1/3 octave band, vertical acceleration, " + pt.name;
      bar.subtitle = spectrum.description();
      bar.y_label = "Mean square ((m/s^2)^2)";
      bar.bands = bands;
      bar.values = ms;
      bar.notes = {fmt::format("V = {:.4g} m/s{}", speed_mps,
                               beta ? fmt::format(", beta = {}", *beta) : std::string()),
                   "one-sided; 1/3 octave bands, base 2"};
      std::string id = "railfreq-" + stem;
      for (char& ch : id) {
        if (!std::isalnum(static_cast<unsigned char>(ch)) && ch != '-' && ch != '_') ch = '_';
      }
      bar.id = id;
      res->extra_files.push_back({stem + ".svg", report::RenderBandBarGraphSvg(bar)});
    }
  }
  entry["ride"] = table;
  if (!res->extra.contains("random_response")) res->extra["random_response"] = nlohmann::json::array();
  res->extra["random_response"].push_back(entry);
}

namespace {

std::string SvgId(const std::string& stem) {
  std::string id = "railfreq-" + stem;
  for (char& ch : id) {
    if (!std::isalnum(static_cast<unsigned char>(ch)) && ch != '-' && ch != '_') ch = '_';
  }
  return id;
}

// The octave CSV of one quantity: every fraction's BandMeanSquaresCsv rows after a column
// `fraction` ("1/1", "3/4", …), one header line.
std::string OctaveCsv(const std::vector<double>& f, const std::vector<double>& g,
                      const std::string& unit) {
  const std::string ms_unit = "(" + unit + ")2";
  std::string out;
  for (double b : kOctaveFractions) {
    const std::vector<psd::OctaveBand> bands = psd::Bands(b, f.front(), f.back());
    const std::string csv =
        psd::BandMeanSquaresCsv(bands, psd::BandMeanSquares(f, g, bands), ms_unit, unit);
    const size_t eol = csv.find('\n');
    if (out.empty()) out = "fraction," + csv.substr(0, eol + 1);
    size_t start = eol + 1;
    while (start < csv.size()) {
      const size_t end = csv.find('\n', start);
      out += psd::BandFractionLabel(b) + "," + csv.substr(start, end - start) + "\n";
      start = end == std::string::npos ? csv.size() : end + 1;
    }
  }
  return out;
}

}  // namespace

void AddRandomResponse(const RandomRun& run, const std::vector<RandomQuantity>& quantities,
                       report::Results* res) {
  if (!(run.speed_mps > 0.0)) throw std::invalid_argument("random response needs a speed > 0");
  const std::vector<double>& f = run.f_hz;
  nlohmann::json entry;
  entry["spectra"] = run.spectra;
  entry["convention"] =
      "one-sided PSDs; track spectra per rad/m (S(n) = 2 pi S(Omega) per cycle/m), temporal "
      "S_t(f) = S(n = f/V)/V in (unit)^2/Hz; vertical and alignment are half-sums of the two "
      "rails (m), cross-level the angle (z_L - z_R)/(2b), b = 0.75 m (rad); components "
      "uncorrelated, each met by every wheel with its delay (x_lead - x)/V; acceleration PSD "
      "(2 pi f)^4 |H|^2 S_t";
  entry["notes"] = run.notes;
  entry["speed_mps"] = run.speed_mps;
  entry["band_hz"] = {f.front(), f.back()};
  entry["chosen_band_hz"] = {run.band_lo_hz, run.band_hi_hz};
  entry["octave_fractions"] = nlohmann::json::array();
  for (double b : kOctaveFractions) entry["octave_fractions"].push_back(psd::BandFractionLabel(b));
  nlohmann::json table = nlohmann::json::array(), ride = nlohmann::json::array();
  const psd::En14363Limits limits = psd::En14363RmsLimits(psd::VehicleCategory::kPassengerCoach);
  for (const RandomQuantity& q : quantities) {
    if (q.psd.size() != f.size()) throw std::invalid_argument("random response: PSD size");
    report::ResponseCurve c;
    c.family = "psd";
    c.figure = q.figure;
    c.title = "PSD on random track";
    c.variable = "PSD of " + q.name;
    c.unit = "(" + q.unit + ")^2/Hz";
    c.magnitude = q.psd;
    res->responses.push_back(c);
    const double rms = psd::Rms(f, q.psd, 0.0, INFINITY);
    const double rms_band = psd::Rms(f, q.psd, run.band_lo_hz, run.band_hi_hz);
    table.push_back({{"response", q.name},
                     {"unit", q.unit},
                     {"rms", rms},
                     {"rms_chosen_band", rms_band},
                     {"octave_file", q.tag + "_octaves.csv"}});
    if (q.ride != RideDirection::kNone) {
      const bool vertical = q.ride == RideDirection::kVertical;
      const double en = psd::En14363BandRms(f, q.psd);
      const double limit = vertical ? limits.vertical_rms_m_s2 : limits.lateral_rms_m_s2;
      const double weighted =
          psd::WeightedRms(vertical ? psd::Weighting::kWb : psd::Weighting::kWd, f, q.psd);
      const double wz = psd::SperlingIndex(
          f, q.psd, vertical ? psd::SperlingDirection::kVertical : psd::SperlingDirection::kLateral);
      const double nmv = vertical ? psd::MeanComfortEstimate(0.0, 0.0, weighted)
                                  : psd::MeanComfortEstimate(0.0, weighted, 0.0);
      ride.push_back({{"point", q.name},
                      {"direction", vertical ? "vertical" : "lateral"},
                      {"rms_m_s2", rms},
                      {"rms_0_4_10_hz_m_s2", en},
                      {"en14363_limit_m_s2", limit},
                      {"en14363_pass", psd::En14363Pass(en, limit)},
                      {vertical ? "wb_weighted_rms_m_s2" : "wd_weighted_rms_m_s2", weighted},
                      {vertical ? "mean_comfort_estimate_vertical_only"
                                : "mean_comfort_estimate_lateral_only",
                       nmv},
                      {vertical ? "sperling_wz_vertical" : "sperling_wz_lateral", wz}});
    }
    const std::string stem = q.tag + "_octaves";
    res->extra_files.push_back({stem + ".csv", OctaveCsv(f, q.psd, q.unit)});
    const std::vector<psd::OctaveBand> bands = psd::Bands(3.0, f.front(), f.back());
    report::BandBarGraphSpec bar;
    bar.title = "Mean square per 1/3 octave band, " + q.name;
    // One spectrum: its description. Several ("NAME, component: formula…"): the first's
    // "NAME, component" and the others' components, e.g. "ERRI high disturbance, alignment
    // + cross-level (uncorrelated)"; the formulas are in results.json and the text output.
    if (run.spectra.size() == 1) {
      bar.subtitle = run.spectra.front();
    } else {
      for (size_t c = 0; c < run.spectra.size(); ++c) {
        const std::string head = run.spectra[c].substr(0, run.spectra[c].find(':'));
        const size_t comma = head.rfind(", ");
        bar.subtitle += c == 0 ? head
                               : " + " + (comma == std::string::npos ? head : head.substr(comma + 2));
      }
      bar.subtitle += " (uncorrelated)";
    }
    bar.y_label = "Mean square ((" + q.unit + ")^2)";
    bar.bands = bands;
    bar.values = psd::BandMeanSquares(f, q.psd, bands);
    bar.notes = {fmt::format("V = {:.4g} m/s; {} component(s), uncorrelated", run.speed_mps,
                             run.spectra.size()),
                 "one-sided; 1/3 octave bands, base 2; other fractions in " + stem + ".csv"};
    bar.id = SvgId(stem);
    res->extra_files.push_back({stem + ".svg", report::RenderBandBarGraphSvg(bar)});
  }
  entry["responses"] = table;
  entry["ride"] = ride;
  entry["ride_conventions"] =
      "EN 14363: rms of the ideal 0.4-10 Hz band vs the passenger coach limits (vertical 0.75, "
      "lateral 0.5 m/s^2), pass if rms <= limit; EN 12299 Wb (vertical) / Wd (lateral) "
      "weighted rms; mean comfort N_MV ~ 6 a_w from this direction only (the other two taken "
      "as 0, each P95 replaced by the overall rms: an underestimate of the standard's N_MV); "
      "Sperling Wz 0.5-30 Hz, lateral B = 1.25 B_z, factor 2 mean square to amplitude";
  if (!res->extra.contains("random_response")) res->extra["random_response"] = nlohmann::json::array();
  res->extra["random_response"].push_back(entry);
}

void PrintRandomResponse(std::ostream& out, const report::Results& res) {
  if (!res.extra.contains("random_response")) return;
  for (const auto& e : res.extra["random_response"]) {
    fmt::print(out, "\nRANDOM TRACK RESPONSE at V = {:.4g} m/s\n", e["speed_mps"].get<double>());
    for (const auto& s : e["spectra"]) fmt::print(out, "  spectrum: {}\n", s.get<std::string>());
    fmt::print(out, "  conventions: {}\n", e["convention"].get<std::string>());
    for (const auto& n : e["notes"]) fmt::print(out, "  note: {}\n", n.get<std::string>());
    const double lo = e["chosen_band_hz"][0].get<double>(), hi = e["chosen_band_hz"][1].get<double>();
    fmt::print(out, "  {:<52} {:>8} {:>13} {:>13}\n", "response", "unit", "rms",
               fmt::format("rms {:g}-{:g}Hz", lo, hi));
    for (const auto& r : e["responses"]) {
      fmt::print(out, "  {:<52} {:>8} {:>13.5e} {:>13.5e}\n", r["response"].get<std::string>(),
                 r["unit"].get<std::string>(), r["rms"].get<double>(),
                 r["rms_chosen_band"].get<double>());
    }
    if (e["ride"].empty()) continue;
    fmt::print(out, "  RIDE TABLE (car body accelerations, m/s^2)\n");
    fmt::print(out, "  {:<52} {:>4} {:>9} {:>12} {:>9} {:>7} {:>7} {}\n", "point", "dir", "rms",
               "0.4-10Hz rms", "Wb/Wd rms", "N_MV~", "Wz", "EN 14363");
    for (const auto& p : e["ride"]) {
      const bool v = p["direction"].get<std::string>() == "vertical";
      fmt::print(out, "  {:<52} {:>4} {:>9.4f} {:>12.4f} {:>9.4f} {:>7.3f} {:>7.3f} {} (limit {:g})\n",
                 p["point"].get<std::string>(), v ? "z" : "y", p["rms_m_s2"].get<double>(),
                 p["rms_0_4_10_hz_m_s2"].get<double>(),
                 p[v ? "wb_weighted_rms_m_s2" : "wd_weighted_rms_m_s2"].get<double>(),
                 p[v ? "mean_comfort_estimate_vertical_only" : "mean_comfort_estimate_lateral_only"]
                     .get<double>(),
                 p[v ? "sperling_wz_vertical" : "sperling_wz_lateral"].get<double>(),
                 p["en14363_pass"].get<bool>() ? "pass" : "FAIL",
                 p["en14363_limit_m_s2"].get<double>());
    }
    fmt::print(out, "  ride conventions: {}\n", e["ride_conventions"].get<std::string>());
  }
}

RandomRun MakeRandomRun(const RandomTrackCard& card, double speed_mps, const std::vector<double>& f_hz) {
  RandomRun run;
  run.speed_mps = speed_mps;
  run.f_hz = f_hz;
  run.band_lo_hz = card.band_lo_hz;
  run.band_hi_hz = card.band_hi_hz;
  return run;
}

}  // namespace railfreq::tsc::internal
