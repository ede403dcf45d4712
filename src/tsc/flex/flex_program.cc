#include "railfreq/tsc/flex/flex_program.h"

#include <algorithm>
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
#include "railfreq/model/beam_mode.h"
#include "railfreq/model/linear_spring_damper.h"

namespace railfreq::tsc {

using model::Attachment;
using model::Axis;
using model::LinearSpringDamper;

namespace {

deck::SourceLocation Where(const FlexInputs& in, const std::string& card) {
  const deck::InputValue* v = in.echo.Find(card);
  if (v != nullptr && !v->where.file.empty()) return v->where;
  return {in.deck_file, 1, 1};
}

// Relative tolerance on geometric consistency of LL, D, A and on tabulated totals.
constexpr double kGeometryTol = 1e-3;
constexpr double kTableTol = 0.01;
constexpr double kOrthogonalityTol = 0.05;

}  // namespace

FlexModel BuildFlexModel(const FlexInputs& in) {
  FlexModel fm;
  const double ll = in.body_length_m, d = in.truck_inset_m, a = in.half_wheelbase_m;
  if (std::abs((ll - 2 * d) - 2 * a) > kGeometryTol * ll) {
    throw deck::DeckError(Where(in, "A"), "A", "",
                          fmt::format("truck centres are LL − 2D = {:.6g} m apart but 2A = {:.6g} m "
                                      "(Fig. 5-1: LL = 2D + 2A)",
                                      ll - 2 * d, 2 * a));
  }
  const double m2 = in.body_mass_kg;
  // Bending mode, CG and pitch inertia per INCODE (Table 5-2, §5.4.2).
  std::function<double(double)> shape_from_lead;
  if (in.incode == 1) {
    fm.cg_position_m = in.body_cg_position_m;
    fm.pitch_inertia_kg_m2 = m2 * ll * ll / 12.0;                       // eq. 5-36
    fm.modal_mass = m2;                                                 // eq. 5-34: ∫W² = L
    const double w = 2 * M_PI * in.bending_frequency_hz;
    fm.modal_stiffness = w * w * m2;                                    // eq. 5-35
    shape_from_lead = [ll](double x) { return model::UniformFreeFreeMode(x, ll); };
  } else {
    const model::MidpointTable mass(in.intdel_m, in.mass_per_length_kg_per_m);
    const model::MidpointTable mode(in.intdel_m, in.mode_shape);
    const auto props = model::ComputeTabulatedBodyProperties(mass, mode);
    fm.cg_position_m = props.cg_position_m;                             // eq. 5-39
    fm.pitch_inertia_kg_m2 = props.pitch_inertia_kg_m2;                 // eq. 5-38
    fm.modal_mass = props.modal_mass;
    if (in.incode == 2) {
      const double w = 2 * M_PI * in.bending_frequency_hz;
      fm.modal_stiffness = w * w * props.modal_mass;                    // eq. 5-37
    } else if (in.incode == 3) {
      fm.modal_stiffness = model::BendingStiffnessFromTable(mode, in.youngs_modulus_pa,
                                                            {in.area_inertia_m4});  // eq. 5-40
    } else {
      fm.modal_stiffness = model::BendingStiffnessFromTable(mode, in.youngs_modulus_pa,
                                                            in.area_inertia_table_m4);  // 5-41
    }
    if (std::abs(in.intdim * in.intdel_m - ll) > kTableTol * ll) {
      fm.warnings.push_back(fmt::format("INTDIM·INTDEL = {:.4g} m differs from LL = {:.4g} m: the "
                                        "tables are taken at midpoints (i − ½)·INTDEL",
                                        in.intdim * in.intdel_m, ll));
    }
    if (std::abs(props.mass_kg - m2) > kTableTol * m2) {
      fm.warnings.push_back(fmt::format(
          "tabulated body mass Σ M(I)·INTDEL = {:.6g} kg differs from W2/g = {:.6g} kg by {:.1f}%; "
          "W2 is used for the rigid-body mass",
          props.mass_kg, m2, 100 * (props.mass_kg / m2 - 1)));
    }
    if (std::abs(props.cg_position_m - in.body_cg_position_m) > kTableTol * ll) {
      fm.warnings.push_back(fmt::format("XBAR = {:.6g} m differs from the tabulated centre of mass "
                                        "{:.6g} m (eq. 5-39), which is used",
                                        in.body_cg_position_m, props.cg_position_m));
    }
    if (std::abs(props.translation_coupling) > kOrthogonalityTol ||
        std::abs(props.rotation_coupling) > kOrthogonalityTol) {
      fm.warnings.push_back(fmt::format(
          "the tabulated mode W(I) is not orthogonal to the rigid-body motions (eqs. 5-8, 5-9): "
          "correlation with translation {:.3f}, with rotation about the CG {:.3f} (limit {}); "
          "the model, like the report's, neglects this coupling",
          props.translation_coupling, props.rotation_coupling, kOrthogonalityTol));
    }
    shape_from_lead = [mode](double x) { return mode(x); };
  }
  fm.secondary_damping_ns_per_m =
      2.0 * in.secondary_damping_ratio * std::sqrt(in.secondary_stiffness_n_per_m * m2);

  model::Vehicle& v = fm.vehicle;
  const double xbar = fm.cg_position_m;
  fm.car = v.AddRigidBody("car", m2, {1.0, fm.pitch_inertia_kg_m2, 1.0}, {0, 0, 0},
                          {Axis::kZ, Axis::kPitch});
  fm.car_z = v.BodyDof(fm.car, Axis::kZ);
  fm.car_pitch = v.BodyDof(fm.car, Axis::kPitch);
  // Mode shape as a function of the forward offset r_x = x̄ − x.
  fm.bending = v.AddMode(fm.car, {"bending", fm.modal_mass, fm.modal_stiffness, 0.0,
                                  [shape_from_lead, xbar](double r_x) {
                                    return shape_from_lead(xbar - r_x);
                                  }});
  const double half_l = 0.5 * in.truck_wheelbase_m;
  for (int t = 0; t < 2; ++t) {
    const double x_truck = t == 0 ? d : ll - d;
    const double r_truck = fm.ForwardOffset(x_truck);
    const int truck = v.AddRigidBody(fmt::format("truck{}", t + 1), in.truck_mass_kg,
                                     {1.0, 1.0, 1.0}, {r_truck, 0, 0}, {Axis::kZ});
    (t == 0 ? fm.truck1_z : fm.truck2_z) = v.BodyDof(truck, Axis::kZ);
    for (int e = 0; e < 2; ++e) {
      const double r = e == 0 ? half_l : -half_l;
      const int w = 2 * t + e;
      const int input = v.AddTrackInput(fmt::format("wheel{}", w + 1), r_truck + r, Axis::kZ);
      v.AddElement(std::make_shared<LinearSpringDamper>(LinearSpringDamper::Vertical(
          fmt::format("primary{}", w + 1), Attachment::TrackInput(input),
          Attachment::BodyPoint(truck, {r, 0, 0}), 0.5 * in.primary_stiffness_n_per_m, 0.0)));
    }
    v.AddElement(std::make_shared<LinearSpringDamper>(LinearSpringDamper::Vertical(
        fmt::format("secondary{}", t + 1), Attachment::BodyPoint(truck, {0, 0, 0}),
        Attachment::BodyPoint(fm.car, {r_truck, 0, 0}), in.secondary_stiffness_n_per_m,
        fm.secondary_damping_ns_per_m)));
  }
  if (in.hanging_mass_kg > 0.0) {
    const double r_b = fm.ForwardOffset(in.hanging_mass_position_m);
    fm.hanging_damping_ns_per_m = 2.0 * in.hanging_damping_ratio *
                                  std::sqrt(in.hanging_stiffness_n_per_m * in.hanging_mass_kg);
    fm.hanging = v.AddRigidBody("hanging", in.hanging_mass_kg, {1.0, 1.0, 1.0}, {r_b, 0, 0},
                                {Axis::kZ});
    fm.hanging_z = v.BodyDof(fm.hanging, Axis::kZ);
    v.AddElement(std::make_shared<LinearSpringDamper>(LinearSpringDamper::Vertical(
        "hanging_mount", Attachment::BodyPoint(fm.car, {r_b, 0, 0}),
        Attachment::BodyPoint(fm.hanging, {0, 0, 0}), in.hanging_stiffness_n_per_m,
        fm.hanging_damping_ns_per_m)));
  }
  return fm;
}

namespace {

// PSD card (random track response, after TSC RAILPL): vertical random track at the four wheels with their delays.
// f: the run's frequencies (FW included when ECCEN adds it; the random response has the
// track input only).
void AddFlexRandomResponse(const FlexInputs& in, const std::vector<double>& f,
                           const linearize::LinearSystem& system, const FlexModel& fm,
                           report::Results* res) {
  const std::vector<psd::TrackSpectrum> spectra =
      internal::CardSpectra(in.random_track, in.deck_file);
  const psd::TrackSpectrum& s = spectra.at(0);
  // Car body vertical displacement at x from the leading end, z2 − r_x φ + W(x) e with
  // r_x = x̄ − x (the model's kinematics, bending mode included), acceleration (iω)² ×: at the
  // CG (FLEX's "Center of Gravity" output) and over each truck centre, x = D and LL − D
  // (FLEX's "Truck Center" output is the second).
  struct Point {
    std::string name, tag;
    double x;
  };
  std::vector<Point> points = {
      {"vertical acceleration, car body at the CG", "cg", fm.cg_position_m},
      {"vertical acceleration, car body over truck 1", "truck1", in.truck_inset_m},
      {"vertical acceleration, car body over truck 2", "truck2",
       in.body_length_m - in.truck_inset_m}};
  std::vector<analysis::RandomOutput> outputs;
  for (const Point& p : points) {
    outputs.push_back(
        {{p.tag,
          fm.vehicle.Kinematics(Attachment::BodyPoint(fm.car, {fm.ForwardOffset(p.x), 0, 0}))
              .Jq.row(2),
          {}},
         2});
  }
  if (fm.hanging_z >= 0) {
    linearize::OutputMap z1{"hanging", Eigen::RowVectorXd::Zero(system.num_dofs()), {}};
    z1.Cq[fm.hanging_z] = 1.0;
    outputs.push_back({z1, 2});
  }
  const analysis::RandomResponse r = analysis::SolveRandomResponse(
      system, outputs, f,
      {{"vertical", Eigen::VectorXd::Ones(system.num_inputs()),
        [&](double fr) { return s.Temporal(fr, in.speed_mps); }}},
      in.speed_mps);
  if (!r.ok()) throw core::NumericalError(r.status, "FLEX random response: " + r.message);
  auto row = [&](int i) {   // (a row of the column-major matrix is strided)
    std::vector<double> g(f.size());
    for (size_t k = 0; k < f.size(); ++k) g[k] = r.psd(i, static_cast<Eigen::Index>(k));
    return g;
  };
  std::vector<internal::RandomQuantity> quantities;
  for (size_t i = 0; i < points.size(); ++i) {
    quantities.push_back({points[i].name, points[i].tag + "_acceleration", "m/s^2",
                          "psd_car_body_acceleration", row(static_cast<int>(i)),
                          internal::RideDirection::kVertical});
  }
  if (fm.hanging_z >= 0) {
    quantities.push_back({"vertical acceleration, hanging mass z1", "hanging_mass_acceleration",
                          "m/s^2", "psd_hanging_mass_acceleration", row(3),
                          internal::RideDirection::kNone});
  }
  internal::RandomRun run = internal::MakeRandomRun(in.random_track, in.speed_mps, f);
  run.spectra = {s.description()};
  run.notes = {
      "input: the vertical spectrum at the four wheels, wheel k delayed by its distance behind "
      "wheel 1 over V (wheelbase filtering)",
      "car body points at body level, rigid motion plus the bending mode W(x) e: CG at x = " +
          fmt::format("{:.4g}", fm.cg_position_m) + " m, trucks at x = D and LL - D from the "
          "leading end",
      "wheel eccentricity (ECCEN) is deterministic and not part of the random response"};
  internal::AddRandomResponse(run, quantities, res);
}

}  // namespace

FlexRun RunFlex(const FlexInputs& in) {
  FlexRun run;
  run.model = BuildFlexModel(in);
  const FlexModel& fm = run.model;
  report::Results& res = run.results;
  internal::StartResults("FLEX", in.title, in.echo, &res);
  res.warnings = in.warnings;
  res.warnings.insert(res.warnings.end(), fm.warnings.begin(), fm.warnings.end());

  const bool constant_speed = in.vltest == 1;
  run.frequencies_hz = in.frequencies_hz;
  if (in.hanging_mass_kg > 0.0) {
    run.fm_hz = std::sqrt(in.hanging_stiffness_n_per_m / in.hanging_mass_kg) / (2 * M_PI);
    res.extra["FM_hz"] = run.fm_hz;
  }
  if (in.eccentricity) {
    if (!constant_speed) {
      res.warnings.push_back(
          "ECCEN = 1 with VLTEST = 2: with a fixed wavelength the wheel-rotation frequency V/r "
          "moves with f, so the eccentricity input (applied at one frequency, FW) is ignored");
    } else {
      run.fw_hz = in.speed_mps / (2 * M_PI * in.wheel_radius_m);   // ω_ε = V/r
      res.extra["FW_hz"] = run.fw_hz;
      auto& f = run.frequencies_hz;
      if (run.fw_hz < f.front() || run.fw_hz > f.back()) {
        res.warnings.push_back(fmt::format("FW = {:.4g} Hz lies outside the frequency range; the "
                                           "eccentricity input is not evaluated",
                                           run.fw_hz));
      } else {
        auto it = std::lower_bound(f.begin(), f.end(), run.fw_hz);
        if (it == f.end() || *it != run.fw_hz) it = f.insert(it, run.fw_hz);
        run.eccentricity_index = static_cast<int>(it - f.begin());
      }
    }
  }
  const std::vector<double>& f = run.frequencies_hz;
  res.frequencies_hz = f;
  const size_t nf = f.size();
  std::vector<double> speed(nf), wavelength(nf);
  for (size_t i = 0; i < nf; ++i) {
    speed[i] = constant_speed ? in.speed_mps : f[i] * in.wavelength_m;
    wavelength[i] = constant_speed ? in.speed_mps / f[i] : in.wavelength_m;
  }
  res.extra["speed_mps"] = speed;
  res.extra["wavelength_m"] = wavelength;
  res.extra["modal_mass_kg"] = fm.modal_mass;
  res.extra["modal_stiffness_n_per_m"] = fm.modal_stiffness;
  res.extra["cg_position_m"] = fm.cg_position_m;
  res.extra["pitch_inertia_kg_m2"] = fm.pitch_inertia_kg_m2;
  if (run.eccentricity_index >= 0) res.extra["eccentricity_frequency_index"] = run.eccentricity_index;

  linearize::LinearizeOptions options;
  options.speed_mps = constant_speed ? in.speed_mps : 0.0;
  run.system = linearize::Linearize(fm.vehicle, options);
  run.modes = analysis::ComputeModes(run.system);
  if (!run.modes.ok()) throw core::NumericalError(run.modes.status, "FLEX: " + run.modes.message);
  internal::AppendModes(run.system, run.modes, std::nullopt, &res);

  const double fw = run.fw_hz;
  const bool ecc = run.eccentricity_index >= 0;
  const auto response = analysis::SolveFrequencyResponse(run.system, f, [&](double fr) {
    Eigen::VectorXcd u =
        analysis::TrackInputPhasors(run.system, fr, constant_speed ? in.speed_mps
                                                                   : fr * in.wavelength_m);
    if (ecc && fr == fw) {
      for (int k = 0; k < 4; ++k) {
        u[k] += std::polar(in.eccentricity_ratio[k], in.eccentricity_phase_rad[k]);
      }
    }
    return u;
  });
  if (!response.ok()) throw core::NumericalError(response.status, "FLEX: " + response.message);
  run.q = response.q;

  auto point = [&](double x_from_lead) {
    return linearize::OutputMap{
        "", fm.vehicle.Kinematics(Attachment::BodyPoint(fm.car, {fm.ForwardOffset(x_from_lead), 0, 0}))
                .Jq.row(2),
        {}};
  };
  const linearize::OutputMap cg = point(fm.cg_position_m);
  const linearize::OutputMap truck = point(in.body_length_m - in.truck_inset_m);
  const Eigen::VectorXcd y_cg = response.Output(cg), y_truck = response.Output(truck);
  const std::vector<double> ones = internal::Ones(nf);
  const std::vector<double> acc = internal::AccelerationScale(f, in.gravity_mps2);
  const std::vector<double> spec = internal::SpectraScale(f, in.gravity_mps2, wavelength);
  auto add = [&](const char* family, const char* figure, const char* title, const char* var,
                 const char* unit, const Eigen::VectorXcd& y, const std::vector<double>& s) {
    res.responses.push_back(internal::MakeCurve(family, figure, title, var, unit, std::nullopt, y, s));
  };
  struct Point {
    const char* name;
    const char* var;
    Eigen::VectorXcd y;
    const char* fig[3];
  };
  std::vector<Point> points{
      {"Center of Gravity", "(z2+W(xbar)e)", y_cg,
       {"fig5-4_displacement_cg", "fig5-5_acceleration_cg", "fig5-10_spectra_cg"}},
      {"Truck Center", "(z2+W(L-d)e+(L-d-xbar)phi)", y_truck,
       {"fig5-6_displacement_truck", "fig5-7_acceleration_truck", "fig5-11_spectra_truck"}}};
  Eigen::VectorXcd y_hang, y_rel;
  if (fm.hanging_z >= 0) {
    linearize::OutputMap z1{"z1", Eigen::RowVectorXd::Zero(run.system.num_dofs()), {}};
    z1.Cq[fm.hanging_z] = 1.0;
    y_hang = response.Output(z1);
    const linearize::OutputMap at_b = point(in.hanging_mass_position_m);
    y_rel = response.Output({"", z1.Cq - at_b.Cq, {}});
    points.push_back({"Hanging Mass", "z1", y_hang,
                      {"fig5-8_displacement_hanging_mass", "fig5-9_acceleration_hanging_mass",
                       "flex_spectra_hanging_mass"}});
  }
  // DISP = 0: displacements are computed and printed but not plotted (Table 5-5).
  for (const Point& p : points) {
    add("displacement", in.displacement ? p.fig[0] : "", fmt::format("Displacement Response - {}", p.name).c_str(),
        fmt::format("{}/v0", p.var).c_str(), "1", p.y, ones);
  }
  if (in.acceleration) {
    for (const Point& p : points) {
      add("acceleration", p.fig[1], fmt::format("Acceleration Response - {}", p.name).c_str(),
          fmt::format("{}''/v0", p.var).c_str(), "g/m", p.y, acc);
    }
  }
  if (in.spectra) {
    for (const Point& p : points) {
      add("spectra", p.fig[2], fmt::format("Acceleration Spectra - {}", p.name).c_str(),
          fmt::format("{}''/a1", p.var).c_str(), "g", p.y, spec);
    }
  }
  if (fm.hanging_z >= 0) {
    add("relative", "flex_hanging_mass_clearance",
        "Relative Displacement - Hanging Mass to Car Body (clearance)", "(z1-z_car(b))/v0", "1",
        y_rel, ones);
  }
  if (in.random_track.enabled()) AddFlexRandomResponse(in, f, run.system, fm, &res);
  return run;
}

void PrintFlexReport(std::ostream& out, const FlexInputs& in, const FlexRun& run) {
  const FlexModel& fm = run.model;
  fmt::print(out, "PROGRAM FLEX — flexible car body, two trucks and a hanging mass, vertical "
                  "response to a sinusoidal rail surface irregularity (TSC report §5)\n");
  if (!in.title.empty()) fmt::print(out, "TITLE: {}\n", in.title);
  fmt::print(out, "DECK:  {}\n\nINPUT DATA\n", in.deck_file);
  internal::PrintEcho(out, in.echo);
  fmt::print(out, "\nCar body (INCODE {}): x̄ = {:.5g} m, I2 = {:.6g} kg m^2, M11 = {:.6g} kg, "
                  "k11 = {:.6g} N/m, bending frequency sqrt(k11/M11)/2π = {:.5g} Hz\n",
             in.incode, fm.cg_position_m, fm.pitch_inertia_kg_m2, fm.modal_mass,
             fm.modal_stiffness, std::sqrt(fm.modal_stiffness / fm.modal_mass) / (2 * M_PI));
  if (run.fm_hz > 0) fmt::print(out, "FM = {:.5f} Hz (hanging mass natural frequency)\n", run.fm_hz);
  if (run.fw_hz > 0) fmt::print(out, "FW = {:.5f} Hz (wheel eccentricity frequency V/(2πr))\n", run.fw_hz);
  for (const auto& w : run.results.warnings) fmt::print(out, "warning: {}\n", w);
  fmt::print(out, "\nNatural frequencies and damping ratios:\n");
  internal::PrintModes(out, run.system, run.modes);
  if (in.print) {
    internal::PrintMatrix(out, "MASS MATRIX [M]", run.system.M, run.system.dof_names);
    internal::PrintMatrix(out, "DAMPING MATRIX [C]", run.system.C, run.system.dof_names);
    internal::PrintMatrix(out, "STIFFNESS MATRIX [K]", run.system.K, run.system.dof_names);
  }
  const auto& r = run.results;
  // The frequency responses; the PSDs are in psd.csv and summarised below.
  std::vector<const report::ResponseCurve*> curves;
  for (const auto& rc : r.responses) {
    if (rc.family != "psd") curves.push_back(&rc);
  }
  internal::PrintResponseTable(
      out, r.frequencies_hz, curves, true,
      [&](size_t i) { return std::string(static_cast<int>(i) == run.eccentricity_index ? "  <- FW" : ""); },
      [&](size_t i) {
        if (in.print) {
          internal::PrintSolutionVector(out, "QVAR VALUES", run.system.dof_names, run.q,
                                        static_cast<Eigen::Index>(i));
        }
      });
  internal::PrintRandomResponse(out, run.results);
}

}  // namespace railfreq::tsc
