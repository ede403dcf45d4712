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
#include "railfreq/track/track_layout_io.h"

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

std::shared_ptr<const track::TrackLayout> MakeLayout(const general_vehicle::VehicleInputs& in) {
  const general_vehicle::VehicleLayoutInput& l = in.layout;
  if (!l.given) return nullptr;
  using Kind = general_vehicle::VehicleLayoutInput::Section::Kind;
  std::vector<track::LayoutPoint> points;
  if (!l.file.empty()) {
    if (!l.sections.empty()) {
      throw deck::DeckError(l.sections[0].where, "SECTION", "", "SECTION cards and LAYOUT FILE= exclude each other");
    }
    try {
      points = track::ReadLayoutPoints(l.file);
    } catch (const std::invalid_argument& e) {
      throw deck::DeckError(l.file_where, "LAYOUT", "FILE", e.what());
    }
  } else if (!l.sections.empty()) {
    // Each STRAIGHT or CURVE gives its two ends; a TRANSITION none (linear between them).
    double s = l.start_m;
    const general_vehicle::VehicleLayoutInput::Section* previous = nullptr;
    for (const auto& sec : l.sections) {
      if (sec.kind != Kind::kTransition) {
        const double c = sec.curvature_1_per_m > 0.0 ? -sec.cant_m : sec.cant_m;   // + raises the left rail
        if (previous && previous->kind != Kind::kTransition &&
            (previous->curvature_1_per_m != sec.curvature_1_per_m || previous->cant_m != sec.cant_m)) {
          throw deck::DeckError(sec.where, "SECTION", "",
                                "the curvature or cant changes at once from the section before: put a "
                                "SECTION TRANSITION LENGTH= between them");
        }
        if (points.empty() || points.back().s_m < s) points.push_back({s, sec.curvature_1_per_m, c});
        points.push_back({s + sec.length_m, sec.curvature_1_per_m, c});
      } else if (points.empty()) {
        points.push_back({s, 0.0, 0.0});   // a leading transition starts from straight track
      }
      s += sec.length_m;
      previous = &sec;
    }
    if (l.sections.back().kind == Kind::kTransition) points.push_back({s, 0.0, 0.0});
  }
  auto layout = std::make_shared<track::TrackLayout>();
  try {
    if (!points.empty()) *layout = track::TrackLayout(points, l.rounding_m, l.rail_distance_m);
    else *layout = track::TrackLayout({{0.0, 0.0, 0.0}}, l.rounding_m, l.rail_distance_m);
    for (const track::RailIrregularity& r : l.rails) layout->AddIrregularity(r);
  } catch (const std::invalid_argument& e) {
    throw deck::DeckError(l.where.file.empty() ? l.sections.empty() ? in.deck_end : l.sections[0].where : l.where,
                          "LAYOUT", "", e.what());
  }
  if (!l.rail_file.empty()) {
    try {
      layout->SetRailTable(track::ReadRailTable(l.rail_file));
    } catch (const std::invalid_argument& e) {
      throw deck::DeckError(l.rail_file_where, "RAIL", "FILE", e.what());
    }
  }
  return layout;
}

double LeadingWheelsetX(const general_vehicle::GeneralVehicle& gv) {
  double x_lead = -INFINITY;
  for (const general_vehicle::GeneralWheelsetInputs& w : gv.track_inputs) x_lead = std::max(x_lead, w.x_m);
  return x_lead;
}

std::shared_ptr<Track> MakeTrack(const general_vehicle::VehicleInputs& in, const TimesimOptions& o,
                                 const general_vehicle::GeneralVehicle& gv, double v0, double v1,
                                 double duration, std::string* description,
                                 std::shared_ptr<const track::SpeedProfile> profile) {
  auto track = std::make_shared<Track>();
  track->v0 = v0;
  track->v1 = v1;
  track->duration = duration;
  track->profile = std::move(profile);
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
