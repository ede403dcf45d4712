#include "railfreq/tsc/full/full_program.h"

#include <cmath>
#include <filesystem>
#include <memory>
#include <optional>

#include <fmt/format.h>
#include <fmt/ostream.h>

#include "tsc/internal/curves.h"
#include "tsc/internal/random_track.h"
#include "railfreq/deck/deck_error.h"
#include "railfreq/psd/track_spectrum_spec.h"
#include "railfreq/analysis/frequency_response.h"
#include "railfreq/core/numerical_error.h"
#include "railfreq/linearize/linearize.h"
#include "railfreq/model/linear_spring_damper.h"

namespace railfreq::tsc {

using model::Attachment;
using model::Axis;
using model::LinearSpringDamper;

FullModel BuildFullModel(const FullInputs& in, double beta) {
  FullModel fm;
  model::Vehicle& v = fm.vehicle;
  const double a = 0.5 * in.vehicle_wheelbase_m;
  const double half_l = 0.5 * in.truck_wheelbase_m;
  const double m2 = in.body_mass_kg, m1 = in.truck_mass_kg;
  const double i2 = m2 * in.body_radius_of_gyration_m * in.body_radius_of_gyration_m;
  const double i1 = in.truck_pitch_inertia_given
                        ? in.truck_pitch_inertia_kg_m2
                        : m1 * in.truck_wheelbase_m * in.truck_wheelbase_m / 12.0;
  fm.half_wheelbase_m = a;
  fm.secondary_damping_ns_per_m = 2.0 * beta * std::sqrt(in.secondary_stiffness_n_per_m * m2);

  const int car = v.AddRigidBody("car", m2, {1.0, i2, 1.0}, {0, 0, 0}, {Axis::kZ, Axis::kPitch});
  fm.car_z = v.BodyDof(car, Axis::kZ);
  fm.car_pitch = v.BodyDof(car, Axis::kPitch);
  for (int t = 0; t < 2; ++t) {
    const double x_t = t == 0 ? a : -a;
    const std::string name = fmt::format("truck{}", t + 1);
    const int truck =
        v.AddRigidBody(name, m1, {1.0, i1, 1.0}, {x_t, 0, 0}, {Axis::kZ, Axis::kPitch});
    fm.truck_z[t] = v.BodyDof(truck, Axis::kZ);
    fm.truck_pitch[t] = v.BodyDof(truck, Axis::kPitch);
    // Wheels 2t+1 (leading end of the truck) and 2t+2; equalizer spring k1/2 at each.
    for (int e = 0; e < 2; ++e) {
      const double r = e == 0 ? half_l : -half_l;
      const int w = 2 * t + e;
      fm.wheel[w] = v.AddTrackInput(fmt::format("wheel{}", w + 1), x_t + r, Axis::kZ);
      v.AddElement(std::make_shared<LinearSpringDamper>(LinearSpringDamper::Vertical(
          fmt::format("primary{}", w + 1), Attachment::TrackInput(fm.wheel[w]),
          Attachment::BodyPoint(truck, {r, 0, 0}), 0.5 * in.primary_stiffness_n_per_m, 0.0)));
    }
    // Bolster spring k2 and damper c2 between truck centre and car body.
    v.AddElement(std::make_shared<LinearSpringDamper>(LinearSpringDamper::Vertical(
        fmt::format("secondary{}", t + 1), Attachment::BodyPoint(truck, {0, 0, 0}),
        Attachment::BodyPoint(car, {x_t, 0, 0}), in.secondary_stiffness_n_per_m,
        fm.secondary_damping_ns_per_m)));
  }
  return fm;
}

namespace {

using internal::MakeCurve;

void Check(const analysis::FrequencyResponse& r, double beta) {
  if (!r.ok()) {
    throw core::NumericalError(r.status,
                                   fmt::format("FULL, BETA = {}: {}", beta, r.message));
  }
}

}  // namespace

FullRun RunFull(const FullInputs& in) {
  FullRun run;
  report::Results& res = run.results;
  internal::StartResults("FULL", in.title, in.echo, &res);
  res.warnings = in.warnings;
  res.frequencies_hz = in.frequencies_hz;
  const std::vector<double>& f = in.frequencies_hz;
  const size_t nf = f.size();

  // Speed and wavelength at each frequency: f = V/λ.
  std::vector<double> speed(nf), wavelength(nf);
  for (size_t i = 0; i < nf; ++i) {
    speed[i] = in.constant_speed ? in.speed_mps : f[i] * in.wavelength_m;
    wavelength[i] = in.constant_speed ? in.speed_mps / f[i] : in.wavelength_m;
  }
  res.extra["speed_mps"] = speed;
  res.extra["wavelength_m"] = wavelength;
  const std::vector<double> ones = internal::Ones(nf);
  const std::vector<double> acc = internal::AccelerationScale(f, in.gravity_mps2);
  const std::vector<double> spec = internal::SpectraScale(f, in.gravity_mps2, wavelength);
  // Random track (PSD card): the vertical component of the spec; a spec error is a deck error.
  std::optional<psd::TrackSpectrum> spectrum;
  if (!in.psd_spec.empty()) {
    try {
      spectrum = psd::Spectrum(psd::ParseTrackSpec(in.psd_spec), psd::Irregularity::kVertical,
                               std::filesystem::path(in.deck_file).parent_path());
    } catch (const std::invalid_argument& e) {
      throw deck::DeckError(in.psd_where, "PSD", "value", e.what());
    }
  }

  for (double beta : in.damping_ratios) {
    const FullModel fm = BuildFullModel(in, beta);
    FullCase c;
    c.beta = beta;
    linearize::LinearizeOptions options;
    options.speed_mps = in.constant_speed ? in.speed_mps : 0.0;
    c.system = linearize::Linearize(fm.vehicle, options);
    c.modes = analysis::ComputeModes(c.system);
    if (!c.modes.ok()) {
      throw core::NumericalError(c.modes.status,
                                     fmt::format("FULL, BETA = {}: {}", beta, c.modes.message));
    }
    const int n = c.system.num_dofs();
    const double a = fm.half_wheelbase_m;
    // Car outputs: z2, aφ, and the car over the trailing truck z2 + aφ.
    linearize::OutputMap z2{"z2", Eigen::RowVectorXd::Zero(n), {}};
    z2.Cq[fm.car_z] = 1.0;
    linearize::OutputMap aphi{"a*phi", Eigen::RowVectorXd::Zero(n), {}};
    aphi.Cq[fm.car_pitch] = a;
    linearize::OutputMap over{"z2+a*phi", z2.Cq + aphi.Cq, {}};

    // Transmissibilities: symmetric (v̄ = 1, vΔ = 0) and antisymmetric (vΔ = 1) wheel inputs;
    // and a sinusoidal track irregularity of amplitude v0 = 1 with the wheel delays. One
    // factorisation per frequency serves the three.
    const auto solved = analysis::SolveFrequencyResponses(
        c.system, f,
        {[](double) { return Eigen::VectorXcd(Eigen::Vector4cd(1, 1, 1, 1)); },
         [](double) { return Eigen::VectorXcd(Eigen::Vector4cd(1, 1, -1, -1)); },
         [&](double fr) {
           return analysis::TrackInputPhasors(
               c.system, fr, in.constant_speed ? in.speed_mps : fr * in.wavelength_m);
         }});
    const analysis::FrequencyResponse &sym = solved[0], &anti = solved[1], &track = solved[2];
    Check(track, beta);
    c.q_track = track.q;

    const Eigen::VectorXcd y_z2 = track.Output(z2), y_aphi = track.Output(aphi),
                           y_over = track.Output(over);
    const std::optional<double> b = beta;
    // OPT1, OPT2, OPT3 (Table 4-2) select which families are plotted; all are computed.
    auto add = [&](const char* family, const char* figure, const char* title, const char* var,
                   const char* unit, const Eigen::VectorXcd& y, const std::vector<double>& s) {
      const std::string fam = family;
      const bool plotted = (fam != "displacement" || in.plot_displacement) &&
                           (fam != "acceleration" || in.plot_acceleration) &&
                           (fam != "spectra" || in.plot_spectra);
      res.responses.push_back(internal::MakeCurve(family, plotted ? figure : "", title, var, unit, b, y, s));
    };
    add("transmissibility", "fig4-4_vertical_transmissibility", "Vertical Transmissibility",
        "z2/v_bar", "1", sym.Output(z2), ones);
    add("transmissibility", "fig4-5_pitching_transmissibility",
        "Rotational (Pitching) Transmissibility", "a*phi/v_delta", "1", anti.Output(aphi), ones);
    {
      add("displacement", "fig4-6_car_center_displacement",
          "Vertical Car-Center Displacement due to Sinusoidal Track Irregularity", "z2/v0", "1",
          y_z2, ones);
      add("displacement", "fig4-7_pitching_response",
          "Pitching Response to Sinusoidal Track Irregularity", "a*phi/v0", "1", y_aphi, ones);
      add("displacement", "fig4-8_car_displacement_over_truck",
          "Vertical Car Displacement (Over Truck) due to Sinusoidal Track Irregularity",
          "(z2+a*phi)/v0", "1", y_over, ones);
    }
    add("acceleration", "fig4-9_car_center_acceleration",
        "Vertical Car-Center Acceleration due to Sinusoidal Track Irregularity", "z2''/v0", "g/m",
        y_z2, acc);
    add("acceleration", "full_pitching_acceleration",
        "Angular (Pitching) Acceleration due to Sinusoidal Track Irregularity", "a*phi''/v0",
        "g/m", y_aphi, acc);
    add("acceleration", "full_car_acceleration_over_truck",
        "Vertical Car Acceleration (Over Truck) due to Sinusoidal Track Irregularity",
        "(z2''+a*phi'')/v0", "g/m", y_over, acc);
    add("spectra", "fig4-10_car_center_acceleration_spectra",
        "Vertical Car-Center Acceleration Spectra due to Track Irregularity of the Form v0 = "
        "a1*lambda",
        "z2''/a1", "g", y_z2, spec);
    add("spectra", "full_pitching_acceleration_spectra",
        "Angular (Pitching) Acceleration Spectra due to Track Irregularity of the Form v0 = "
        "a1*lambda",
        "a*phi''/a1", "g", y_aphi, spec);
    add("spectra", "full_car_acceleration_spectra_over_truck",
        "Vertical Car Acceleration Spectra (Over Truck) due to Track Irregularity of the Form v0 "
        "= a1*lambda",
        "(z2''+a*phi'')/a1", "g", y_over, spec);

    // Equivalent wheel inputs (eqs. 4-12…4-18), once: they do not depend on β.
    if (run.cases.empty()) {
      const Eigen::VectorXcd vbar = 0.25 * track.u.colwise().sum().transpose();
      const Eigen::VectorXcd vdelta =
          0.25 * (track.u.row(0) + track.u.row(1) - track.u.row(2) - track.u.row(3)).transpose();
      res.responses.push_back(internal::MakeCurve("wheel_input", "full_equivalent_wheel_inputs",
                                        "Equivalent Wheel Input (Bounce)", "v_bar/v0", "1",
                                        std::nullopt, vbar, ones));
      res.responses.push_back(internal::MakeCurve("wheel_input", "full_equivalent_wheel_inputs",
                                        "Equivalent Wheel Input (Pitch)", "v_delta/v0", "1",
                                        std::nullopt, vdelta, ones));
    }
    internal::AppendModes(c.system, c.modes, beta, &res);
    if (spectrum) {
      const double a = fm.half_wheelbase_m;
      std::vector<internal::RandomPoint> points = {
          {"car body centre", "centre", c.q_track.row(fm.car_z).transpose()},
          {"car body over truck 1", "truck1",
           (c.q_track.row(fm.car_z) - a * c.q_track.row(fm.car_pitch)).transpose()},
          {"car body over truck 2", "truck2",
           (c.q_track.row(fm.car_z) + a * c.q_track.row(fm.car_pitch)).transpose()}};
      internal::AddVerticalRandomResponse(*spectrum, in.speed_mps, f, points, beta,
                                          "psd_car_body_acceleration",
                                          "beta" + report::FormatBeta(beta), &res);
    }
    run.cases.push_back(std::move(c));
  }
  return run;
}

void PrintFullReport(std::ostream& out, const FullInputs& in, const FullRun& run) {
  fmt::print(out, "PROGRAM FULL — rigid car body on two trucks, vertical response to a "
                  "sinusoidal rail surface irregularity (TSC report §4)\n");
  if (!in.title.empty()) fmt::print(out, "TITLE: {}\n", in.title);
  fmt::print(out, "DECK:  {}\n\nINPUT DATA\n", in.deck_file);
  internal::PrintEcho(out, in.echo);
  fmt::print(out, "\nExcitation: {}\n",
             in.constant_speed
                 ? fmt::format("constant speed V = {:.4f} m/s ({:.3f} mph)", in.speed_mps,
                               in.speed_mps / 0.44704)
                 : fmt::format("constant wavelength LAMBDA = {:.4f} m", in.wavelength_m));
  const auto& r = run.results;
  for (const FullCase& c : run.cases) {
    fmt::print(out, "\n=== BETA = {:.4f} ===\nNatural frequencies and damping ratios:\n", c.beta);
    internal::PrintModes(out, c.system, c.modes);
    if (in.print) {
      internal::PrintMatrix(out, "MASS MATRIX [M] (kg, kg m^2)", c.system.M, c.system.dof_names);
      internal::PrintMatrix(out, "DAMPING MATRIX [C] (N s/m, N m s/rad)", c.system.C,
                            c.system.dof_names);
      internal::PrintMatrix(out, "STIFFNESS MATRIX [K] (N/m, N m/rad)", c.system.K,
                            c.system.dof_names);
    }
    // Table of the eleven responses at this β.
    std::vector<const report::ResponseCurve*> curves;
    for (const auto& rc : r.responses) {
      if (rc.beta && *rc.beta == c.beta) curves.push_back(&rc);
    }
    internal::PrintResponseTable(out, r.frequencies_hz, curves, true, {}, [&](size_t i) {
      if (in.print) {
        internal::PrintSolutionVector(out, "QVAR VALUES (per unit v0)", c.system.dof_names, c.q_track,
                                      static_cast<Eigen::Index>(i));
      }
    });
  }
  if (r.extra.contains("random_response")) {
    fmt::print(out, "\nRANDOM TRACK RESPONSE ({})\n", in.psd_spec);
    for (const auto& e : r.extra["random_response"]) {
      fmt::print(out, "  {} at V = {:.4g} m/s, beta = {}\n", e["spectrum"].get<std::string>(),
                 e["speed_mps"].get<double>(), e.value("beta", 0.0));
      fmt::print(out, "  {:<26} {:>10} {:>12} {:>10} {:>8} {:>8} {}\n", "point", "rms m/s2",
                 "0.4-10Hz rms", "Wb rms", "N_MV~", "Wz", "EN 14363 (0.75)");
      for (const auto& p : e["ride"]) {
        fmt::print(out, "  {:<26} {:>10.4f} {:>12.4f} {:>10.4f} {:>8.3f} {:>8.3f} {}\n",
                   p["point"].get<std::string>(), p["rms_m_s2"].get<double>(),
                   p["rms_0_4_10_hz_m_s2"].get<double>(), p["wb_weighted_rms_m_s2"].get<double>(),
                   p["mean_comfort_estimate_vertical_only"].get<double>(),
                   p["sperling_wz_vertical"].get<double>(), p["en14363_pass"].get<bool>() ? "pass" : "FAIL");
      }
    }
  }
}

}  // namespace railfreq::tsc
