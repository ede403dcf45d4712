#include "railfreq/studies/timesim_study.h"

#include <sstream>

#include "railfreq/studies/equilibrium_summary.h"

#include <algorithm>
#include <cmath>
#include <memory>
#include <optional>
#include <stdexcept>
#include <tuple>

#include <fmt/format.h>

#include "railfreq/contact/creep_force_law.h"
#include "railfreq/contact/gauge_widening_tables.h"
#include "railfreq/core/numerical_error.h"
#include "railfreq/core/text.h"
#include "railfreq/deck/deck_error.h"
#include "railfreq/general_vehicle/curving_equilibrium.h"
#include "railfreq/general_vehicle/general_vehicle.h"
#include "railfreq/model/profile_wheelset_contact.h"
#include "railfreq/timesim/run_limits.h"
#include "railfreq/timesim/track_frames.h"
#include "railfreq/track/speed_profile.h"
#include "studies/internal/timesim_comparisons.h"
#include "studies/internal/timesim_track.h"

namespace railfreq::studies {
namespace {

constexpr double kDefaultOutputStep = 0.002;

// A command-line speed up to timesim::kMaxSpeedMps. @throws std::invalid_argument naming it.
void CheckSpeedOption(double v_mps, const char* option) {
  if (!(std::abs(v_mps) <= timesim::kMaxSpeedMps)) {
    throw std::invalid_argument(fmt::format("{}: {:.4g} m/s is beyond the plausibility limit of {:g} m/s",
                                            option, v_mps, timesim::kMaxSpeedMps));
  }
}

bool AnyProfileContact(const general_vehicle::VehicleInputs& in) {
  bool any_profile = false;
  for (const general_vehicle::VehicleContactInput& c : in.contacts) any_profile |= c.type == general_vehicle::VehicleContactInput::Type::kProfile;
  return any_profile;
}

// The SPEEDPOINT cards' profile. @throws deck::DeckError at the last card if it is invalid.
track::SpeedProfile SpeedProfileOf(const general_vehicle::VehicleInputs& in) {
  try {
    return track::SpeedProfile(in.timesim.speed_profile_s_m, in.timesim.speed_profile_v_mps);
  } catch (const std::invalid_argument& e) {
    throw deck::DeckError(in.timesim.speed_profile_where, "SPEEDPOINT", "", e.what());
  }
}

// The contact description, speeds, output step and integrator options of the run.
void SetUpRun(const general_vehicle::VehicleInputs& in, const TimesimOptions& o, bool nonlinear_contact,
              TimesimRun* run) {
  bool spin = false;
  for (const general_vehicle::VehicleContactInput& c : in.contacts) {
    spin |= c.type == general_vehicle::VehicleContactInput::Type::kProfile && c.contact_angle_spin;
  }
  run->contact_description =
      nonlinear_contact
          ? fmt::format("nonlinear profile contact (tables, {}{}, mu = {:.3g}, "
                        "contact-angle spin {})",
                        contact::CreepLawName(o.creep_law),
                        o.creep_law == contact::CreepLaw::kFastsim && o.fastsim_grid != 20
                            ? fmt::format(" {0} x {0}", o.fastsim_grid)
                            : "",
                        o.friction_coefficient, spin ? "on" : "off")
          : "quasi-linear contact of the linear analyses (linear creep)";
  // Speed.
  if (o.speed_mps) CheckSpeedOption(*o.speed_mps, "--speed");
  if (o.speed_ramp) {
    CheckSpeedOption(o.speed_ramp->first, "--speed-ramp");
    CheckSpeedOption(o.speed_ramp->second, "--speed-ramp");
    run->speed_start_mps = o.speed_ramp->first;
    run->speed_end_mps = o.speed_ramp->second;
  } else if (!o.speed_mps && !in.timesim.speed_profile_s_m.empty()) {
    const track::SpeedProfile p = SpeedProfileOf(in);   // the end speed: when the duration is known
    run->speed_start_mps = run->speed_end_mps = p.Speed(0.0);
  } else if (o.speed_mps || in.design_speed_mps > 0.0) {
    run->speed_start_mps = run->speed_end_mps = o.speed_mps.value_or(in.design_speed_mps);
  } else {
    throw std::invalid_argument("no speed: give a SPEED card, SPEEDPOINT cards, --speed or --speed-ramp");
  }
  run->output_step_s = in.timesim.output_step_s > 0.0 ? in.timesim.output_step_s : kDefaultOutputStep;
  if (o.relative_tolerance) run->integrator.relative_tolerance = *o.relative_tolerance;
  run->integrator.method = o.method;
  // 1e-7 m (0.1 µm) suits mm-scale motions; a free decay is measured down to ~1e-3 of its
  // initial amplitude, so --compare-decay tightens it to 1e-6 of that amplitude.
  run->integrator.absolute_tolerance_m = o.absolute_tolerance_m.value_or(
      o.compare_decay ? std::min(1e-7, 1e-6 * o.decay_amplitude) : 1e-7);
}

// The initial displacements of the INITIAL cards, then of --initial.
Eigen::VectorXd InitialDisplacements(const general_vehicle::VehicleInputs& in, const TimesimOptions& o,
                                     const model::Vehicle& v) {
  Eigen::VectorXd q0 = Eigen::VectorXd::Zero(v.num_dofs());
  for (const auto& init : in.timesim.initial) {
    const int d = general_vehicle::FindDofIgnoringCase(v, init.dof);
    if (d < 0) {
      throw deck::DeckError(init.where, "INITIAL", "value 1",
                            fmt::format("no DOF named '{}' (names as BODY.axis, e.g. BOGIE1.WS1.y)", init.dof));
    }
    q0[d] = init.value;
  }
  for (const auto& [name, value] : o.initial) {
    const int d = general_vehicle::FindDofIgnoringCase(v, name);
    if (d < 0) throw std::invalid_argument(fmt::format("--initial: no DOF named '{}'", name));
    q0[d] = value;
  }
  return q0;
}

// The critical ramp (--critical-ramp or a RAMP card), the command line's values over the card's.
void RunRampJob(const general_vehicle::VehicleInputs& in, const TimesimOptions& o,
                const general_vehicle::GeneralVehicle& gv, bool nonlinear_contact,
                const timesim::OutputCallback& progress, TimesimRun* run) {
  const general_vehicle::VehicleTimesimInput::Ramp& card = in.timesim.ramp;
  CriticalRampOptions ro = o.ramp;
  auto take = [](std::optional<double>* cli, const std::optional<double>& deck) {
    if (!*cli) *cli = deck;
  };
  take(&ro.v_max_mps, card.v_max_mps);
  take(&ro.v_min_mps, card.v_min_mps);
  take(&ro.v_up_start_mps, card.v_up_start_mps);
  take(&ro.rate_mps2, card.rate_mps2);
  take(&ro.hold_s, card.hold_s);
  take(&ro.down_amplitude_m, card.down_amplitude_m);
  take(&ro.up_amplitude_m, card.up_amplitude_m);
  if (ro.signal.empty()) ro.signal = card.signal;
  for (const std::optional<double>* v : {&o.ramp.v_max_mps, &o.ramp.v_min_mps, &o.ramp.v_up_start_mps}) {
    if (*v) CheckSpeedOption(**v, "--ramp-speeds");
  }
  std::optional<general_vehicle::GeneralVehicle> deck_linear;
  if (nonlinear_contact) deck_linear = general_vehicle::BuildGeneralVehicle(in, {});
  try {
    run->critical_ramp = RunCriticalRamp(in, gv, deck_linear ? &*deck_linear : nullptr, ro, run->integrator, progress);
  } catch (const RampSizeError& e) {
    // Located at the RAMP card when it gave the rate, the hold or a speed.
    for (const auto& [key, cli, from_card] : {std::tuple{"RATE", &o.ramp.rate_mps2, &card.rate_mps2},
                                         std::tuple{"HOLD", &o.ramp.hold_s, &card.hold_s},
                                         std::tuple{"VMAX", &o.ramp.v_max_mps, &card.v_max_mps},
                                         std::tuple{"VMIN", &o.ramp.v_min_mps, &card.v_min_mps}}) {
      if (!*cli && *from_card) throw deck::DeckError(card.where, "RAMP", key, e.what());
    }
    throw std::invalid_argument(std::string("--ramp-rate, --ramp-hold, --ramp-speeds: ") + e.what());
  }
  run->track_description = "straight perfect track";
  for (const RampRecord* r : {run->critical_ramp->down ? &*run->critical_ramp->down : nullptr,
                              run->critical_ramp->up ? &*run->critical_ramp->up : nullptr}) {
    if (!r) continue;
    run->stats.steps += r->stats.steps;
    run->stats.rhs_evaluations += r->stats.rhs_evaluations;
    run->stats.jacobian_evaluations += r->stats.jacobian_evaluations;
    run->stats.error_test_failures += r->stats.error_test_failures;
    run->wall_time_s += r->wall_time_s;
    if (!r->times_s.empty()) run->duration_s += r->times_s.back();   // simulated time of both ramps
  }
  run->speed_start_mps = run->critical_ramp->v_max_mps;
  run->speed_end_mps = run->critical_ramp->v_min_mps;
  for (const std::string& w : run->critical_ramp->warnings) run->warnings.push_back(w);
  if (!nonlinear_contact && run->critical_ramp->down) {
    run->warnings.push_back(
        "the contact is linear (no TYPE=PROFILE contact, or --linear-contact): there is no limit cycle, "
        "the ramp down's loss speed only marks the linear decay, not a nonlinear critical speed");
  }
}

// The simulated time: --duration, the DURATION card, or 8 periods of the decaying mode.
double Duration(const general_vehicle::VehicleInputs& in, const TimesimOptions& o,
                const internal::DecayStart* decay) {
  if (o.duration_s) return *o.duration_s;
  if (in.timesim.duration_s > 0.0) return in.timesim.duration_s;
  if (decay) return 8.0 / decay->mode.damped_frequency_hz;
  throw deck::DeckError(in.deck_end, "DURATION", "",
                        "no duration: give a DURATION card (or --duration)");
}

// The run's output times, at most timesim::kMaxOutputTimes, checked before allocating.
std::vector<double> OutputTimes(const TimesimOptions& o, const TimesimRun& run, bool decay) {
  const double count = run.duration_s / run.output_step_s;
  if (!(count <= timesim::kMaxOutputTimes)) {
    const std::string source = o.duration_s ? "--duration (or the T of --speed-ramp V0:V1:T)"
                               : decay      ? "--compare-decay (8 periods of the mode)"
                                            : "DURATION";
    throw std::invalid_argument(fmt::format(
        "{}: {:.6g} s at an output step of {:.6g} s needs {:.3g} output times; the limit is {:.0e}",
        source, run.duration_s, run.output_step_s, count, timesim::kMaxOutputTimes));
  }
  const int steps = static_cast<int>(std::ceil(count - 1e-9));
  std::vector<double> times(steps + 1);
  for (int k = 0; k <= steps; ++k) times[k] = std::min(run.duration_s, k * run.output_step_s);
  return times;
}

// Every rigid DOF, and every body's lateral position relative to the track centre line.
void RecordMotion(const general_vehicle::VehicleInputs& in, const general_vehicle::GeneralVehicle& gv,
                  const timesim::VehicleOde& ode, const timesim::TimeHistory& h,
                  const internal::Track& track, double x_lead, TimesimRun* run) {
  const model::Vehicle& v = gv.vehicle;
  std::vector<int> rigid;
  for (int i = 0; i < v.num_dofs(); ++i) {
    if (v.dofs()[i].kind != model::DofKind::kInternalNode) {
      rigid.push_back(i);
      run->dof_names.push_back(v.dofs()[i].name);
    }
  }
  run->q.resize(static_cast<Eigen::Index>(rigid.size()), static_cast<Eigen::Index>(h.times_s.size()));
  for (const general_vehicle::VehicleBodyInput& b : in.bodies) run->lateral_names.push_back(b.name);
  run->lateral_relative.resize(static_cast<Eigen::Index>(in.bodies.size()), static_cast<Eigen::Index>(h.times_s.size()));
  for (size_t k = 0; k < h.times_s.size(); ++k) {
    Eigen::VectorXd q, qd;
    ode.Expand(h.times_s[k], h.states.col(k), &q, &qd);
    for (size_t i = 0; i < rigid.size(); ++i) run->q(i, k) = q[rigid[i]];
    const double s = track.Path(h.times_s[k]);
    for (size_t b = 0; b < in.bodies.size(); ++b) {
      const int body = gv.body_index[b];
      const int yd = v.BodyDof(body, model::Axis::kY);
      double delta, slope;
      track.At(psd::Irregularity::kAlignment, s - (x_lead - v.body(body).position_m.x()), &delta, &slope);
      run->lateral_relative(b, k) = (yd >= 0 ? q[yd] : 0.0) - delta;
    }
  }
}

// Wheel–rail quantities of the nonlinear profile contact elements.
void RecordWheelRail(const model::Vehicle& v, const timesim::VehicleOde& ode, const timesim::TimeHistory& h,
                     TimesimRun* run) {
  std::vector<const model::ProfileWheelsetContact*> contacts;
  for (const auto& e : v.elements()) {
    if (const auto* c = dynamic_cast<const model::ProfileWheelsetContact*>(e.get())) contacts.push_back(c);
  }
  if (contacts.empty()) return;
  const Eigen::Index nt = static_cast<Eigen::Index>(h.times_s.size()), nw = 2 * static_cast<Eigen::Index>(contacts.size());
  for (Eigen::MatrixXd* m : {&run->wheel_y, &run->wheel_q, &run->wheel_xi, &run->wheel_eta, &run->wheel_phi,
                             &run->wheel_delta, &run->wheel_tread_n, &run->wheel_flange_n}) {
    m->resize(nw, nt);
  }
  run->axle_sum_y.resize(static_cast<Eigen::Index>(contacts.size()), nt);
  for (const model::ProfileWheelsetContact* c : contacts) {
    const std::string& ws = v.body(c->wheelset()).name;
    run->wheel_names.push_back(ws + ".left");
    run->wheel_names.push_back(ws + ".right");
    run->axle_names.push_back(ws);
    run->prudhomme_limit_n.push_back(1e4 + 2.0 * c->parameters().wheel_load_n / 3.0);
    run->static_wheel_load_n.push_back(c->parameters().wheel_load_n);
  }
  Eigen::VectorXd u(v.num_inputs()), ud(v.num_inputs());
  for (Eigen::Index k = 0; k < nt; ++k) {
    Eigen::VectorXd q, qd;
    const double t = h.times_s[static_cast<size_t>(k)];
    ode.Expand(t, h.states.col(k), &q, &qd);
    u.setZero();
    ud.setZero();
    ode.Inputs(t, &u, &ud);
    std::vector<model::CurveBodyFrame> frames;
    const model::ElementState es{q, qd, u, ud, ode.Speed(t), ode.Frames(t, &frames)};
    for (size_t i = 0; i < contacts.size(); ++i) {
      const model::ProfileContactEvaluation e = contacts[i]->Evaluate(v, es);
      double sum = 0.0;
      for (int w = 0; w < 2; ++w) {
        const model::ProfileWheelContactState& st = e.wheel[w];
        const Eigen::Index r = 2 * static_cast<Eigen::Index>(i) + w;
        // Force on the rail = − force on the wheel (the edge spring with the flange beyond it).
        const double y = -e.LateralForceOnWheel(w);
        run->wheel_y(r, k) = y;
        run->wheel_q(r, k) = st.vertical_force_n;   // the rail's whole vertical force (Y/Q)
        run->wheel_xi(r, k) = st.xi;
        run->wheel_eta(r, k) = st.eta;
        run->wheel_phi(r, k) = st.phi_per_m;
        run->wheel_delta(r, k) = st.contact_angle_rad;
        run->wheel_tread_n(r, k) = run->wheel_flange_n(r, k) = 0.0;
        for (int p = 0; p < st.num_patches; ++p) {
          (st.patch[p].kind == 1 ? run->wheel_flange_n : run->wheel_tread_n)(r, k) += st.patch[p].normal_force_n;
        }
        sum += y;
      }
      run->axle_sum_y(static_cast<Eigen::Index>(i), k) = sum;
    }
  }
}

// EN 14363's quantities of the wheel–rail histories (analysis/en14363_assessment.h) at the
// radius R (m, +∞ straight); a warning instead when the run cannot be assessed.
void AssessRunningSafety(double radius_m, TimesimRun* run) {
  if (run->wheel_names.empty() || run->times_s.size() < 2) return;
  analysis::En14363Input e;
  e.time_s = run->times_s;
  e.distance_m = run->path_m;
  e.curve_radius_m = radius_m;
  for (size_t a = 0; a < run->axle_names.size(); ++a) {
    analysis::En14363Wheelset w;
    w.name = run->axle_names[a];
    const Eigen::Index l = 2 * static_cast<Eigen::Index>(a), r = l + 1;
    for (Eigen::Index k = 0; k < run->wheel_y.cols(); ++k) {
      w.left.lateral_force_n.push_back(run->wheel_y(l, k));
      w.left.vertical_force_n.push_back(run->wheel_q(l, k));
      w.right.lateral_force_n.push_back(run->wheel_y(r, k));
      w.right.vertical_force_n.push_back(run->wheel_q(r, k));
      w.sum_lateral_force_n.push_back(run->axle_sum_y(static_cast<Eigen::Index>(a), k));
    }
    w.left.static_load_n = w.right.static_load_n = run->static_wheel_load_n[a];
    e.wheelsets.push_back(std::move(w));
  }
  try {
    run->en14363 = analysis::AssessEn14363(e);
  } catch (const std::invalid_argument& ex) {
    run->warnings.push_back(std::string("EN 14363 quantities not assessed: ") + ex.what());
  }
}

// The layout's gauge widening range for the profile contacts' widened-gauge tables.
// @throws deck::DeckError at the RAIL card that widens most if it is beyond the tables' range.
void SetGaugeWideningRange(const general_vehicle::VehicleInputs& in, const track::TrackLayout& layout,
                           general_vehicle::GeneralVehicleOptions* gvo) {
  layout.GaugeWideningBounds(&gvo->min_gauge_widening_m, &gvo->max_gauge_widening_m);
  if (gvo->max_gauge_widening_m > contact::kMaxGaugeWideningM ||
      gvo->min_gauge_widening_m < -contact::kMaxGaugeNarrowingM) {
    // At the RAIL card of the largest lateral amplitude that widens (or the rail file).
    deck::SourceLocation where = in.layout.rail_file_where;
    double largest = -1.0;
    for (std::size_t i = 0; i < in.layout.rails.size() && i < in.layout.rails_where.size(); ++i) {
      const track::RailIrregularity& r = in.layout.rails[i];
      if (r.direction != track::RailDirection::kLateral || r.rail == track::RailSide::kBoth) continue;
      if (std::abs(r.amplitude_m) > largest) {
        largest = std::abs(r.amplitude_m);
        where = in.layout.rails_where[i];
      }
    }
    throw deck::DeckError(
        where, "RAIL", "",
        fmt::format("the rails' gauge widening reaches {:.4g} … {:.4g} mm (the sum of the RAIL cards' and the "
                    "rail file's extremes); the contact is tabulated for widenings up to {:.4g} mm and "
                    "narrowings up to {:.4g} mm",
                    1e3 * gvo->min_gauge_widening_m, 1e3 * gvo->max_gauge_widening_m,
                    1e3 * contact::kMaxGaugeWideningM, 1e3 * contact::kMaxGaugeNarrowingM));
  }
}

// The SPEEDPOINT cards' profile of the plain run (null with --speed, --speed-ramp or no
// cards); run->speed_end_mps becomes its speed at the end. @throws std::invalid_argument for the
// comparisons, which need a constant speed.
std::shared_ptr<const track::SpeedProfile> MakeSpeedProfile(const general_vehicle::VehicleInputs& in,
                                                            const TimesimOptions& o, bool decay, TimesimRun* run) {
  if (o.speed_mps || o.speed_ramp || in.timesim.speed_profile_s_m.empty()) return nullptr;
  if (o.compare_psd || decay) {
    throw std::invalid_argument("--compare-psd and --compare-decay need a constant speed: give --speed "
                                "(the deck's SPEEDPOINT cards make a speed profile)");
  }
  auto profile = std::make_shared<const track::SpeedProfile>(SpeedProfileOf(in));
  run->speed_end_mps = profile->Speed(run->duration_s);
  return profile;
}

std::string DescribeSpeedProfile(const track::SpeedProfile& profile, const TimesimRun& run) {
  std::string points;
  for (std::size_t i = 0; i < profile.s_m().size(); ++i) {
    points += fmt::format("{}{:.6g} m: {:.4g} m/s", i ? ", " : "", profile.s_m()[i], profile.v_mps()[i]);
  }
  return fmt::format("; speed profile V(s) of the leading wheelset, linear between {} (s = {:.4g} m at the "
                     "end, {:.4g} m/s)", points, profile.Path(run.duration_s), run.speed_end_mps);
}

}  // namespace

TimesimRun RunTimesim(const general_vehicle::VehicleInputs& in, const TimesimOptions& o,
                      const timesim::OutputCallback& progress) {
  TimesimRun run;
  core::ScopedPhase setup_phase(&run.timings, "setup");
  run.title = core::ValidUtf8(in.title);   // checked before the run: every writer takes it
  general_vehicle::GeneralVehicleOptions gvo;
  gvo.nonlinear_profile_contact = !o.linear_contact;
  gvo.friction_coefficient = o.friction_coefficient;
  gvo.creep_law = o.creep_law;
  gvo.fastsim_grid = o.fastsim_grid;
  // A track layout (LAYOUT, SECTION, RAIL cards) takes precedence over a CURVE card: the
  // vehicle starts from its straight-track equilibrium and the moving frames carry it through
  // the layout; its gauge widening range gives the profile contacts their widened tables.
  const std::shared_ptr<const track::TrackLayout> layout = internal::MakeLayout(in);
  if (layout) SetGaugeWideningRange(in, *layout, &gvo);
  const general_vehicle::GeneralVehicle gv = general_vehicle::BuildGeneralVehicle(in, gvo);
  const bool nonlinear_contact = gvo.nonlinear_profile_contact && AnyProfileContact(in);
  SetUpRun(in, o, nonlinear_contact, &run);
  {
    std::ostringstream echo;
    PrintEquilibrium(echo, in, gv);
    run.equilibrium_text = echo.str();
    run.equilibrium = EquilibriumJson(in, gv);
  }
  // A CURVE card: the plain run is in that steady curve from t = 0 (entered at once: the
  // transitions of track layouts are not yet modelled), the car body's x held as in
  // quasi-static curving (the speed kept against the curving resistance).
  const bool steady_curve = in.curve.given && !layout;
  const model::Vehicle v = steady_curve
                               ? general_vehicle::VehicleInCurve(gv, {in.curve.radius_m, in.curve.cant_m, 0.0,
                                                                      in.curve.rail_distance_m})
                               : gv.vehicle;
  std::vector<int> held = gv.blocked_dofs;
  if (in.curve.given || layout) {
    const int speed_dof = general_vehicle::SpeedHoldingDof(gv);
    if (speed_dof >= 0) held.push_back(speed_dof);
  }
  Eigen::VectorXd q0 = InitialDisplacements(in, o, v), qd0 = Eigen::VectorXd::Zero(v.num_dofs());
  // Decay comparison: the least-damped oscillatory mode below FMAX as the initial state.
  setup_phase.Stop();
  std::optional<internal::DecayStart> decay;
  if (o.compare_decay) {
    decay = run.timings.Time("linearisation", [&] {
      return internal::PrepareDecay(in, o, gv, run.speed_start_mps, &q0, &qd0);
    });
  }
  if (!o.compare_frf_hz.empty()) {
    run.timings.Time("integration", [&] {
      internal::RunFrfComparison(in, o, gv, run.speed_start_mps, run.integrator, &run);
    });
    return run;
  }
  // A RAMP card makes the ramps the deck's default job; a command line asking for another
  // run (a speed, a duration, a comparison) overrides it.
  const bool other_job = o.speed_mps || o.speed_ramp || o.duration_s || o.compare_decay || o.compare_psd;
  if (o.critical_ramp || (in.timesim.ramp.given && !other_job)) {
    run.timings.Time("integration",
                     [&] { RunRampJob(in, o, gv, nonlinear_contact, progress, &run); });
    return run;
  }
  core::ScopedPhase track_phase(&run.timings, "setup");
  run.duration_s = Duration(in, o, decay ? &*decay : nullptr);
  if (decay) {
    run.output_step_s = std::min(run.output_step_s, 1.0 / (40.0 * decay->mode.damped_frequency_hz));
  }
  const std::vector<double> times = OutputTimes(o, run, decay.has_value());
  // SPEEDPOINT cards: the speed along the track (unless --speed or --speed-ramp).
  const std::shared_ptr<const track::SpeedProfile> profile = MakeSpeedProfile(in, o, decay.has_value(), &run);
  const std::shared_ptr<internal::Track> track = internal::MakeTrack(
      in, o, gv, run.speed_start_mps, run.speed_end_mps, run.duration_s, &run.track_description, profile);
  if (profile) run.track_description += DescribeSpeedProfile(*profile, run);
  const double x_lead = internal::LeadingWheelsetX(gv);
  track->layout = layout;
  if (layout) {
    run.track_description += "; track layout (s of the leading wheelset, car body x held):\n" + layout->Describe();
    if (in.curve.given) run.track_description += "  (the CURVE card is for railfreq-curving and -stability)\n";
  } else if (in.curve.given) {
    run.track_description += fmt::format("; in a steady curve R = {} m, cant {} mm from t = 0 (car body x held)",
                                         in.curve.radius_m, 1e3 * in.curve.cant_m);
  }
  timesim::VehicleOde ode(v, held, internal::WheelsetTrackInputs(track, gv.track_inputs, x_lead),
                          [track](double t) { return track->Speed(t); });
  if (layout) {
    auto frames = std::make_shared<const timesim::LayoutFrames>(v, layout);
    ode.SetTrackFrames([frames, track, x_lead](double t, std::vector<model::CurveBodyFrame>* out) {
      frames->Compute(track->Path(t) - x_lead, track->Speed(t), track->Acceleration(t), out);
    });
  }

  track_phase.Stop();

  // Integrate.
  core::ScopedPhase integration_phase(&run.timings, "integration");
  const timesim::TimeHistory h = timesim::Integrate(ode, ode.State(q0, qd0), times, run.integrator, progress);
  if (!h.ok()) throw core::NumericalError(h.status, h.message);
  run.stats = h.stats;
  run.wall_time_s = h.wall_time_s;
  run.times_s = h.times_s;
  RecordMotion(in, gv, ode, h, *track, x_lead, &run);
  RecordWheelRail(v, ode, h, &run);
  run.layout_run = layout != nullptr;
  for (double t : h.times_s) run.path_m.push_back(track->Path(t));
  double radius = INFINITY;
  if (layout) {
    for (const track::LayoutPoint& p : layout->points()) {
      if (p.curvature_1_per_m != 0.0) radius = std::min(radius, 1.0 / std::abs(p.curvature_1_per_m));
    }
  } else if (in.curve.given) {
    radius = std::abs(in.curve.radius_m);
  }
  AssessRunningSafety(radius, &run);
  integration_phase.Stop();
  if (o.compare_psd || decay) {
    core::ScopedPhase comparison_phase(&run.timings, "comparison");
    if (o.compare_psd) {
      if (track->random.empty()) throw std::invalid_argument("--compare-psd needs a random track (PSD card or --track)");
      if (o.speed_ramp) throw std::invalid_argument("--compare-psd needs a constant speed");
      internal::ComparePsd(in, gv, *track, &run);
    }
    if (decay) internal::CompareDecay(*decay, o, &run);
  }
  return run;
}

}  // namespace railfreq::studies
