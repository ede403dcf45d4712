#pragma once
// The track of a railfreq-timesim run (studies/timesim_study.h): the alignment shift of the
// SHIFT card and the random realisations of the PSD card (or --track), met by each wheelset
// with its delay behind the leading one.
#include <algorithm>
#include <cmath>
#include <memory>
#include <string>
#include <utility>
#include <vector>

#include "railfreq/general_vehicle/general_vehicle.h"
#include "railfreq/general_vehicle/vehicle_inputs.h"
#include "railfreq/psd/tabulated_realisation.h"
#include "railfreq/psd/track_realisation.h"
#include "railfreq/psd/track_spectrum_spec.h"
#include "railfreq/studies/timesim_study.h"
#include "railfreq/timesim/vehicle_ode.h"
#include "railfreq/track/speed_profile.h"
#include "railfreq/track/track_layout.h"

namespace railfreq::studies::internal {

// The alignment shift δ(s) and its slope dδ/ds.
struct Shift {
  double a = 0.0, s0 = 0.0, l = 1.0;
  bool on = false;
  double Value(double s) const {
    if (!on || s <= s0) return 0.0;
    if (s >= s0 + l) return a;
    return 0.5 * a * (1.0 - std::cos(M_PI * (s - s0) / l));
  }
  double Slope(double s) const {
    if (!on || s <= s0 || s >= s0 + l) return 0.0;
    return 0.5 * a * M_PI / l * std::sin(M_PI * (s - s0) / l);
  }
};

// The track as seen by the vehicle: path s(t) of the leading wheelset and the irregularities.
struct Track {
  double v0 = 0.0, v1 = 0.0, duration = 1.0;
  Shift shift;
  std::vector<std::pair<psd::Irregularity, std::shared_ptr<psd::TrackRealisation>>> random;
  std::vector<psd::TabulatedRealisation> tables;   // per random component, same order
  // A track layout (LAYOUT, SECTION, RAIL cards): its rails' offsets add to the components
  // (alignment (y_L + y_R)/2, vertical (z_L + z_R)/2, cross-level (z_L − z_R)/2b); its
  // centre line and gauge reach the vehicle through the moving frames (timesim/track_frames.h).
  std::shared_ptr<const track::TrackLayout> layout;
  // The SPEEDPOINT cards' profile (null: the constant speed or ramp v0 → v1 over the duration).
  std::shared_ptr<const track::SpeedProfile> profile;
  double Acceleration(double t) const {
    if (profile) return profile->Acceleration(t);
    return t >= 0.0 && t < duration ? (v1 - v0) / duration : 0.0;
  }
  // Tabulates every random component over [s_min, s_max] at λ_min/40 (psd/tabulated_realisation.h).
  void Tabulate(double s_min, double s_max, double min_wavelength_m) {
    tables.clear();
    for (const auto& [c, r] : random) tables.emplace_back(r, s_min, s_max, min_wavelength_m / 40.0);
  }
  double Speed(double t) const {
    if (profile) return profile->Speed(t);
    return v0 + (v1 - v0) * std::clamp(t / duration, 0.0, 1.0);
  }
  double Path(double t) const {
    if (profile) return profile->Path(t);
    const double tc = std::clamp(t, 0.0, duration);
    const double s = v0 * tc + 0.5 * (v1 - v0) * tc * tc / duration;
    return s + v1 * std::max(0.0, t - duration);
  }
  // Component value and slope at track position s (m).
  void At(psd::Irregularity c, double s, double* value, double* slope) const {
    *value = 0.0;
    *slope = 0.0;
    if (c == psd::Irregularity::kAlignment) {
      *value += shift.Value(s);
      *slope += shift.Slope(s);
    }
    for (size_t k = 0; k < random.size(); ++k) {
      if (random[k].first != c) continue;
      double v = 0.0, d = 0.0;
      if (k < tables.size()) {
        tables[k].Evaluate(s, &v, &d);
      } else {
        v = random[k].second->Evaluate(s, 0);
        d = random[k].second->Evaluate(s, 1);
      }
      *value += v;
      *slope += d;
    }
    if (layout && layout->HasRails()) {
      const track::RailOffsets r = layout->Rails(s);
      const double b2 = layout->rail_distance_m();
      switch (c) {
        case psd::Irregularity::kAlignment:
          *value += 0.5 * (r.value[0] + r.value[2]);
          *slope += 0.5 * (r.slope[0] + r.slope[2]);
          break;
        case psd::Irregularity::kVertical:
          *value += 0.5 * (r.value[1] + r.value[3]);
          *slope += 0.5 * (r.slope[1] + r.slope[3]);
          break;
        case psd::Irregularity::kCrossLevel:
          *value += (r.value[1] - r.value[3]) / b2;
          *slope += (r.slope[1] - r.slope[3]) / b2;
          break;
        default:
          break;
      }
    }
  }
};

/// The leading wheelset's x (m): the largest x of the vehicle's wheelsets (−∞ without any).
double LeadingWheelsetX(const general_vehicle::GeneralVehicle& gv);

/// The run's track from V0 to V1 over `duration` (s), or along `profile` where given: the SHIFT
/// card's shift and the random realisations of the spec (--track, else the PSD card; seeds
/// SEED, SEED+1, SEED+2), tabulated over the run's path; *description says what it holds.
std::shared_ptr<Track> MakeTrack(const general_vehicle::VehicleInputs& in, const TimesimOptions& o,
                                 const general_vehicle::GeneralVehicle& gv, double v0, double v1,
                                 double duration, std::string* description,
                                 std::shared_ptr<const track::SpeedProfile> profile = nullptr);

/// The deck's track layout (LAYOUT, SECTION, RAIL cards), null without one: the sections'
/// points (a TRANSITION between its neighbours' ends) or the LAYOUT file, and the rails.
/// @throws deck::DeckError at the card (a curve straight after a straight or another curve
///   without a TRANSITION, a file error, an invalid layout).
std::shared_ptr<const track::TrackLayout> MakeLayout(const general_vehicle::VehicleInputs& in);

/// The vehicle's track inputs (u, u̇) at time t: each wheelset's alignment, vertical and
/// cross-level at s(t) − (x_lead − x_j).
timesim::TrackInputs WheelsetTrackInputs(std::shared_ptr<const Track> track,
                                         std::vector<general_vehicle::GeneralWheelsetInputs> wheelsets,
                                         double x_lead);

}  // namespace railfreq::studies::internal
