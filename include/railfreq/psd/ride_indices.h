#pragma once
/// Ride indices of car-body accelerations from one-sided PSDs, and the ride table.
/// EN 14363 ride characteristic (Ravichandran (PoliMi MSc thesis), Table 6; ../shared/data/comfort.md): the rms of
/// the acceleration band-limited to 0.4–10 Hz, taken here as an ideal (rectangular) band
///   a*_rms = √(∫_{0.4}^{10} G(f) df)
/// (the standard's band-pass filter has sloped skirts; an ideal band is the spectral
/// reading of "band-pass filtered 0.4–10 Hz"), against the limits for passenger coaches
/// and multiple units ÿ*rms ≤ 0.5, z̈*rms ≤ 0.75 m/s², and for locomotives z̈*rms ≤ 1.0 m/s²
/// (comfort.md gives no other lateral limit for locomotives: 0.5 kept). Pass: rms ≤ limit.
#include <string>
#include <vector>

#include <nlohmann/json.hpp>

namespace railfreq::psd {

inline constexpr double kEn14363BandLoHz = 0.4;
inline constexpr double kEn14363BandHiHz = 10.0;

enum class VehicleCategory { kPassengerCoach, kLocomotive };

struct En14363Limits {
  double lateral_rms_m_s2 = 0.5;
  double vertical_rms_m_s2 = 0.75;
};

En14363Limits En14363RmsLimits(VehicleCategory category);
std::string VehicleCategoryName(VehicleCategory category);  ///< "passenger coach", "locomotive"

/// √MeanSquare over 0.4–10 Hz, in the unit of √(G × Hz). @throws as MeanSquare.
double En14363BandRms(const std::vector<double>& f_hz, const std::vector<double>& psd);

/// rms ≤ limit. @throws std::invalid_argument if either is negative or not finite.
bool En14363Pass(double rms_m_s2, double limit_m_s2);

/// One car-body point (above a bogie or at the centre).
struct RidePoint {
  std::string name;
  double wb_vertical_rms_m_s2 = 0.0;   ///< a_z,Wb (EN 12299)
  double wd_lateral_rms_m_s2 = 0.0;    ///< a_y,Wd
  double mean_comfort_estimate = 0.0;  ///< N_MV ≈ 6 √(a_y,Wd² + a_z,Wb²), a_x = 0
  double sperling_vertical = 0.0;      ///< Wz (0.5–30 Hz)
  double sperling_lateral = 0.0;
  double en14363_vertical_rms_m_s2 = 0.0;  ///< 0.4–10 Hz
  double en14363_lateral_rms_m_s2 = 0.0;
  double vertical_limit_m_s2 = 0.0;
  double lateral_limit_m_s2 = 0.0;
  bool vertical_pass = false;
  bool lateral_pass = false;
};

/// All indices of one point from its vertical and lateral acceleration PSDs in
/// (m/s²)²/Hz (each on its own frequency grid). The longitudinal term of N_MV is zero
/// (the linear models give no longitudinal car-body acceleration).
/// @throws std::invalid_argument as MeanSquare for either spectrum.
RidePoint EvaluateRidePoint(const std::string& name, const std::vector<double>& f_vertical_hz,
                            const std::vector<double>& psd_vertical,
                            const std::vector<double>& f_lateral_hz,
                            const std::vector<double>& psd_lateral, VehicleCategory category);

struct RideTable {
  std::string title;                    ///< e.g. "Manchester vehicle, ERRI low, 200 km/h"
  VehicleCategory category = VehicleCategory::kPassengerCoach;
  std::vector<RidePoint> points;
};

/// {"title", "category", "conventions": {…}, "points": [{"name", "wb_vertical_rms_m_s2", …,
/// "vertical_pass", "lateral_pass"}, …]}; the conventions object states the band, the
/// limits, the N_MV assumption and the Sperling constant.
nlohmann::json ToJson(const RideTable& table);

/// Fixed-width text table, one row per point, PASS/FAIL columns, then the conventions.
std::string RenderRideTableText(const RideTable& table);

}  // namespace railfreq::psd
