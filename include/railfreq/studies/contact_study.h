#pragma once
/// The run behind railfreq-contact: contact geometry of a wheelset on a track (or a given
/// Δr function) → EN 15302 equivalent conicity, optionally Hertz patches and Kalker
/// coefficients; its printed report and its output directory.
///
/// Output directory (written atomically: everything is rendered first, staged in a sibling
/// directory ".<dir>.staging-<random>" and moved into place only when complete; on failure
/// nothing is written):
///   results.json  report::ToJson of the Results: program "CONTACT", title, inputs (SI),
///                 empty frequencies_hz/responses/modes, warnings, and from `extra` (ToJson
///                 merges it into the top level):
///       mode                 "profiles" | "delta_r"
///       y_mm[], delta_r_mm[] the Δr function (Δr = r_L − r_R, y to the left)
///     profiles mode only:
///       roll_angle_rad[], axle_y_mm[], axle_z_mm[] (axle centre above the rail tops),
///       contact_angle_left_rad[], contact_angle_right_rad[] (+ towards the flange),
///       rolling_radius_left_mm[], rolling_radius_right_mm[],
///       wheel_contact_left_mm[], wheel_contact_right_mm[] (wheel profile y of the contact),
///       rail_contact_left_mm[], rail_contact_right_mm[] (canted rail profile y),
///       two_point_contacts: [{y_mm, side, wheel_y_mm, rail_y_mm, gap_mm}],
///       placement: {rail_offset_mm, gauge_point_mm, rail_top_mm, wheel_offset_mm} per side,
///       contact_patch: [{y_mm, side, normal_load_n, a_mm, b_mm, max_pressure_mpa, c11, c22,
///                        c23, c33, kalker_clamped}]  (only with a normal load)
///       equivalent_conicity: [{amplitude_mm, status, tan_gamma_e, wavelength_m,
///                              y_lower_mm, y_upper_mm}]  (EN 15302 kinematic method;
///                              tan_gamma_e only for status "ok" / "infinite_wavelength",
///                              wavelength_m only for "ok")
///       equivalent_conicity_regression: [{amplitude_mm, status, tan_gamma_e}] (Annex C)
///       conicity_e0_m, conicity_r0_m, input_units
///       timings_s            wall seconds per phase, set by railfreq-contact (app/run_timings.h)
///   contact_geometry.csv   one row per y (profiles mode) / y, Δr (delta_r mode)
///   equivalent_conicity.csv  amplitude_mm, tan_gamma_e, wavelength_m, status,
///                            tan_gamma_e_regression (empty fields where not defined)
///   contact_patch.csv      (with a normal load)
///   delta_r.svg, equivalent_conicity.svg, and in profiles mode contact_angles.svg,
///   roll_angle.svg, contact_points.svg (contact positions on the wheels and rails vs y).
/// CSV: RFC 4180, '\n', header line with units, numbers in shortest round-trip form.
#include <filesystem>
#include <optional>
#include <ostream>
#include <string>
#include <vector>

#include "railfreq/contact/contact_geometry.h"
#include "railfreq/contact/creep_coefficients.h"
#include "railfreq/contact/delta_r_function.h"
#include "railfreq/contact/equivalent_conicity.h"
#include "railfreq/core/atomic_output.h"
#include "railfreq/report/results.h"

namespace railfreq::studies {

struct ContactRunInputs {
  std::string title;
  /// Profiles mode: the wheelset and track, the lateral grid and the search options.
  std::optional<contact::WheelsetTrackSetup> setup;
  std::vector<double> y_m;                 ///< ascending (SymmetricGrid)
  contact::ContactSearchOptions search;
  /// Δr mode: the function itself.
  std::optional<contact::DeltaRFunction> delta_r;
  /// Both: amplitudes ŷ (> 0) and e0, r0 for the wavelength (unset: profiles mode uses
  /// ContactGeometry::HalfNominalContactDistance and the mean nominal radius; Δr mode
  /// 0.75 m and 0.46 m).
  std::vector<double> amplitudes_m;
  std::optional<double> e0_m, r0_m;
  int quadrature_panels = 2000;
  /// Hertz patch and Kalker coefficients at every contact (profiles mode): the normal force
  /// on each contact, N > 0.
  std::optional<double> normal_load_n;
  contact::KalkerCreepOptions kalker;
  /// Echoed in results.json `inputs` (SI, names with units) and printed.
  nlohmann::json inputs = nlohmann::json::object();
  nlohmann::json input_units = nlohmann::json::object();
  std::vector<std::string> notes;          ///< e.g. from the profile readers
};

struct ContactRun {
  report::Results results;
  std::vector<core::OutputFile> files;     ///< CSV and SVG files besides results.json
  std::optional<contact::ContactGeometry> geometry;
  contact::ContactTable table;
  std::optional<contact::DeltaRFunction> delta_r;
  std::vector<contact::ConicityPoint> kinematic, regression;
  double e0_m = 0.0, r0_m = 0.0;
  int patches_skipped = 0;                 ///< non-Hertzian (conformal) contacts
};

/// Runs everything and renders the output files (no I/O).
/// @throws std::invalid_argument for inconsistent inputs (no mode or both, empty grids,
///         invalid options); core::NumericalError if the contact search fails at some y.
ContactRun RunContact(const ContactRunInputs& inputs);

/// The stdout report: inputs, placement, contact table (every `print_every` rows and
/// every two-point contact), conicity table.
void PrintContactReport(std::ostream& out, const ContactRun& run, int print_every = 5);

/// Writes results.json and the files atomically into `dir` (core::WriteOutputFiles).
/// @throws std::runtime_error on I/O failure (nothing is left behind).
void WriteContactOutputs(const ContactRun& run, const std::filesystem::path& dir);

}  // namespace railfreq::studies
