#include "studies/internal/timesim_track.h"

#include <cstdint>
#include <filesystem>
#include <stdexcept>
#include <string>

#include <fmt/format.h>
#include <fmt/ranges.h>

#include "railfreq/deck/deck_error.h"
#include "railfreq/model/vehicle.h"
#include "railfreq/psd/track_spectrum.h"

namespace railfreq::studies::internal {
namespace {

constexpr int kRandomHarmonics = 2000;

// A track spec's error (or a realisation too fine to tabulate) located at the PSD card when
// the spec came from there, else named after --track.
[[noreturn]] void Relocate(const std::exception& e, bool from_deck, const general_vehicle::VehicleInputs& in) {
  if (from_deck) throw deck::DeckError(in.psd.spec_where, "PSD", "value", e.what());
  throw std::invalid_argument(std::string("--track: ") + e.what());
}

}  // namespace

double LeadingWheelsetX(const general_vehicle::GeneralVehicle& gv) {
  double x_lead = -INFINITY;
  for (const general_vehicle::GeneralWheelsetInputs& w : gv.track_inputs) x_lead = std::max(x_lead, w.x_m);
  return x_lead;
}

std::shared_ptr<Track> MakeTrack(const general_vehicle::VehicleInputs& in, const TimesimOptions& o,
                                 const general_vehicle::GeneralVehicle& gv, double v0, double v1,
                                 double duration, std::string* description) {
  auto track = std::make_shared<Track>();
  track->v0 = v0;
  track->v1 = v1;
  track->duration = duration;
  std::vector<std::string> described;
  if (in.timesim.has_shift) {
    track->shift = {in.timesim.shift_amplitude_m, in.timesim.shift_start_m, in.timesim.shift_length_m, true};
    described.push_back(fmt::format("lateral shift {:.4g} mm from s = {:.4g} m over {:.4g} m (cosine ramp)",
                                    in.timesim.shift_amplitude_m * 1e3, in.timesim.shift_start_m,
                                    in.timesim.shift_length_m));
  }
  const std::string spec_text = o.track_spec.value_or(in.psd.spec);
  if (!spec_text.empty()) try {
    const psd::TrackSpec spec = psd::ParseTrackSpec(spec_text);
    psd::TrackRealisationOptions ro;
    ro.min_wavelength_m = spec.min_wavelength_m.value_or(1.0);
    ro.max_wavelength_m = std::isfinite(spec.max_wavelength_m.value_or(200.0)) ? spec.max_wavelength_m.value_or(200.0) : 200.0;
    ro.num_harmonics = kRandomHarmonics;
    long seed = in.timesim.seed;
    for (psd::Irregularity c : {psd::Irregularity::kVertical, psd::Irregularity::kAlignment,
                                psd::Irregularity::kCrossLevel}) {
      if (!psd::Provides(spec, c)) continue;
      ro.seed = static_cast<std::uint64_t>(seed++);
      track->random.emplace_back(c, std::make_shared<psd::TrackRealisation>(
                                        psd::Spectrum(spec, c, std::filesystem::path(in.deck_file).parent_path()), ro));
      described.push_back(track->random.back().second->description());
    }
  } catch (const std::invalid_argument& e) {
    Relocate(e, !o.track_spec, in);
  }
  *description = described.empty() ? "straight perfect track" : fmt::format("{}", fmt::join(described, "; "));
  if (!track->random.empty()) {
    const double x_lead = LeadingWheelsetX(gv);
    double x_min = x_lead, lambda = INFINITY;
    for (const general_vehicle::GeneralWheelsetInputs& w : gv.track_inputs) x_min = std::min(x_min, w.x_m);
    for (const model::Body& b : gv.vehicle.bodies()) x_min = std::min(x_min, b.position_m.x());
    for (const auto& [c, r] : track->random) lambda = std::min(lambda, r->realised_min_wavelength_m());
    try {
      track->Tabulate(-(x_lead - x_min) - 1.0, track->Path(duration) + 1.0, lambda);
    } catch (const std::invalid_argument& e) {
      Relocate(e, !o.track_spec, in);
    }
  }
  return track;
}

timesim::TrackInputs WheelsetTrackInputs(std::shared_ptr<const Track> track,
                                         std::vector<general_vehicle::GeneralWheelsetInputs> wheelsets,
                                         double x_lead) {
  return [track, wheelsets, x_lead](double t, Eigen::VectorXd* u, Eigen::VectorXd* ud) {
    const double s = track->Path(t), speed = track->Speed(t);
    for (const general_vehicle::GeneralWheelsetInputs& w : wheelsets) {
      const double sj = s - (x_lead - w.x_m);
      double val, slope;
      track->At(psd::Irregularity::kAlignment, sj, &val, &slope);
      (*u)[w.alignment] = val;
      (*ud)[w.alignment] = slope * speed;
      track->At(psd::Irregularity::kVertical, sj, &val, &slope);
      (*u)[w.vertical] = val;
      (*ud)[w.vertical] = slope * speed;
      track->At(psd::Irregularity::kCrossLevel, sj, &val, &slope);
      (*u)[w.cross_level] = val;
      (*ud)[w.cross_level] = slope * speed;
    }
  };
}

}  // namespace railfreq::studies::internal
