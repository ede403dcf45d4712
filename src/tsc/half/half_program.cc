#include "railfreq/tsc/half/half_program.h"

#include <algorithm>
#include <cmath>
#include <complex>
#include <memory>
#include <optional>
#include <stdexcept>

#include <fmt/format.h>
#include <fmt/ostream.h>

#include "tsc/internal/curves.h"
#include "tsc/internal/random_track.h"
#include "tsc/internal/random_track_cards.h"
#include "railfreq/analysis/dof_reduction.h"
#include "railfreq/core/numerical_error.h"
#include "railfreq/linearize/linearize.h"
#include "railfreq/model/equalizer_spring_damper.h"
#include "railfreq/model/linear_spring_damper.h"
#include "railfreq/track/beam_on_foundation.h"
#include "railfreq/track/discrete_rail_model.h"

namespace railfreq::tsc {

using model::Attachment;
using model::Axis;
using Complex = std::complex<double>;

HalfModel BuildHalfModel(const HalfInputs& in) {
  HalfModel hm;
  model::Vehicle& v = hm.vehicle;
  const double half_l = 0.5 * in.wheelbase_m;
  const bool full = in.full_car;
  const double body_mass = full ? 2.0 * in.half_body_mass_kg : in.half_body_mass_kg;
  const double pitch_inertia =
      full ? body_mass * in.body_radius_of_gyration_m * in.body_radius_of_gyration_m : 1.0;
  const int body = v.AddRigidBody(full ? "car" : "body", body_mass, {1, pitch_inertia, 1}, {0, 0, 2.0},
                                  full ? std::vector<Axis>{Axis::kZ, Axis::kPitch}
                                       : std::vector<Axis>{Axis::kZ});
  hm.body = v.BodyDof(body, Axis::kZ);
  if (full) hm.pitch = v.BodyDof(body, Axis::kPitch);
  // Eq. 7-6: β = C1 / (2 sqrt(K1 M1)), M1 the half car body over one truck.
  hm.secondary_damping_ns_per_m =
      2.0 * in.vehicle_damping_ratio * std::sqrt(in.secondary_stiffness_n_per_m * in.half_body_mass_kg);
  const std::vector<double> truck_x =
      full ? std::vector<double>{0.5 * in.truck_centres_m, -0.5 * in.truck_centres_m}
           : std::vector<double>{0.0};
  for (size_t t = 0; t < truck_x.size(); ++t) {
    const std::string tn = full ? fmt::format("truck{}", t + 1) : std::string("truck");
    const int truck = v.AddRigidBody(tn, in.truck_mass_kg, {1, 1, 1}, {truck_x[t], 0, 0.8}, {Axis::kZ});
    hm.trucks.push_back(v.BodyDof(truck, Axis::kZ));
    std::vector<Attachment> ends;
    for (int e = 0; e < 2; ++e) {
      const double x = truck_x[t] + (e == 0 ? half_l : -half_l);
      const std::string wn = full ? fmt::format("wheelset{}", 2 * t + e + 1)
                                  : std::string(e == 0 ? "wheelset_front" : "wheelset_rear");
      const int w = v.AddRigidBody(wn, in.wheelset_mass_kg, {1, 1, 1}, {x, 0, 0.45}, {Axis::kZ});
      hm.wheels.push_back(v.BodyDof(w, Axis::kZ));
      hm.wheel_x_m.push_back(x);
      ends.push_back(Attachment::BodyPoint(w, {0, 0, 0}));
    }
    v.AddElement(std::make_shared<model::LinearSpringDamper>(model::LinearSpringDamper::Vertical(
        tn + ".secondary", Attachment::BodyPoint(truck, {0, 0, 0}),
        Attachment::BodyPoint(body, {truck_x[t], 0, 0}), in.secondary_stiffness_n_per_m,
        hm.secondary_damping_ns_per_m)));
    v.AddElement(std::make_shared<model::EqualizerSpringDamper>(
        tn + ".primary_equalizer", Attachment::BodyPoint(truck, {0, 0, 0}), ends,
        std::vector<double>{0.5, 0.5}, Axis::kZ, in.primary_stiffness_n_per_m, 0.0));
  }
  hm.track.foundation_stiffness_n_per_m2 = in.foundation_stiffness_n_per_m2;
  hm.track.mass_per_length_kg_per_m =
      track::TscTrackMassPerLength(in.rail_mass_per_length_kg_per_m, in.tie_mass_kg, in.tie_spacing_m);
  hm.track.bending_stiffness_n_m2 = in.youngs_modulus_pa * in.rail_area_moment_m4;
  hm.track.damping_ratio = in.track_damping_ratio;
  return hm;
}

namespace {

using internal::MakeCurve;

double Speed(const HalfInputs& in, double f_hz) {
  return in.constant_speed ? in.speed_mps : in.wavelength_m * f_hz;
}

// PSD card (random track response, after TSC RAILPL): the coupled responses per unit v0 already meet the irregularity with
// the wheel delays (v̂_j = e^{−iω(x_lead − x_j)/V}), so for the vertical spectrum S_t,
//   S_y = |H_y|² S_t,  S_ÿ = (2πf)⁴ |H_y|² S_t,
// for y1…y4 (or the full car's points), F_j (N) and δ_j (m).
void AddHalfRandomResponse(const HalfInputs& in, const HalfRun& run, report::Results* res) {
  const psd::TrackSpectrum s = internal::CardSpectra(in.random_track, in.deck_file).at(0);
  const HalfModel& hm = run.model;
  const std::vector<double>& f = in.frequencies_hz;
  const Eigen::MatrixXcd& q = run.response.vehicle.q;
  struct Item {
    std::string name, tag;
    Eigen::VectorXcd h;
    bool car_body;
  };
  std::vector<Item> items;
  if (!in.full_car) {
    items = {{"half car body y1", "y1", q.row(hm.body).transpose(), true},
             {"truck y2", "y2", q.row(hm.trucks[0]).transpose(), false},
             {"front wheelset y3", "y3", q.row(hm.wheels[0]).transpose(), false},
             {"rear wheelset y4", "y4", q.row(hm.wheels[1]).transpose(), false}};
  } else {
    const double a = 0.5 * in.truck_centres_m;
    items = {{"car body centre", "centre", q.row(hm.body).transpose(), true},
             {"car body over truck 1", "over_truck1",
              (q.row(hm.body) - a * q.row(hm.pitch)).transpose(), true},
             {"car body over truck 2", "over_truck2",
              (q.row(hm.body) + a * q.row(hm.pitch)).transpose(), true}};
    for (size_t t = 0; t < hm.trucks.size(); ++t) {
      items.push_back({fmt::format("truck {}", t + 1), fmt::format("truck{}", t + 1),
                       q.row(hm.trucks[t]).transpose(), false});
    }
    for (size_t w = 0; w < hm.wheels.size(); ++w) {
      items.push_back({fmt::format("wheelset {}", w + 1), fmt::format("wheelset{}", w + 1),
                       q.row(hm.wheels[w]).transpose(), false});
    }
  }
  std::vector<double> st(f.size()), w4(f.size());
  for (size_t k = 0; k < f.size(); ++k) {
    st[k] = s.Temporal(f[k], in.speed_mps);
    w4[k] = std::pow(2.0 * M_PI * f[k], 4);
  }
  auto psd_of = [&](const Eigen::VectorXcd& h, bool acceleration) {
    std::vector<double> g(f.size());
    for (size_t k = 0; k < f.size(); ++k) g[k] = (acceleration ? w4[k] : 1.0) * std::norm(h[k]) * st[k];
    return g;
  };
  std::vector<internal::RandomQuantity> quantities;
  for (const Item& it : items) {
    quantities.push_back({"vertical acceleration, " + it.name, it.tag + "_acceleration", "m/s^2",
                          "psd_vehicle_acceleration", psd_of(it.h, true),
                          it.car_body ? internal::RideDirection::kVertical
                                      : internal::RideDirection::kNone});
  }
  for (const Item& it : items) {
    quantities.push_back({"vertical displacement, " + it.name, it.tag + "_displacement", "m",
                          "psd_vehicle_displacement", psd_of(it.h, false),
                          internal::RideDirection::kNone});
  }
  const int nc = static_cast<int>(hm.wheels.size());
  for (int j = 0; j < nc; ++j) {
    quantities.push_back({fmt::format("wheel-rail force F{} (wheelset)", j + 1),
                          fmt::format("force{}", j + 1), "N", "psd_wheel_rail_force",
                          psd_of(run.response.force.row(j).transpose(), false),
                          internal::RideDirection::kNone});
  }
  for (int j = 0; j < nc; ++j) {
    quantities.push_back({fmt::format("rail deflection delta{}", j + 1),
                          fmt::format("deflection{}", j + 1), "m", "psd_rail_deflection",
                          psd_of(run.response.deflection.row(j).transpose(), false),
                          internal::RideDirection::kNone});
  }
  internal::RandomRun rr = internal::MakeRandomRun(in.random_track, in.speed_mps, f);
  rr.spectra = {s.description()};
  rr.notes = {
      "input: the vertical spectrum (half-sum, the same irregularity under both rails) under "
      "every wheelset, delayed by its distance behind the leading wheelset over V",
      "F: dynamic wheel-rail force per wheelset (both wheels); delta: deflection of one rail "
      "under the wheel (as HALF's deterministic output)",
      "displacement rms: dominated by the longest wavelengths of the band, V/f_low; it "
      "depends on the run's lowest frequency",
      in.full_car ? "ride points: car body centre and over each truck centre"
                  : "ride point: the half car body y1 (over the truck centre; HALF has no other "
                    "car body point)"};
  internal::AddRandomResponse(rr, quantities, res);
}

// The report's curves (figs 7-3 to 7-6), track description, modes and random response.
void AddHalfResults(const HalfInputs& in, const HalfRun& run, const linearize::LinearSystem& rigid,
                    const track::DiscreteRailModel* fe, report::Results* res_out) {
  report::Results& res = *res_out;
  const HalfModel& hm = run.model;
  const std::vector<double>& f = in.frequencies_hz;
  const int nc = static_cast<int>(hm.wheels.size());
  const double l = in.wheelbase_m;
  internal::StartResults("HALF", in.title, in.echo, &res);
  res.warnings = in.warnings;
  res.frequencies_hz = f;
  std::vector<double> speed, wavelength;
  for (double fk : f) {
    speed.push_back(Speed(in, fk));
    wavelength.push_back(Speed(in, fk) / fk);
  }
  res.extra["speed_mps"] = speed;
  res.extra["wavelength_m"] = wavelength;
  const track::TscTrack& t = hm.track;
  if (in.track_model == 1) {
    res.extra["track"] = {
        {"model", "continuous foundation (TSC)"},
        {"foundation_stiffness_n_per_m2", t.foundation_stiffness_n_per_m2},
        {"mass_per_length_kg_per_m", t.mass_per_length_kg_per_m},
        {"bending_stiffness_n_m2", t.bending_stiffness_n_m2},
        {"damping_ratio", t.damping_ratio},
        {"natural_frequency_hz", std::sqrt(t.foundation_stiffness_n_per_m2 / t.mass_per_length_kg_per_m) / (2 * M_PI)},
        {"static_point_compliance_m_per_n", std::real(track::ExactTrackCompliance(t, 0.0, l).g11)},
        {"closed_form_max_relative_difference", run.closed_form_max_relative_difference}};
  } else {
    res.extra["track"] = {{"model", "discrete supports (finite elements)"},
                          {"rail_mass_per_length_kg_per_m", in.rail_mass_per_length_kg_per_m},
                          {"bending_stiffness_n_m2", t.bending_stiffness_n_m2},
                          {"sleeper_mass_per_rail_kg", 0.5 * in.tie_mass_kg},
                          {"support_spacing_m", in.tie_spacing_m},
                          {"pad_stiffness_n_per_m", in.pad_stiffness_n_per_m},
                          {"ballast_stiffness_n_per_m", in.ballast_stiffness_n_per_m},
                          {"fe_dofs", fe->num_dofs()}};
  }
  res.extra["secondary_damping_ns_per_m"] = hm.secondary_damping_ns_per_m;
  res.extra["full_car"] = in.full_car;
  const std::vector<double> one = internal::Ones(f.size());
  const Eigen::MatrixXcd& q = run.response.vehicle.q;
  const char* disp_fig = "fig7-3_displacement_amplitude_ratio";
  const char* disp_title = "Car Body, Truck, and Wheel Displacement Amplitude Ratio";
  auto disp = [&](const std::string& var, const Eigen::VectorXcd& values) {
    res.responses.push_back(internal::MakeCurve("displacement", disp_fig, disp_title, var, "1", std::nullopt, values, one));
  };
  const char* force_fig = "fig7-4_wheel_rail_force";
  const char* defl_fig = "fig7-5_track_deflection";
  if (!in.full_car) {
    disp("y1/v0 half car body", q.row(hm.body).transpose());
    disp("y2/v0 truck", q.row(hm.trucks[0]).transpose());
    disp("y3/v0 front wheelset", q.row(hm.wheels[0]).transpose());
    disp("y4/v0 rear wheelset", q.row(hm.wheels[1]).transpose());
  } else {
    const double a = 0.5 * in.truck_centres_m;
    disp("z/v0 car body centre", q.row(hm.body).transpose());
    disp("z/v0 car body over truck 1", (q.row(hm.body) - a * q.row(hm.pitch)).transpose());
    disp("z/v0 car body over truck 2", (q.row(hm.body) + a * q.row(hm.pitch)).transpose());
    for (size_t t = 0; t < hm.trucks.size(); ++t) {
      disp(fmt::format("z/v0 truck {}", t + 1), q.row(hm.trucks[t]).transpose());
    }
    for (size_t w = 0; w < hm.wheels.size(); ++w) {
      disp(fmt::format("z/v0 wheelset {}", w + 1), q.row(hm.wheels[w]).transpose());
    }
  }
  for (int j = 0; j < nc; ++j) {
    const std::string who = in.full_car ? fmt::format("wheelset {}", j + 1)
                                        : std::string(j == 0 ? "front wheelset" : "rear wheelset");
    res.responses.push_back(internal::MakeCurve("force", force_fig, "Wheel-Rail Forces Produced by Unit Track Irregularity",
                                      fmt::format("F{}/v0 {}", j + 1, who), "N/m", std::nullopt,
                                      run.response.force.row(j).transpose(), one));
  }
  for (int j = 0; j < nc; ++j) {
    const std::string who = in.full_car ? fmt::format("wheelset {}", j + 1)
                                        : std::string(j == 0 ? "front wheel" : "rear wheel");
    res.responses.push_back(internal::MakeCurve("deflection", defl_fig, "Track Deflection Amplitude Ratio",
                                      fmt::format("delta{}/v0 {}", j + 1, who), "1", std::nullopt,
                                      run.response.deflection.row(j).transpose(), one));
  }
  Eigen::VectorXcd g11(f.size()), g12(f.size());
  for (size_t k = 0; k < f.size(); ++k) {
    g11[k] = run.compliance[k].g11;
    g12[k] = run.compliance[k].g12;
  }
  const char* g_fig = "fig7-6_track_compliance";
  res.responses.push_back(internal::MakeCurve("compliance", g_fig, "Track Compliance Function", "G11", "m/N", std::nullopt, g11, one));
  res.responses.push_back(internal::MakeCurve("compliance", g_fig, "Track Compliance Function", "G12", "m/N", std::nullopt, g12, one));
  internal::AppendModes(rigid, run.rigid_track_modes, std::nullopt, &res);
  if (in.random_track.enabled()) AddHalfRandomResponse(in, run, &res);
}

}  // namespace

HalfRun RunHalf(const HalfInputs& in) {
  HalfRun run;
  run.model = BuildHalfModel(in);
  const HalfModel& hm = run.model;
  const std::vector<double>& f = in.frequencies_hz;
  const int nc = static_cast<int>(hm.wheels.size());
  // The vehicle alone (no speed dependence): M, C, K.
  run.system = linearize::Linearize(hm.vehicle, linearize::LinearizeOptions::AtSpeed(1.0));
  const linearize::LinearSystem rigid = analysis::RemoveDofs(run.system, hm.wheels);
  run.rigid_track_modes = analysis::ComputeModes(rigid);
  analysis::TrackCoupling coupling;
  coupling.wheel_displacement = Eigen::MatrixXd::Zero(nc, run.system.num_dofs());
  for (int j = 0; j < nc; ++j) coupling.wheel_displacement(j, hm.wheels[j]) = 1.0;
  const double l = in.wheelbase_m;
  // Rail receptance between every pair of wheels, per frequency (computed once: the FE
  // track costs a band LU per frequency). Two rails in parallel under each
  // wheelset: a wheelset force F deflects each rail by α F/2, so the contacts see α/2.
  const track::RailBeam rail{hm.track.bending_stiffness_n_m2,
                             in.track_model == 2 ? in.rail_mass_per_length_kg_per_m
                                                 : hm.track.mass_per_length_kg_per_m};
  std::optional<track::DiscreteRailModel> fe;
  if (in.track_model == 2) {
    track::DiscreteRailOptions o;
    o.rail = rail;
    o.support = track::DiscreteRailOptions::Support::kDiscrete;
    o.discrete.pad_stiffness_n_per_m = in.pad_stiffness_n_per_m;
    o.discrete.pad_damping_ns_per_m = in.pad_damping_ns_per_m;
    o.discrete.sleeper_mass_kg = 0.5 * in.tie_mass_kg;   // each tie carries two rails
    o.discrete.ballast_stiffness_n_per_m = in.ballast_stiffness_n_per_m;
    o.discrete.ballast_damping_ns_per_m = in.ballast_damping_ns_per_m;
    o.discrete.spacing_m = in.tie_spacing_m;
    o.node_points_x_m = hm.wheel_x_m;
    const double span = hm.wheel_x_m.front() - hm.wheel_x_m.back();
    o.track_length_m = std::max(120.0, span + 100.0);
    std::string why;
    if (!o.IsValid(&why)) throw std::invalid_argument("HALF discrete track: " + why);
    fe.emplace(o);
  }
  const double damping_per_length =
      2.0 * hm.track.damping_ratio *
      std::sqrt(hm.track.foundation_stiffness_n_per_m2 * hm.track.mass_per_length_kg_per_m);
  std::vector<track::ReceptanceResult> fe_receptance;
  if (fe) {
    std::vector<double> omegas;
    for (double fk : f) omegas.push_back(2.0 * M_PI * fk);
    fe_receptance = fe->ReceptanceSweep(hm.wheel_x_m, omegas);
  }
  std::vector<Eigen::MatrixXcd> rail_receptance;
  for (size_t k = 0; k < f.size(); ++k) {
    const double w = 2.0 * M_PI * f[k];
    Eigen::MatrixXcd g(nc, nc);
    if (fe) {
      track::ReceptanceResult& r = fe_receptance[k];
      if (r.status != core::SolveStatus::kSuccess) throw core::NumericalError(r.status, r.message);
      g = std::move(r.h);
    } else if (nc == 2) {
      const track::TrackCompliance c = track::ExactTrackCompliance(hm.track, w, l);
      g << c.g11, c.g12, c.g12, c.g11;
    } else {
      const Complex s_tilde(hm.track.foundation_stiffness_n_per_m2, w * damping_per_length);
      for (int i = 0; i < nc; ++i) {
        for (int j = 0; j < nc; ++j) {
          g(i, j) = track::BeamReceptance(rail, s_tilde, w, std::abs(hm.wheel_x_m[i] - hm.wheel_x_m[j]));
        }
      }
    }
    rail_receptance.push_back(g);
  }
  coupling.compliance = [&](double w) {
    const double f_hz = w / (2.0 * M_PI);
    size_t k = 0;
    for (size_t i = 1; i < f.size(); ++i) {
      if (std::abs(f[i] - f_hz) < std::abs(f[k] - f_hz)) k = i;
    }
    return Eigen::MatrixXcd(0.5 * rail_receptance[k]);
  };
  const double x_lead = hm.wheel_x_m.front();
  const analysis::IrregularityAmplitudes irregularity = [&](double f_hz) {
    const double w = 2.0 * M_PI * f_hz;
    Eigen::VectorXcd v(nc);
    for (int j = 0; j < nc; ++j) {
      v[j] = std::exp(Complex(0.0, -w * (x_lead - hm.wheel_x_m[j]) / Speed(in, f_hz)));
    }
    return v;
  };
  run.response = analysis::SolveCoupledFrequencyResponse(run.system, coupling, f, irregularity);
  if (!run.response.ok()) {
    throw core::NumericalError(run.response.vehicle.status, "HALF: " + run.response.vehicle.message);
  }
  for (size_t k = 0; k < f.size(); ++k) {
    run.compliance.push_back({rail_receptance[k](0, 0), rail_receptance[k](0, 1)});
    if (in.track_model != 1) continue;
    const double w = 2.0 * M_PI * f[k];
    const track::TrackCompliance tsc = track::TscTrackCompliance(hm.track, w, l);
    const track::TrackCompliance ex = track::ExactTrackCompliance(hm.track, w, l);
    run.closed_form_max_relative_difference =
        std::max({run.closed_form_max_relative_difference, std::abs(tsc.g11 - ex.g11) / std::abs(ex.g11),
                  std::abs(tsc.g12 - ex.g12) / std::abs(ex.g11)});
  }

  AddHalfResults(in, run, rigid, fe ? &*fe : nullptr, &run.results);
  return run;
}

void PrintHalfReport(std::ostream& out, const HalfInputs& in, const HalfRun& run) {
  fmt::print(out, "PROGRAM HALF — half car and one truck on a flexible track: vertical wheel-rail "
                  "forces and track deflections (TSC report §7)\n");
  if (!in.title.empty()) fmt::print(out, "TITLE: {}\n", in.title);
  fmt::print(out, "DECK:  {}\n\nINPUT DATA\n", in.deck_file);
  internal::PrintEcho(out, in.echo);
  const track::TscTrack& t = run.model.track;
  if (in.track_model == 1) {
    fmt::print(out, "\nTrack: K = {:.5g} N/m^2, rho_t = {:.5g} kg/m (rail + ties), EI = {:.5g} N m^2, "
                    "zeta = {:.4g}; track natural frequency sqrt(K/rho_t)/2pi = {:.4g} Hz\n",
               t.foundation_stiffness_n_per_m2, t.mass_per_length_kg_per_m, t.bending_stiffness_n_m2,
               t.damping_ratio, std::sqrt(t.foundation_stiffness_n_per_m2 / t.mass_per_length_kg_per_m) / (2 * M_PI));
    fmt::print(out, "Closed form (eqs. 7-9...7-19, corrected) vs exact receptance: largest relative "
                    "difference {:.3g} over the run's frequencies\n",
               run.closed_form_max_relative_difference);
  } else {
    fmt::print(out, "\nTrack: discrete supports every {:.4g} m (finite-element rail, EI = {:.5g} N m^2, "
                    "rail {:.5g} kg/m): pad {:.5g} N/m, sleeper share {:.4g} kg, ballast {:.5g} N/m\n",
               in.tie_spacing_m, t.bending_stiffness_n_m2, in.rail_mass_per_length_kg_per_m,
               in.pad_stiffness_n_per_m, 0.5 * in.tie_mass_kg, in.ballast_stiffness_n_per_m);
  }
  fmt::print(out, "Excitation: {}\n",
             in.constant_speed ? fmt::format("constant speed V = {:.4f} m/s ({:.3f} mph)", in.speed_mps, in.speed_mps / 0.44704)
                               : fmt::format("constant wavelength LAMBDA = {:.4f} m", in.wavelength_m));
  fmt::print(out, "\nVehicle modes with the wheelsets on rigid track:\n");
  internal::PrintModes(out, analysis::RemoveDofs(run.system, run.model.wheels), run.rigid_track_modes);
  if (in.print) {
    internal::PrintMatrix(out, "MASS MATRIX [M] (kg)", run.system.M, run.system.dof_names);
    internal::PrintMatrix(out, "DAMPING MATRIX [C] (N s/m)", run.system.C, run.system.dof_names);
    internal::PrintMatrix(out, "STIFFNESS MATRIX [K] (N/m)", run.system.K, run.system.dof_names);
  }
  // The frequency responses; the PSDs (no phase) are in psd.csv and summarised below.
  std::vector<report::ResponseCurve> rs;
  for (const auto& rc : run.results.responses) {
    if (rc.family != "psd") rs.push_back(rc);
  }
  fmt::print(out, "\n{:>9}", "FREQ(HZ)");
  for (const auto& rc : rs) fmt::print(out, " {:>11}", rc.variable.substr(0, rc.variable.find(' ')));
  fmt::print(out, "\n{:>9}", "");
  for (const auto& rc : rs) fmt::print(out, " {:>11}", "[" + rc.unit + "]");
  fmt::print(out, "\n");
  for (size_t k = 0; k < run.results.frequencies_hz.size(); ++k) {
    fmt::print(out, "{:>9.4f}", run.results.frequencies_hz[k]);
    for (const auto& rc : rs) fmt::print(out, " {:>11.4e}", rc.magnitude[k]);
    fmt::print(out, "\n{:>9}", "phase deg");
    for (const auto& rc : rs) fmt::print(out, " {:>11.2f}", rc.phase_deg[k]);
    fmt::print(out, "\n");
  }
  internal::PrintRandomResponse(out, run.results);
}

}  // namespace railfreq::tsc
