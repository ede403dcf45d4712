#include "railfreq/tsc/lateral/lateral_program.h"

#include <cmath>
#include <memory>

#include <fmt/format.h>
#include <fmt/ostream.h>

#include "tsc/internal/curves.h"
#include "tsc/internal/random_track.h"
#include "tsc/internal/random_track_cards.h"
#include "railfreq/analysis/frequency_response.h"
#include "railfreq/core/numerical_error.h"
#include "railfreq/analysis/random_response.h"
#include "railfreq/deck/deck_error.h"
#include "railfreq/linearize/linearize.h"
#include "railfreq/model/linear_spring_damper.h"
#include "railfreq/model/rotational_spring_damper.h"
#include "railfreq/model/wheelset_contact.h"

namespace railfreq::tsc {

using model::Attachment;
using model::Axis;
using model::LinearSpringDamper;
using model::RotationalSpringDamper;

const std::array<LateralCoordinate, 15> kLateralCoordinates{{
    {"X1", "Leading Truck Front Axle Lateral Displacement", false},
    {"PSI1", "Leading Truck Front Axle Yaw", true},
    {"X2", "Leading Truck Body Lateral Displacement (Sway)", false},
    {"PSI2", "Leading Truck Body Yaw", true},
    {"X3", "Leading Truck Rear Axle Lateral Displacement", false},
    {"PSI3", "Leading Truck Rear Axle Yaw", true},
    {"X4", "Car Body Lateral Displacement (Sway)", false},
    {"PSI4", "Car Body Yaw", true},
    {"THETA", "Car Body Roll", true},
    {"X5", "Trailing Truck Front Axle Lateral Displacement", false},
    {"PSI5", "Trailing Truck Front Axle Yaw", true},
    {"X6", "Trailing Truck Body Lateral Displacement (Sway)", false},
    {"PSI6", "Trailing Truck Body Yaw", true},
    {"X7", "Trailing Truck Rear Axle Lateral Displacement", false},
    {"PSI7", "Trailing Truck Rear Axle Yaw", true},
}};

namespace {

constexpr double kGeometryTol = 1e-3;

deck::SourceLocation Where(const LateralInputs& in, const std::string& card) {
  const deck::InputValue* v = in.echo.Find(card);
  if (v != nullptr && !v->where.file.empty()) return v->where;
  return {in.deck_file, 1, 1};
}

Eigen::Vector3d Lateral(double k) { return {0.0, k, 0.0}; }
Eigen::Vector3d Vertical(double k) { return {0.0, 0.0, k}; }

}  // namespace

LateralModel BuildLateralModel(const LateralInputs& in, LateralTrackInputs track_inputs) {
  const double ll = in.body_length_m, d = in.truck_inset_m, wb = in.truck_centres_m;
  if (std::abs((ll - 2 * d) - wb) > kGeometryTol * ll) {
    throw deck::DeckError(Where(in, "W"), "W", "",
                          fmt::format("truck centres are LL − 2D = {:.6g} m apart but W = {:.6g} m",
                                      ll - 2 * d, wb));
  }
  LateralModel lm;
  model::Vehicle& v = lm.vehicle;
  const bool cross = in.iopt == 2;
  const bool both = track_inputs == LateralTrackInputs::kAlignmentAndCrossLevel;
  const bool with_alignment = both || !cross, with_cross = both || cross;
  const double hl = 0.5 * in.axle_spacing_m, b = 0.5 * in.secondary_spacing_m;
  const double e = in.body_cg_above_secondary_m, e2 = in.secondary_above_truck_cg_m;

  const int car = v.AddRigidBody("car", in.body_mass_kg,
                                 {in.body_roll_inertia, 1.0, in.body_yaw_inertia}, {0, 0, 0},
                                 {Axis::kY, Axis::kRoll, Axis::kYaw});
  lm.car = car;
  // Static vertical load per wheel: a quarter of the body and half a truck per wheelset.
  lm.static_wheel_load_n =
      in.gravity_mps2 * (in.body_mass_kg / 8 + in.truck_mass_kg / 4 + in.wheelset_mass_kg / 2);
  model::WheelsetContactParameters& contact = lm.contact;
  if (in.profile_contact) {
    const linearize::ProfileContactSettings& pc = *in.profile_contact;
    linearize::QuasiLinearContactOptions o;
    o.method = pc.method;
    o.amplitude_m = pc.amplitude_m;
    o.vertical_wheel_load_n = lm.static_wheel_load_n;
    o.kalker.kalker_factor = pc.kalker_factor;
    lm.quasi_linear = linearize::QuasiLineariseContact(contact::ContactGeometry(pc.setup), o);
    if (lm.quasi_linear->status != core::SolveStatus::kSuccess) {
      throw core::NumericalError(lm.quasi_linear->status, lm.quasi_linear->message);
    }
    contact = lm.quasi_linear->parameters;
    // The report's equations 6-1…6-4 have no contact-angle spin (issue 20: kept as they are).
    contact.contact_angle_spin_slope_per_m2 = 0.0;
  } else {
    contact.rolling_radius_m = in.rolling_radius_m;
    contact.conicity = in.conicity;
    contact.contact_half_distance_m = 0.5 * in.gauge_m;
    contact.f11_n = in.longitudinal_creep_coefficient_n;
    contact.f22_n = in.lateral_creep_coefficient_n;
    contact.gravitational_stiffness_n_per_m = in.gravitational_stiffness;
  }
  contact.gravitational_yaw_stiffness_nm_per_rad = in.gravitational_yaw_stiffness;
  contact.spin_inertia_kg_m2 = in.spin_inertia;

  int truck_body[2];
  for (int t = 0; t < 2; ++t) {
    const double x_t = t == 0 ? 0.5 * wb : -0.5 * wb;
    const std::string tn = fmt::format("truck{}", t + 1);
    truck_body[t] = v.AddRigidBody(tn, in.truck_mass_kg, {1.0, 1.0, in.truck_yaw_inertia},
                                   {x_t, 0, -e - e2}, {Axis::kY, Axis::kYaw});
    if (with_cross) {
      lm.truck_input[t] = v.AddTrackInput(tn + ".cross_level", x_t, Axis::kRoll);
      v.PrescribeAxis(truck_body[t], Axis::kRoll, lm.truck_input[t]);
      lm.cross_level_inputs.push_back(lm.truck_input[t]);
    }
    for (int a = 0; a < 2; ++a) {
      const int w = 2 * t + a;
      const double r = a == 0 ? hl : -hl;
      const std::string wn = fmt::format("wheelset{}", w + 1);
      lm.wheelset[w] = v.AddRigidBody(wn, in.wheelset_mass_kg, {1.0, 1.0, in.wheelset_yaw_inertia},
                                      {x_t + r, 0, 0}, {Axis::kY, Axis::kYaw});
      const int alignment =
          with_alignment ? v.AddTrackInput(wn + ".alignment", x_t + r, Axis::kY) : -1;
      const int cross_level =
          with_cross ? v.AddTrackInput(wn + ".cross_level", x_t + r, Axis::kRoll) : -1;
      if (with_alignment) lm.alignment_inputs.push_back(alignment);
      if (with_cross) lm.cross_level_inputs.push_back(cross_level);
      lm.wheelset_input[w] = cross ? cross_level : alignment;
      if (with_cross) v.PrescribeAxis(lm.wheelset[w], Axis::kRoll, cross_level);
      // Primary lateral (k1, c1) at the truck frame's centre height, primary yaw (k2, c2).
      v.AddElement(std::make_shared<LinearSpringDamper>(
          wn + ".primary_lateral", Attachment::BodyPoint(truck_body[t], {r, 0, 0}),
          Attachment::BodyPoint(lm.wheelset[w], {0, 0, 0}), Lateral(in.axle_lateral_stiffness),
          Lateral(in.axle_lateral_damping)));
      v.AddElement(std::make_shared<RotationalSpringDamper>(RotationalSpringDamper::Yaw(
          wn + ".primary_yaw", truck_body[t], lm.wheelset[w], in.axle_yaw_stiffness,
          in.axle_yaw_damping)));
      v.AddElement(std::make_shared<model::WheelsetContact>(
          wn + ".contact", lm.wheelset[w], alignment, cross_level, contact));
    }
    // Secondary: lateral (k3, c3) between the car at E below its centre of mass and the
    // truck at E2 above its centre; yaw (k4, c4); vertical springs (k6, c6) at ±B.
    v.AddElement(std::make_shared<LinearSpringDamper>(
        tn + ".secondary_lateral", Attachment::BodyPoint(truck_body[t], {0, 0, e2}),
        Attachment::BodyPoint(car, {x_t, 0, -e}), Lateral(in.truck_lateral_stiffness),
        Lateral(in.truck_lateral_damping)));
    v.AddElement(std::make_shared<RotationalSpringDamper>(RotationalSpringDamper::Yaw(
        tn + ".secondary_yaw", truck_body[t], car, in.truck_yaw_stiffness, in.truck_yaw_damping)));
    for (double side : {b, -b}) {
      v.AddElement(std::make_shared<LinearSpringDamper>(
          fmt::format("{}.secondary_vertical_{}", tn, side > 0 ? "left" : "right"),
          Attachment::BodyPoint(truck_body[t], {0, side, e2}),
          Attachment::BodyPoint(car, {x_t, side, -e}), Vertical(in.secondary_vertical_stiffness),
          Vertical(in.secondary_vertical_damping)));
    }
  }
  // Table 6-2 order.
  auto set = [&](int j, int body, Axis axis, double sign) {
    lm.dof[j] = v.BodyDof(body, axis);
    lm.sign[j] = sign;
  };
  set(0, lm.wheelset[0], Axis::kY, 1);
  set(1, lm.wheelset[0], Axis::kYaw, 1);
  set(2, truck_body[0], Axis::kY, 1);
  set(3, truck_body[0], Axis::kYaw, 1);
  set(4, lm.wheelset[1], Axis::kY, 1);
  set(5, lm.wheelset[1], Axis::kYaw, 1);
  set(6, car, Axis::kY, 1);
  set(7, car, Axis::kYaw, 1);
  set(8, car, Axis::kRoll, -1);
  set(9, lm.wheelset[2], Axis::kY, 1);
  set(10, lm.wheelset[2], Axis::kYaw, 1);
  set(11, truck_body[1], Axis::kY, 1);
  set(12, truck_body[1], Axis::kYaw, 1);
  set(13, lm.wheelset[3], Axis::kY, 1);
  set(14, lm.wheelset[3], Axis::kYaw, 1);
  lm.report_transform = Eigen::MatrixXd::Zero(15, v.num_dofs());
  for (int j = 0; j < 15; ++j) lm.report_transform(j, lm.dof[j]) = lm.sign[j];
  return lm;
}

namespace {

// PSD card (random track response, after TSC RAILPL): alignment and cross-level random track, two uncorrelated components,
// on a model with both kinds of input (the deck's IOPT model has one kind only).
void AddLateralRandomResponse(const LateralInputs& in, report::Results* res) {
  const std::vector<psd::TrackSpectrum> spectra =
      internal::CardSpectra(in.random_track, in.deck_file);
  const LateralModel lm = BuildLateralModel(in, LateralTrackInputs::kAlignmentAndCrossLevel);
  linearize::LinearizeOptions options;
  options.speed_mps = in.speed_mps;
  const linearize::LinearSystem system = linearize::Linearize(lm.vehicle, options);
  // Components: S_y = Σ_c |H a_c|² S_c, gain 1 on every input of the component's kind:
  // alignment y (m, half-sum) and cross-level roll about +x (rad) = (z_L − z_R)/(2b), the
  // spectrum's angle (its sign is irrelevant to a PSD).
  std::vector<analysis::RandomComponent> components;
  for (size_t c = 0; c < spectra.size(); ++c) {
    const bool alignment = in.random_track.components[c] == psd::Irregularity::kAlignment;
    Eigen::VectorXd gains = Eigen::VectorXd::Zero(system.num_inputs());
    for (int j : alignment ? lm.alignment_inputs : lm.cross_level_inputs) gains[j] = 1.0;
    const psd::TrackSpectrum& s = spectra[c];
    components.push_back({psd::ToString(s.component()), gains,
                          [&s, &in](double f) { return s.Temporal(f, in.speed_mps); }});
  }
  // Car body lateral acceleration at the centre of mass height (the level of X4): at the
  // centre y, over truck t y + x_t ψ (x_t = ±W/2), from the model's kinematics.
  const double x_t = 0.5 * in.truck_centres_m;
  struct Point {
    std::string name, tag;
    double x;
  };
  const std::vector<Point> points = {
      {"lateral acceleration, car body centre", "centre", 0.0},
      {"lateral acceleration, car body over truck 1", "truck1", x_t},
      {"lateral acceleration, car body over truck 2", "truck2", -x_t}};
  std::vector<analysis::RandomOutput> outputs;
  for (const Point& p : points) {
    outputs.push_back(
        {{p.tag, lm.vehicle.Kinematics(Attachment::BodyPoint(lm.car, {p.x, 0, 0})).Jq.row(1), {}},
         2});
  }
  const std::vector<double>& f = in.frequencies_hz;
  const analysis::RandomResponse r =
      analysis::SolveRandomResponse(system, outputs, f, components, in.speed_mps);
  if (!r.ok()) throw core::NumericalError(r.status, "LATERAL random response: " + r.message);
  std::vector<internal::RandomQuantity> quantities;
  for (size_t i = 0; i < points.size(); ++i) {
    std::vector<double> g(f.size());   // (a row of the column-major matrix is strided)
    for (size_t k = 0; k < f.size(); ++k) {
      g[k] = r.psd(static_cast<Eigen::Index>(i), static_cast<Eigen::Index>(k));
    }
    quantities.push_back({points[i].name, points[i].tag + "_lateral_acceleration", "m/s^2",
                          "psd_car_body_lateral_acceleration", g,
                          internal::RideDirection::kLateral});
  }
  internal::RandomRun run = internal::MakeRandomRun(in.random_track, in.speed_mps, f);
  for (const psd::TrackSpectrum& s : spectra) run.spectra.push_back(s.description());
  run.notes = {
      "inputs: alignment at the four wheelsets and cross-level at the four wheelsets and the two "
      "truck centres (the trucks' roll follows the track), both at once whatever IOPT says, "
      "each input delayed by its distance behind the leading wheelset over V",
      "car body points at the car body centre-of-mass height (the level of X4): centre, and "
      "over the truck centres x = +-W/2 (y + x psi)"};
  for (psd::Irregularity c : in.random_track.omitted) {
    run.notes.push_back(std::string("the spec names one component only: ") + psd::ToString(c) +
                        " is not applied");
  }
  internal::AddRandomResponse(run, quantities, res);
}

}  // namespace

LateralRun RunLateral(const LateralInputs& in) {
  LateralRun run;
  run.model = BuildLateralModel(in);
  const LateralModel& lm = run.model;
  report::Results& res = run.results;
  internal::StartResults("LATERAL", in.title, in.echo, &res);
  res.warnings = in.warnings;
  const bool cross = in.iopt == 2;
  const std::vector<double>& f = in.frequencies_hz;
  res.frequencies_hz = f;
  std::vector<double> wavelength(f.size());
  for (size_t i = 0; i < f.size(); ++i) wavelength[i] = in.speed_mps / f[i];
  res.extra["wavelength_m"] = wavelength;
  res.extra["speed_mps"] = in.speed_mps;
  res.extra["static_wheel_load_n"] = lm.static_wheel_load_n;
  {
    const model::WheelsetContactParameters& c = lm.contact;
    nlohmann::json j = {{"source", lm.quasi_linear ? "profiles" : "deck"},
                        {"rolling_radius_m", c.rolling_radius_m},
                        {"conicity", c.conicity},
                        {"contact_half_distance_m", c.contact_half_distance_m},
                        {"f11_n", c.f11_n},
                        {"f22_n", c.f22_n},
                        {"f23_nm", c.f23_nm},
                        {"f33_nm2", c.f33_nm2},
                        {"gravitational_stiffness_n_per_m", c.gravitational_stiffness_n_per_m},
                        {"gravitational_yaw_stiffness_nm_per_rad",
                         c.gravitational_yaw_stiffness_nm_per_rad}};
    if (lm.quasi_linear) {
      j["linearisation"] = lm.quasi_linear->description;
      j["hertz_a_m"] = {lm.quasi_linear->patch[0].a_m, lm.quasi_linear->patch[1].a_m};
      j["hertz_b_m"] = {lm.quasi_linear->patch[0].b_m, lm.quasi_linear->patch[1].b_m};
    }
    res.extra["wheel_rail_contact"] = j;
  }

  linearize::LinearizeOptions options;
  options.speed_mps = in.speed_mps;
  run.system = linearize::Linearize(lm.vehicle, options);
  run.modes = analysis::ComputeModes(run.system);
  if (!run.modes.ok()) {
    throw core::NumericalError(run.modes.status, "LATERAL: " + run.modes.message);
  }
  internal::AppendModes(run.system, run.modes, std::nullopt, &res);
  bool stable = true;
  for (const auto& m : run.modes.modes) stable = stable && m.eigenvalue.real() < 0.0;
  res.extra["linearly_stable_at_V"] = stable;

  // Unit input: alignment δ0 = 1 m at every wheelset (IOPT 1), or cross-level
  // θ0 = 1 rad in the report's sign, i.e. roll about +x of −1 (IOPT 2).
  const double input_sign = cross ? -1.0 : 1.0;
  const auto response = analysis::SolveFrequencyResponse(run.system, f, [&](double fr) {
    return Eigen::VectorXcd(input_sign * analysis::TrackInputPhasors(run.system, fr, in.speed_mps));
  });
  if (!response.ok()) throw core::NumericalError(response.status, "LATERAL: " + response.message);

  // Report coordinates: wheelset lateral relative to the rails for IOPT 2,
  // y_rel = y + r0 θ_x (θ_x = roll of the track about +x at the wheelset).
  const int n = run.system.num_dofs(), m = run.system.num_inputs();
  run.q_report.resize(15, static_cast<Eigen::Index>(f.size()));
  const double half_gauge = lm.contact.contact_half_distance_m;
  for (int j = 0; j < 15; ++j) {
    linearize::OutputMap out{kLateralCoordinates[j].symbol, Eigen::RowVectorXd::Zero(n),
                            Eigen::RowVectorXd::Zero(m)};
    out.Cq[lm.dof[j]] = lm.sign[j];
    const bool wheelset_lateral = (j == 0 || j == 4 || j == 9 || j == 13);
    if (cross && wheelset_lateral) {
      const int w = j == 0 ? 0 : j == 4 ? 1 : j == 9 ? 2 : 3;
      out.Du[lm.wheelset_input[w]] = lm.contact.rolling_radius_m;
    }
    Eigen::VectorXcd y = response.Output(out);
    // Normalisation (§6.4): per δ0 (IOPT 1); per 2ℓθ0 for lateral and per θ0 for angular
    // coordinates (IOPT 2).
    if (cross && !kLateralCoordinates[j].angular) y /= 2.0 * half_gauge;
    run.q_report.row(j) = y.transpose();
  }
  const std::string kind = cross ? "Crosslevel" : "Alignment";
  const std::vector<double> ones = internal::Ones(f.size());
  const std::vector<double> acc_g = internal::AccelerationScale(f, in.gravity_mps2);
  std::vector<double> acc_rad(f.size());
  for (size_t i = 0; i < f.size(); ++i) acc_rad[i] = std::pow(2 * M_PI * f[i], 2);
  for (int j = 0; j < 15; ++j) {
    const LateralCoordinate& c = kLateralCoordinates[j];
    const std::string sym = c.symbol;
    std::string stem = sym;
    for (char& ch : stem) ch = static_cast<char>(std::tolower(static_cast<unsigned char>(ch)));
    // Figures 6-3…6-6 are X4, THETA, X1, PSI1 under cross-level input.
    std::string fig = "lateral_" + stem;
    if (cross && sym == "X4") fig = "fig6-3_" + stem;
    if (cross && sym == "THETA") fig = "fig6-4_" + stem;
    if (cross && sym == "X1") fig = "fig6-5_" + stem;
    if (cross && sym == "PSI1") fig = "fig6-6_" + stem;
    const std::string per = cross ? (c.angular ? "theta0" : "2l*theta0") : "delta0";
    const std::string disp_unit = c.angular ? (cross ? "1" : "rad/m") : "1";
    res.responses.push_back(internal::MakeCurve(
        "displacement", in.dtag[j] >= 2 ? fig : "",
        fmt::format("{} Perturbation Response of {}", kind, c.description),
        fmt::format("{}/{}", sym, per), disp_unit, std::nullopt, run.q_report.row(j).transpose(),
        ones));
    if (in.atag[j] >= 1) {
      const std::string acc_unit = c.angular ? (cross ? "rad/s^2" : "rad/s^2/m") : "g/m";
      res.responses.push_back(internal::MakeCurve(
          "acceleration", in.atag[j] >= 2 ? fig + "_acceleration" : "",
          fmt::format("{} Perturbation Acceleration Response of {}", kind, c.description),
          fmt::format("{}''/{}", sym, per), acc_unit, std::nullopt,
          run.q_report.row(j).transpose(), c.angular ? acc_rad : acc_g));
    }
  }
  if (in.random_track.enabled()) AddLateralRandomResponse(in, &res);
  return run;
}

void PrintLateralReport(std::ostream& out, const LateralInputs& in, const LateralRun& run) {
  fmt::print(out, "PROGRAM LATERAL — 15-DOF lateral model (rigid car body, two trucks, four "
                  "wheelsets with creep) under {} (TSC report §6)\n",
             in.iopt == 1 ? "track alignment (IOPT 1)" : "cross-level (IOPT 2)");
  if (!in.title.empty()) fmt::print(out, "TITLE: {}\n", in.title);
  fmt::print(out, "DECK:  {}\n\nINPUT VALUES\n", in.deck_file);
  internal::PrintEcho(out, in.echo);
  const model::WheelsetContactParameters& c = run.model.contact;
  fmt::print(out, "\nWheel-rail contact ({}): r0 = {:.5g} m, conicity = {:.5g}, l = {:.5g} m, "
                  "f11 = {:.5g} N, f22 = {:.5g} N, f23 = {:.5g} N m, f33 = {:.5g} N m^2, "
                  "KG = {:.5g} N/m, KA = {:.5g} N m/rad; static wheel load Q = {:.5g} N\n",
             run.model.quasi_linear ? run.model.quasi_linear->description : "given by the deck",
             c.rolling_radius_m, c.conicity, c.contact_half_distance_m, c.f11_n, c.f22_n,
             c.f23_nm, c.f33_nm2, c.gravitational_stiffness_n_per_m,
             c.gravitational_yaw_stiffness_nm_per_rad, run.model.static_wheel_load_n);
  std::vector<std::string> names;
  for (const auto& c : kLateralCoordinates) names.push_back(c.symbol);
  const Eigen::MatrixXd& t = run.model.report_transform;
  internal::PrintMatrix(out, "MASS MATRIX [M] (report coordinates, SI)", t * run.system.M * t.transpose(), names);
  internal::PrintMatrix(out, "DAMPING MATRIX [C] (augmented)", t * run.system.C * t.transpose(), names);
  internal::PrintMatrix(out, "STIFFNESS MATRIX [K] (augmented)", t * run.system.K * t.transpose(), names);
  fmt::print(out, "\nComplex eigenvalues at V = {:.4f} m/s ({:.3f} mph):\n", in.speed_mps,
             in.speed_mps / 0.44704);
  fmt::print(out, "  {:>4} {:>14} {:>14} {:>12} {:>12}  {}\n", "MODE", "RE (1/S)", "IM (1/S)",
             "FREQ (HZ)", "DAMPING", "DOMINANT MOTION");
  int k = 1;
  for (const auto& m : run.modes.modes) {
    fmt::print(out, "  {:>4} {:>14.5f} {:>14.5f} {:>12.5f} {:>12.5f}  {}\n", k++,
               m.eigenvalue.real(), m.eigenvalue.imag(), m.damped_frequency_hz, m.damping_ratio,
               internal::ModeLabel(run.system, m));
  }
  const auto& r = run.results;
  std::vector<const report::ResponseCurve*> printed;
  for (const auto& c : r.responses) {
    for (int j = 0; j < 15; ++j) {
      const std::string sym = kLateralCoordinates[j].symbol;
      const bool is_acc = c.family == "acceleration";
      if (c.variable.rfind(sym + (is_acc ? "''/" : "/"), 0) == 0 &&
          (is_acc ? in.atag[j] : in.dtag[j]) >= 1) {
        printed.push_back(&c);
      }
    }
  }
  std::vector<std::string> symbols;
  for (int j = 0; j < 15; ++j) symbols.push_back(kLateralCoordinates[j].symbol);
  internal::PrintResponseTable(out, r.frequencies_hz, printed, false, {}, [&](size_t i) {
    if (in.print) {
      internal::PrintSolutionVector(out, "SOLUTION VECTOR", symbols, run.q_report,
                                    static_cast<Eigen::Index>(i));
    }
  });
  internal::PrintRandomResponse(out, run.results);
}

}  // namespace railfreq::tsc
