#include "railfreq/studies/timesim_study.h"

#include <algorithm>
#include <cctype>
#include <cmath>
#include <memory>
#include <stdexcept>

#include <fmt/format.h>
#include <fmt/ostream.h>
#include <nlohmann/json.hpp>

#include "railfreq/analysis/complex_modes.h"
#include "railfreq/analysis/frequency_response.h"
#include "railfreq/analysis/mode_labels.h"
#include "railfreq/analysis/random_response.h"
#include "railfreq/core/numerical_error.h"
#include "railfreq/core/text.h"
#include "railfreq/deck/deck_error.h"
#include "railfreq/general_vehicle/general_vehicle.h"
#include "railfreq/model/profile_wheelset_contact.h"
#include "railfreq/psd/spectral_integrals.h"
#include "railfreq/psd/tabulated_realisation.h"
#include "railfreq/psd/track_realisation.h"
#include "railfreq/psd/track_spectrum_spec.h"
#include "railfreq/psd/welch_psd.h"
#include "railfreq/report/svg_plot.h"
#include "railfreq/studies/psd_study.h"
#include "railfreq/studies/stability_study.h"
#include "railfreq/timesim/harmonic_fit.h"

namespace railfreq::studies {
namespace {

constexpr double kDefaultOutputStep = 0.002;
constexpr int kRandomHarmonics = 2000;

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
  // Tabulates every random component over [s_min, s_max] at λ_min/40 (psd/tabulated_realisation.h).
  void Tabulate(double s_min, double s_max, double min_wavelength_m) {
    tables.clear();
    for (const auto& [c, r] : random) tables.emplace_back(r, s_min, s_max, min_wavelength_m / 40.0);
  }
  double Speed(double t) const { return v0 + (v1 - v0) * std::clamp(t / duration, 0.0, 1.0); }
  double Path(double t) const {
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
  }
};

using core::Upper;

}  // namespace

std::pair<double, double> ParseSpeedRamp(const std::string& text, std::optional<double>* duration_s) {
  const size_t c = text.find(':');
  if (c == std::string::npos) {
    throw std::invalid_argument(fmt::format("--speed-ramp: expected V0:V1[:T], got '{}'", text));
  }
  const size_t c2 = text.find(':', c + 1);
  const std::string v1 = c2 == std::string::npos ? text.substr(c + 1) : text.substr(c + 1, c2 - c - 1);
  if (c2 != std::string::npos) {
    const std::string t = text.substr(c2 + 1);
    size_t pos = 0;
    double d = 0.0;
    try {
      d = std::stod(t, &pos);
    } catch (const std::exception&) {
      pos = 0;
    }
    if (pos == 0 || pos != t.size() || !(d > 0.0) || !std::isfinite(d)) {
      throw std::invalid_argument(fmt::format("--speed-ramp: T must be a duration > 0 (s), got '{}'", t));
    }
    if (duration_s) *duration_s = d;
  }
  return {ParseSpeedWithUnit(text.substr(0, c), "--speed-ramp V0"), ParseSpeedWithUnit(v1, "--speed-ramp V1")};
}

void ParseRampSpeeds(const std::string& text, CriticalRampOptions* ramp) {
  const size_t a = text.find(':'), b = a == std::string::npos ? a : text.find(':', a + 1);
  if (b == std::string::npos || text.find(':', b + 1) != std::string::npos) {
    throw std::invalid_argument(fmt::format("--ramp-speeds: expected VMIN:VUP:VMAX, got '{}'", text));
  }
  ramp->v_min_mps = ParseSpeedWithUnit(text.substr(0, a), "--ramp-speeds VMIN");
  ramp->v_up_start_mps = ParseSpeedWithUnit(text.substr(a + 1, b - a - 1), "--ramp-speeds VUP");
  ramp->v_max_mps = ParseSpeedWithUnit(text.substr(b + 1), "--ramp-speeds VMAX");
}

std::pair<std::string, double> ParseInitial(const std::string& text) {
  const size_t e = text.find('=');
  if (e == std::string::npos || e == 0) {
    throw std::invalid_argument(fmt::format("--initial: expected NAME=VALUE, got '{}'", text));
  }
  size_t pos = 0;
  double v = 0.0;
  try {
    v = std::stod(text.substr(e + 1), &pos);
  } catch (const std::exception&) {
    pos = 0;
  }
  if (pos == 0 || pos != text.size() - e - 1 || !std::isfinite(v)) {
    throw std::invalid_argument(fmt::format("--initial: '{}' is not a number (m or rad)", text.substr(e + 1)));
  }
  return {text.substr(0, e), v};
}

bool MeasureDecay(const std::vector<double>& t, const std::vector<double>& y, double* f, double* zeta,
                  int* cycles) {
  std::vector<double> tm, am;
  for (size_t i = 1; i + 1 < y.size(); ++i) {
    if (y[i] > y[i - 1] && y[i] >= y[i + 1] && y[i] > 0.0) {
      // Parabola through the three samples.
      const double d = y[i - 1] - 2 * y[i] + y[i + 1];
      const double p = d != 0.0 ? 0.5 * (y[i - 1] - y[i + 1]) / d : 0.0;
      const double h = t[i + 1] - t[i];
      tm.push_back(t[i] + p * h);
      am.push_back(y[i] - 0.25 * (y[i - 1] - y[i + 1]) * p);
    }
  }
  if (tm.size() < 3) return false;
  const int n = static_cast<int>(tm.size());
  *f = (n - 1) / (tm.back() - tm.front());
  const double delta = std::log(am.front() / am.back()) / (n - 1);
  *zeta = delta / std::sqrt(4 * M_PI * M_PI + delta * delta);
  *cycles = n;
  return true;
}

namespace {

// --compare-frf: per frequency, the harmonic steady state of the car body's lateral or vertical
// displacement from rest (spin-up until the least-damped mode has decayed by 1e-4) against
// the transfer function of the same model linearised at V.
void RunFrfComparison(const general_vehicle::VehicleInputs& in, const TimesimOptions& o, const general_vehicle::GeneralVehicle& gv,
                      double speed, const timesim::IntegratorOptions& io, TimesimRun* run) {
  const model::Vehicle& v = gv.vehicle;
  psd::Irregularity comp;
  if (o.frf_component == "alignment") comp = psd::Irregularity::kAlignment;
  else if (o.frf_component == "vertical") comp = psd::Irregularity::kVertical;
  else if (o.frf_component == "cross-level") comp = psd::Irregularity::kCrossLevel;
  else throw std::invalid_argument("--frf-component: alignment, vertical or cross-level, got '" + o.frf_component + "'");
  int car = -1;
  for (size_t b = 0; b < in.bodies.size(); ++b) {
    if (in.bodies[b].role == general_vehicle::VehicleBodyRole::kCarBody) {
      car = gv.body_index[b];
      break;
    }
  }
  if (car < 0) throw std::invalid_argument("--compare-frf: the deck has no ROLE=CARBODY body");
  const model::Axis axis = comp == psd::Irregularity::kVertical ? model::Axis::kZ : model::Axis::kY;
  const int out = v.BodyDof(car, axis);
  if (out < 0) throw std::invalid_argument("--compare-frf: the car body has no such DOF");
  run->frf_output = fmt::format("{} per unit {} ({})", v.dofs()[out].name, psd::ToString(comp),
                                comp == psd::Irregularity::kCrossLevel ? "m/rad" : "m/m");
  const linearize::LinearSystem sys = StabilitySystem(gv, speed, {});
  const analysis::ModesResult modes = analysis::ComputeModes(sys);
  if (!modes.ok()) throw core::NumericalError(modes.status, modes.message);
  double sigma = INFINITY;
  // Drift roots (free longitudinal motion, wheelset rotation: |λ| ≈ 0) are not excited by a
  // track sinusoid and are left out; every other root must decay.
  for (const analysis::Mode& m : modes.modes) {
    if (std::abs(m.eigenvalue) > 1e-3) sigma = std::min(sigma, -m.eigenvalue.real());
  }
  if (!(sigma > 0.0)) throw std::invalid_argument("--compare-frf: the linearised system is not stable at V");
  Eigen::VectorXd gains = Eigen::VectorXd::Zero(sys.num_inputs());
  for (const general_vehicle::GeneralWheelsetInputs& w : gv.track_inputs) {
    gains[comp == psd::Irregularity::kAlignment ? w.alignment
          : comp == psd::Irregularity::kVertical ? w.vertical : w.cross_level] = 1.0;
  }
  int out_row = -1;
  for (int i = 0; i < sys.num_dofs(); ++i) {
    if (sys.dof_names[i] == v.dofs()[out].name) out_row = i;
  }
  for (double f : o.compare_frf_hz) {
    if (!(f > 0.0)) throw std::invalid_argument("--compare-frf: frequencies must be > 0");
    const double w = 2 * M_PI * f;
    const Eigen::VectorXcd u_hat =
        o.frf_amplitude * gains.cast<std::complex<double>>().cwiseProduct(analysis::TrackInputPhasors(sys, f, speed));
    const analysis::FrequencyResponse fr = analysis::SolveFrequencyResponse(sys, {f}, [&](double) { return u_hat; });
    if (!fr.ok()) throw core::NumericalError(fr.status, fr.message);
    FrfComparison c;
    c.frequency_hz = f;
    c.linear = fr.q(out_row, 0) / o.frf_amplitude;
    const int spin = std::max(3, static_cast<int>(std::ceil(std::log(1e4) / sigma * f)));
    c.spin_up_periods = spin;
    const int per_period = 40, fit_periods = 3, total = (spin + fit_periods) * per_period;
    timesim::TrackInputs inputs = [u_hat, w](double t, Eigen::VectorXd* u, Eigen::VectorXd* ud) {
      const std::complex<double> e = std::exp(std::complex<double>(0, w * t));
      for (Eigen::Index j = 0; j < u_hat.size(); ++j) {
        (*u)[j] = (u_hat[j] * e).real();
        (*ud)[j] = (std::complex<double>(0, w) * u_hat[j] * e).real();
      }
    };
    const timesim::VehicleOde ode(v, gv.blocked_dofs, inputs, [speed](double) { return speed; });
    std::vector<double> t(total + 1);
    for (int k = 0; k <= total; ++k) t[k] = k / (per_period * f);
    const timesim::TimeHistory h = timesim::Integrate(ode, Eigen::VectorXd::Zero(ode.size()), t, io);
    if (!h.ok()) throw core::NumericalError(h.status, h.message);
    std::vector<double> tt, y;
    for (int k = spin * per_period; k <= total; ++k) {
      Eigen::VectorXd q, qd;
      ode.Expand(t[k], h.states.col(k), &q, &qd);
      tt.push_back(t[k]);
      y.push_back(q[out]);
    }
    c.time_domain = timesim::FitHarmonic(tt, y, w) / o.frf_amplitude;
    c.wall_time_s = h.wall_time_s;
    run->frf.push_back(c);
  }
}

}  // namespace

namespace {

// --compare-psd: frequency-domain PSD of the car body's y and z over the realised band
// against the time-domain record (rms after a 10 % spin-up; Welch, 16 segments).
void ComparePsd(const general_vehicle::VehicleInputs& in, const general_vehicle::GeneralVehicle& gv, const Track& track, TimesimRun* run) {
  const model::Vehicle& v = gv.vehicle;
  const double speed = run->speed_start_mps;
  int car = -1;
  for (size_t b = 0; b < in.bodies.size(); ++b) {
    if (in.bodies[b].role == general_vehicle::VehicleBodyRole::kCarBody) {
      car = gv.body_index[b];
      break;
    }
  }
  if (car < 0) throw std::invalid_argument("--compare-psd: the deck has no ROLE=CARBODY body");
  const linearize::LinearSystem sys = StabilitySystem(gv, speed, {});
  // Realised band (all components share the options).
  const psd::TrackRealisation& r0 = *track.random.front().second;
  const double f_lo = speed / r0.realised_max_wavelength_m(), f_hi = speed / r0.realised_min_wavelength_m();
  run->psd_band_lo_hz = f_lo;
  run->psd_band_hi_hz = f_hi;
  std::vector<analysis::RandomComponent> comps;
  for (const auto& [c, real] : track.random) {
    analysis::RandomComponent rc;
    rc.name = psd::ToString(c);
    rc.gains = Eigen::VectorXd::Zero(sys.num_inputs());
    for (const general_vehicle::GeneralWheelsetInputs& w : gv.track_inputs) {
      rc.gains[c == psd::Irregularity::kAlignment ? w.alignment
               : c == psd::Irregularity::kVertical ? w.vertical : w.cross_level] = 1.0;
    }
    std::shared_ptr<psd::TrackRealisation> keep = real;
    // The realisation's own (discretised) spectrum: S(Ω) = a_k²/(2ΔΩ) per rad/m in the cell
    // of harmonic k, 0 outside the realised band.
    rc.temporal_psd = [keep, speed](double f) {
      const double omega = 2 * M_PI * f / speed, dw = keep->delta_omega_rad_per_m();
      const Eigen::VectorXd& w = keep->wavenumbers_rad_per_m();
      const Eigen::VectorXd& a = keep->amplitudes();
      if (omega < w[0] - 0.5 * dw || omega > w[w.size() - 1] + 0.5 * dw) return 0.0;
      const Eigen::Index k = std::clamp<Eigen::Index>(
          static_cast<Eigen::Index>(std::llround((omega - w[0]) / dw)), 0, w.size() - 1);
      // S(Ω) per rad/m = a_k²/(2ΔΩ); temporal S_t(f) = S(Ω)·2π/V... per Hz: S(Ω) dΩ = S_t df.
      return a[k] * a[k] / (2 * dw) * (2 * M_PI / speed);
    };
    comps.push_back(rc);
  }
  const int nf = 400;
  std::vector<double> f(nf);
  for (int k = 0; k < nf; ++k) f[k] = f_lo * std::pow(f_hi / f_lo, static_cast<double>(k) / (nf - 1));
  std::vector<analysis::RandomOutput> outs;
  std::vector<std::string> names;
  for (model::Axis a : {model::Axis::kY, model::Axis::kZ}) {
    const int d = v.BodyDof(car, a);
    if (d < 0) continue;
    analysis::RandomOutput o;
    o.map.name = v.dofs()[d].name;
    o.map.Cq = Eigen::RowVectorXd::Zero(sys.num_dofs());
    for (int i = 0; i < sys.num_dofs(); ++i) {
      if (sys.dof_names[i] == v.dofs()[d].name) o.map.Cq[i] = 1.0;
    }
    outs.push_back(o);
    names.push_back(v.dofs()[d].name);
  }
  const analysis::RandomResponse rr = analysis::SolveRandomResponse(sys, outs, f, comps, speed);
  if (!rr.ok()) throw core::NumericalError(rr.status, rr.message);
  const size_t start = run->times_s.size() / 10;
  const double dt = run->output_step_s;
  for (size_t o = 0; o < outs.size(); ++o) {
    PsdComparison c;
    c.output = names[o];
    std::vector<double> g(nf);
    for (int k = 0; k < nf; ++k) g[k] = rr.psd(o, k);
    c.rms_linear = psd::Rms(f, g, f_lo, f_hi);
    const auto it = std::find(run->dof_names.begin(), run->dof_names.end(), names[o]);
    std::vector<double> y;
    for (size_t k = start; k < run->times_s.size(); ++k) y.push_back(run->q(it - run->dof_names.begin(), k));
    double mean = 0.0;
    for (double x : y) mean += x;
    mean /= y.size();
    double ms = 0.0;
    for (double x : y) ms += (x - mean) * (x - mean);
    c.rms_time = std::sqrt(ms / y.size());
    double s2 = 0.0, s1 = 0.0;
    for (int k = 0; k + 1 < nf; ++k) {
      s1 += 0.5 * (g[k] + g[k + 1]) * (f[k + 1] - f[k]);
      s2 += 0.5 * (g[k] * g[k] + g[k + 1] * g[k + 1]) * (f[k + 1] - f[k]);
    }
    const double record = dt * y.size();
    c.gaussian_rms_se = 0.5 / std::sqrt(s1 * s1 / s2 * record);
    psd::WelchOptions wo;
    wo.segment_length = std::max(16, static_cast<int>(y.size() / 8));
    const psd::WelchPsd wp = psd::EstimateWelchPsd(y, 1.0 / dt, wo);
    // Mean of P_Welch/S over the bins where S is within 1 % of its peak (elsewhere the Hann
    // window's leakage from the peak dominates a steeply falling spectrum).
    const double peak = *std::max_element(g.begin(), g.end());
    double ratio = 0.0;
    int bins = 0;
    for (size_t k = 1; k < wp.frequencies_hz.size(); ++k) {
      const double fk = wp.frequencies_hz[k];
      if (fk < f_lo || fk > f_hi) continue;
      const double sl = psd::InterpolatePsd(f, g, fk);
      if (!(sl >= 0.01 * peak)) continue;
      ratio += wp.psd[k] / sl;
      ++bins;
    }
    c.welch_mean_ratio = bins > 0 ? ratio / bins : 0.0;
    c.welch_bins = bins;
    c.welch_dof = wp.equivalent_dof;
    run->psd.push_back(c);
  }
}

}  // namespace

TimesimRun RunTimesim(const general_vehicle::VehicleInputs& in, const TimesimOptions& o,
                      const timesim::OutputCallback& progress) {
  TimesimRun run;
  run.title = in.title;
  general_vehicle::GeneralVehicleOptions gvo;
  gvo.nonlinear_profile_contact = !o.linear_contact;
  gvo.friction_coefficient = o.friction_coefficient;
  const general_vehicle::GeneralVehicle gv = general_vehicle::BuildGeneralVehicle(in, gvo);
  bool any_profile = false;
  for (const general_vehicle::VehicleContactInput& c : in.contacts) any_profile |= c.type == general_vehicle::VehicleContactInput::Type::kProfile;
  run.contact_description =
      any_profile && !o.linear_contact
          ? fmt::format("nonlinear profile contact (tables, Shen-Hedrick-Elkins, mu = {:.3g}, "
                        "contact-angle spin off)", o.friction_coefficient)
          : "quasi-linear contact of the linear analyses (linear creep)";
  const model::Vehicle& v = gv.vehicle;
  // Speed.
  if (o.speed_ramp) {
    run.speed_start_mps = o.speed_ramp->first;
    run.speed_end_mps = o.speed_ramp->second;
  } else if (o.speed_mps || in.design_speed_mps > 0.0) {
    run.speed_start_mps = run.speed_end_mps = o.speed_mps.value_or(in.design_speed_mps);
  } else {
    throw std::invalid_argument("no speed: give a SPEED card, --speed or --speed-ramp");
  }
  run.output_step_s = in.timesim.output_step_s > 0.0 ? in.timesim.output_step_s : kDefaultOutputStep;
  if (o.relative_tolerance) run.integrator.relative_tolerance = *o.relative_tolerance;
  run.integrator.method = o.method;
  // 1e-7 m (0.1 µm) suits mm-scale motions; a free decay is measured down to ~1e-3 of its
  // initial amplitude, so --compare-decay tightens it to 1e-6 of that amplitude.
  run.integrator.absolute_tolerance_m = o.absolute_tolerance_m.value_or(
      o.compare_decay ? std::min(1e-7, 1e-6 * o.decay_amplitude) : 1e-7);

  // Initial state.
  Eigen::VectorXd q0 = Eigen::VectorXd::Zero(v.num_dofs()), qd0 = q0;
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

  // Decay comparison: the least-damped oscillatory mode below FMAX as the initial state.
  std::optional<analysis::Mode> decay_mode;
  linearize::LinearSystem decay_sys;   // the linearised model of the decay comparison
  std::string decay_label;
  if (o.compare_decay) {
    if (o.speed_ramp) throw std::invalid_argument("--compare-decay needs a constant speed");
    decay_sys = StabilitySystem(gv, run.speed_start_mps, {});
    const linearize::LinearSystem& sys = decay_sys;
    const analysis::ModesResult modes = analysis::ComputeModes(sys);
    if (!modes.ok()) throw core::NumericalError(modes.status, modes.message);
    const analysis::ModeLabeling labeling = general_vehicle::LabelingFor(gv, sys);
    const std::string filter = Upper(o.decay_mode_filter);
    for (const analysis::Mode& m : modes.modes) {
      if (m.damped_frequency_hz < 0.05 || m.damped_frequency_hz > in.max_mode_frequency_hz) continue;
      const std::string label = analysis::LabelMode(m, sys.M, labeling);
      if (!filter.empty() && Upper(label).find(filter) == std::string::npos) continue;
      if (!decay_mode || m.damping_ratio < decay_mode->damping_ratio) {
        decay_mode = m;
        decay_label = label;
      }
    }
    if (!decay_mode) {
      throw std::invalid_argument(fmt::format("--compare-decay: no oscillatory mode below FMAX{}",
                                              filter.empty() ? "" : " whose label contains '" + o.decay_mode_filter + "'"));
    }
    q0.setZero();
    qd0.setZero();
    for (int i = 0; i < sys.num_dofs(); ++i) {
      const int d = v.DofIndex(sys.dof_names[i]);
      q0[d] = o.decay_amplitude * decay_mode->shape[i].real();
      qd0[d] = o.decay_amplitude * (decay_mode->eigenvalue * decay_mode->shape[i]).real();
    }
  }
  if (!o.compare_frf_hz.empty()) {
    RunFrfComparison(in, o, gv, run.speed_start_mps, run.integrator, &run);
    return run;
  }
  // A RAMP card makes the ramps the deck's default job; a command line asking for another
  // run (a speed, a duration, a comparison) overrides it.
  const bool other_job = o.speed_mps || o.speed_ramp || o.duration_s || o.compare_decay || o.compare_psd;
  if (o.critical_ramp || (in.timesim.ramp.given && !other_job)) {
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
    std::optional<general_vehicle::GeneralVehicle> deck_linear;
    if (gvo.nonlinear_profile_contact && any_profile) deck_linear = general_vehicle::BuildGeneralVehicle(in, {});
    run.critical_ramp = RunCriticalRamp(in, gv, deck_linear ? &*deck_linear : nullptr, ro, run.integrator, progress);
    run.track_description = "straight perfect track";
    for (const RampRecord* r : {run.critical_ramp->down ? &*run.critical_ramp->down : nullptr,
                                run.critical_ramp->up ? &*run.critical_ramp->up : nullptr}) {
      if (!r) continue;
      run.stats.steps += r->stats.steps;
      run.stats.rhs_evaluations += r->stats.rhs_evaluations;
      run.stats.jacobian_evaluations += r->stats.jacobian_evaluations;
      run.stats.error_test_failures += r->stats.error_test_failures;
      run.wall_time_s += r->wall_time_s;
      if (!r->times_s.empty()) run.duration_s += r->times_s.back();   // simulated time of both ramps
    }
    run.speed_start_mps = run.critical_ramp->v_max_mps;
    run.speed_end_mps = run.critical_ramp->v_min_mps;
    for (const std::string& w : run.critical_ramp->warnings) run.warnings.push_back(w);
    if (!(gvo.nonlinear_profile_contact && any_profile) && run.critical_ramp->down) {
      run.warnings.push_back(
          "the contact is linear (no TYPE=PROFILE contact, or --linear-contact): there is no limit cycle, "
          "the ramp down's loss speed only marks the linear decay, not a nonlinear critical speed");
    }
    return run;
  }
  // Duration.
  if (o.duration_s) {
    run.duration_s = *o.duration_s;
  } else if (in.timesim.duration_s > 0.0) {
    run.duration_s = in.timesim.duration_s;
  } else if (decay_mode) {
    run.duration_s = 8.0 / decay_mode->damped_frequency_hz;
  } else {
    throw std::invalid_argument("no duration: give a DURATION card or --duration");
  }
  if (decay_mode) {
    run.output_step_s = std::min(run.output_step_s, 1.0 / (40.0 * decay_mode->damped_frequency_hz));
  }

  // Track.
  auto track = std::make_shared<Track>();
  track->v0 = run.speed_start_mps;
  track->v1 = run.speed_end_mps;
  track->duration = run.duration_s;
  std::vector<std::string> described;
  if (in.timesim.has_shift) {
    track->shift = {in.timesim.shift_amplitude_m, in.timesim.shift_start_m, in.timesim.shift_length_m, true};
    described.push_back(fmt::format("lateral shift {:.4g} mm from s = {:.4g} m over {:.4g} m (cosine ramp)",
                                    in.timesim.shift_amplitude_m * 1e3, in.timesim.shift_start_m,
                                    in.timesim.shift_length_m));
  }
  const std::string spec_text = o.track_spec.value_or(in.psd.spec);
  if (!spec_text.empty()) {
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
  }
  run.track_description = described.empty() ? "straight perfect track" : fmt::format("{}", fmt::join(described, "; "));

  // Inputs per wheelset.
  double x_lead = -INFINITY;
  for (const general_vehicle::GeneralWheelsetInputs& w : gv.track_inputs) x_lead = std::max(x_lead, w.x_m);
  if (!track->random.empty()) {
    double x_min = x_lead, lambda = INFINITY;
    for (const general_vehicle::GeneralWheelsetInputs& w : gv.track_inputs) x_min = std::min(x_min, w.x_m);
    for (const model::Body& b : v.bodies()) x_min = std::min(x_min, b.position_m.x());
    for (const auto& [c, r] : track->random) lambda = std::min(lambda, r->realised_min_wavelength_m());
    track->Tabulate(-(x_lead - x_min) - 1.0, track->Path(run.duration_s) + 1.0, lambda);
  }
  const std::vector<general_vehicle::GeneralWheelsetInputs> wheelsets = gv.track_inputs;
  timesim::TrackInputs inputs = [track, wheelsets, x_lead](double t, Eigen::VectorXd* u, Eigen::VectorXd* ud) {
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
  const timesim::VehicleOde ode(v, gv.blocked_dofs, inputs, [track](double t) { return track->Speed(t); });

  // Integrate.
  const int steps = static_cast<int>(std::ceil(run.duration_s / run.output_step_s - 1e-9));
  std::vector<double> times(steps + 1);
  for (int k = 0; k <= steps; ++k) times[k] = std::min(run.duration_s, k * run.output_step_s);
  const timesim::TimeHistory h = timesim::Integrate(ode, ode.State(q0, qd0), times, run.integrator, progress);
  if (!h.ok()) throw core::NumericalError(h.status, h.message);
  run.stats = h.stats;
  run.wall_time_s = h.wall_time_s;
  run.times_s = h.times_s;
  std::vector<int> rigid;
  for (int i = 0; i < v.num_dofs(); ++i) {
    if (v.dofs()[i].kind != model::DofKind::kInternalNode) {
      rigid.push_back(i);
      run.dof_names.push_back(v.dofs()[i].name);
    }
  }
  run.q.resize(static_cast<Eigen::Index>(rigid.size()), static_cast<Eigen::Index>(h.times_s.size()));
  for (const general_vehicle::VehicleBodyInput& b : in.bodies) run.lateral_names.push_back(b.name);
  run.lateral_relative.resize(static_cast<Eigen::Index>(in.bodies.size()), static_cast<Eigen::Index>(h.times_s.size()));
  for (size_t k = 0; k < h.times_s.size(); ++k) {
    Eigen::VectorXd q, qd;
    ode.Expand(h.times_s[k], h.states.col(k), &q, &qd);
    for (size_t i = 0; i < rigid.size(); ++i) run.q(i, k) = q[rigid[i]];
    const double s = track->Path(h.times_s[k]);
    for (size_t b = 0; b < in.bodies.size(); ++b) {
      const int body = gv.body_index[b];
      const int yd = v.BodyDof(body, model::Axis::kY);
      double delta, slope;
      track->At(psd::Irregularity::kAlignment, s - (x_lead - v.body(body).position_m.x()), &delta, &slope);
      run.lateral_relative(b, k) = (yd >= 0 ? q[yd] : 0.0) - delta;
    }
  }
  // Wheel–rail quantities of the nonlinear profile contact elements.
  std::vector<const model::ProfileWheelsetContact*> contacts;
  for (const auto& e : v.elements()) {
    if (const auto* c = dynamic_cast<const model::ProfileWheelsetContact*>(e.get())) contacts.push_back(c);
  }
  if (!contacts.empty()) {
    const Eigen::Index nt = static_cast<Eigen::Index>(h.times_s.size()), nw = 2 * static_cast<Eigen::Index>(contacts.size());
    for (Eigen::MatrixXd* m : {&run.wheel_y, &run.wheel_q, &run.wheel_xi, &run.wheel_eta, &run.wheel_phi}) m->resize(nw, nt);
    run.axle_sum_y.resize(static_cast<Eigen::Index>(contacts.size()), nt);
    for (const model::ProfileWheelsetContact* c : contacts) {
      std::string ws = c->name();
      if (ws.size() > 8 && ws.compare(ws.size() - 8, 8, ".contact") == 0) ws.resize(ws.size() - 8);
      run.wheel_names.push_back(ws + ".left");
      run.wheel_names.push_back(ws + ".right");
      run.axle_names.push_back(ws);
      run.prudhomme_limit_n.push_back(1e4 + 2.0 * c->parameters().wheel_load_n / 3.0);
    }
    Eigen::VectorXd u(v.num_inputs()), ud(v.num_inputs());
    for (Eigen::Index k = 0; k < nt; ++k) {
      Eigen::VectorXd q, qd;
      const double t = h.times_s[static_cast<size_t>(k)];
      ode.Expand(t, h.states.col(k), &q, &qd);
      u.setZero();
      ud.setZero();
      ode.Inputs(t, &u, &ud);
      const model::ElementState es{q, qd, u, ud, ode.Speed(t)};
      for (size_t i = 0; i < contacts.size(); ++i) {
        const model::ProfileContactEvaluation e = contacts[i]->Evaluate(v, es);
        double sum = 0.0;
        for (int w = 0; w < 2; ++w) {
          const model::ProfileWheelContactState& st = e.wheel[w];
          const Eigen::Index r = 2 * static_cast<Eigen::Index>(i) + w;
          // Force on the rail = − force on the wheel; the edge spring is shared out by side.
          double y = -st.lateral_force_n;
          if ((w == 0) == (e.edge_force_n > 0.0)) y -= e.edge_force_n;
          run.wheel_y(r, k) = y;
          run.wheel_q(r, k) = st.wheel_load_n;
          run.wheel_xi(r, k) = st.xi;
          run.wheel_eta(r, k) = st.eta;
          run.wheel_phi(r, k) = st.phi_per_m;
          sum += y;
        }
        run.axle_sum_y(static_cast<Eigen::Index>(i), k) = sum;
      }
    }
  }
  if (o.compare_psd) {
    if (track->random.empty()) throw std::invalid_argument("--compare-psd needs a random track (PSD card or --track)");
    if (o.speed_ramp) throw std::invalid_argument("--compare-psd needs a constant speed");
    ComparePsd(in, gv, *track, &run);
  }
  if (decay_mode) {
    // The dominant rigid DOF of the mode.
    int best = 0;
    double mag = -1.0;
    for (int i = 0; i < decay_mode->shape.size(); ++i) {
      if (std::abs(decay_mode->shape[i]) > mag) {
        mag = std::abs(decay_mode->shape[i]);
        best = i;
      }
    }
    const std::string dof = decay_sys.dof_names[best];
    const auto it = std::find(run.dof_names.begin(), run.dof_names.end(), dof);
    std::vector<double> y(run.times_s.size());
    for (size_t k = 0; k < y.size(); ++k) y[k] = run.q(it - run.dof_names.begin(), k);
    DecayComparison d;
    d.mode_label = decay_label;
    d.dof = dof;
    d.linear_frequency_hz = decay_mode->damped_frequency_hz;
    d.linear_damping_ratio = decay_mode->damping_ratio;
    d.amplitude = o.decay_amplitude;
    if (!MeasureDecay(run.times_s, y, &d.measured_frequency_hz, &d.measured_damping_ratio, &d.cycles)) {
      run.warnings.push_back("--compare-decay: fewer than 3 maxima in the record; lengthen --duration");
    } else if (std::abs(d.measured_frequency_hz / d.linear_frequency_hz - 1.0) > 0.25) {
      run.warnings.push_back(fmt::format(
          "--compare-decay: the measured frequency {:.4g} Hz is far from the mode's {:.4g} Hz: the "
          "record is not a single-mode decay (other modes excited, or the mode too heavily damped "
          "for {} maxima); the comparison is not meaningful",
          d.measured_frequency_hz, d.linear_frequency_hz, d.cycles));
    }
    run.decay = d;
  }
  return run;
}

namespace {

std::string Speed(const std::optional<double>& v) { return v ? fmt::format("{:.2f}", *v) : "-"; }
std::string Diff(const std::optional<double>& v, const std::optional<double>& ref) {
  return v && ref ? fmt::format("{:+.2f}%", 100 * (*v / *ref - 1)) : "";
}

void PrintCriticalRamp(std::ostream& out, const CriticalRampComparison& c) {
  fmt::print(out, "\nCRITICAL SPEED, LINEAR AGAINST THE RAMP METHOD (signal {}, rate {:.3g} m/s per s)\n",
             c.signal, c.rate_mps2);
  if (c.down) {
    fmt::print(out, "  ramp down: {:.4g} mm initial, {:.3g} s at {:.2f} m/s, then down to {:.2f} m/s "
                    "({} steps, {:.1f} s wall)\n", c.down_amplitude_m * 1e3, c.hold_s, c.v_max_mps,
               c.v_min_mps, c.down->stats.steps, c.down->wall_time_s);
  }
  if (c.up) {
    fmt::print(out, "  ramp up: {:.4g} mm initial at {:.2f} m/s, up to {:.2f} m/s (atol {:.2g} m; {} steps, "
                    "{:.1f} s wall)\n", c.up_amplitude_m * 1e3, c.v_up_start_mps, c.v_max_mps, c.up->atol_m,
               c.up->stats.steps, c.up->wall_time_s);
  }
  if (c.limit_cycle_amplitude_m > 0.0) {
    fmt::print(out, "  limit cycle at {:.2f} m/s: amplitude {:.3f} mm, {:.3f} Hz\n", c.v_max_mps,
               c.limit_cycle_amplitude_m * 1e3, c.limit_cycle_frequency_hz);
  }
  fmt::print(out, "  {:<46} {:>10} {:>12} {:>11}\n", "quantity", "linear", "time domain", "difference");
  const std::optional<double>& vl = c.linear_critical_mps;
  fmt::print(out, "  {:<46} {:>10} {:>12} {:>11}\n", "Hopf point: ramp-up envelope minimum (m/s)", Speed(vl),
             Speed(c.hopf_mps), Diff(c.hopf_mps, vl));
  if (c.hopf_mps) {
    fmt::print(out, "  {:<46} {:>10.3f} {:>12.3f} {:>11}\n", "  hunting frequency there (Hz)", c.linear_frequency_hz,
               c.hopf_frequency_hz, Diff(c.hopf_frequency_hz, c.linear_frequency_hz));
  }
  fmt::print(out, "  {:<46} {:>10} {:>12} {:>11}\n", "nonlinear critical speed: ramp down (m/s)", Speed(vl),
             Speed(c.nonlinear_critical_mps), Diff(c.nonlinear_critical_mps, vl));
  if (c.nonlinear_critical_mps) {
    fmt::print(out, "  {:<46} {:>10.3f} {:>12.3f} {:>11}\n", "  hunting frequency there (Hz)", c.linear_frequency_hz,
               c.nonlinear_frequency_hz, Diff(c.nonlinear_frequency_hz, c.linear_frequency_hz));
  }
  if (c.jump_mps) {
    fmt::print(out, "  {:<46} {:>10} {:>12} {:>11}\n", "jump to hunting: ramp up (m/s)", Speed(vl),
               Speed(c.jump_mps), Diff(c.jump_mps, vl));
  }
  if (!c.linear_mode.empty()) fmt::print(out, "  linear critical mode: {}\n", c.linear_mode);
  if (!c.deck_linear_contact.empty()) {
    fmt::print(out, "  'linear' is the time-domain model linearised at the centred wheelset (tangent of the contact tables).\n"
                    "  The deck's own linear analysis ({}):\n", c.deck_linear_contact);
    fmt::print(out, "  {:<46} {:>10} {:>12} {:>11}\n", "  nonlinear critical speed against it (m/s)",
               Speed(c.deck_linear_critical_mps), Speed(c.nonlinear_critical_mps),
               Diff(c.nonlinear_critical_mps, c.deck_linear_critical_mps));
    if (c.deck_linear_critical_mps && c.nonlinear_critical_mps) {
      fmt::print(out, "  {:<46} {:>10.3f} {:>12.3f} {:>11}\n", "  hunting frequency (Hz)", c.deck_linear_frequency_hz,
                 c.nonlinear_frequency_hz, Diff(c.nonlinear_frequency_hz, c.deck_linear_frequency_hz));
    }
  }
  fmt::print(out, "  (nonlinear critical speed: last cycle with at least 0.1 of the limit-cycle amplitude;\n"
                  "   both ramps are biased by the rate: halve it to see the bias)\n");
}

}  // namespace

void PrintTimesimReport(std::ostream& out, const TimesimRun& run) {
  fmt::print(out, "RAILFREQ-TIMESIM  nonlinear time integration (CVODE)\n{}\n\n", run.title);
  fmt::print(out, "Speed {:.4g}{} m/s; duration {:.4g} s, output every {:.4g} s; track: {}\n",
             run.speed_start_mps,
             run.speed_end_mps != run.speed_start_mps ? fmt::format(" -> {:.4g}", run.speed_end_mps) : "",
             run.duration_s, run.output_step_s, run.track_description);
  fmt::print(out, "Contact: {}\n", run.contact_description);
  fmt::print(out, "Integrator: {} rtol {:.3g}, atol {:.3g} m (rates /{:.3g} s); {} steps, {} RHS "
                  "evaluations, {} Jacobians, {} error-test failures; wall time {:.3f} s\n",
             run.integrator.method == timesim::Method::kBdf ? "CVODE BDF" : "CVODE Adams",
             run.integrator.relative_tolerance, run.integrator.absolute_tolerance_m,
             run.integrator.rate_time_scale_s, run.stats.steps, run.stats.rhs_evaluations,
             run.stats.jacobian_evaluations, run.stats.error_test_failures, run.wall_time_s);
  for (const std::string& w : run.warnings) fmt::print(out, "WARNING: {}\n", w);
  if (!run.times_s.empty()) fmt::print(out, "\nLateral position relative to the track centre line (mm): max |y - delta|, final\n");
  for (size_t b = 0; b < run.lateral_names.size() && !run.times_s.empty(); ++b) {
    const Eigen::RowVectorXd r = run.lateral_relative.row(b);
    fmt::print(out, "  {:<24} {:>10.4f} {:>10.4f}\n", run.lateral_names[b], r.cwiseAbs().maxCoeff() * 1e3,
               r[r.size() - 1] * 1e3);
  }
  if (!run.wheel_names.empty() && run.wheel_q.cols() > 0) {
    fmt::print(out, "\nWheel-rail forces (Y: wheel on rail, + left; Q: wheel load): maxima over the run\n");
    fmt::print(out, "  {:<24} {:>10} {:>10} {:>10} {:>8}\n", "wheel", "max|Y| kN", "min Q kN", "max Q kN", "max|Y/Q|");
    for (size_t w = 0; w < run.wheel_names.size(); ++w) {
      const Eigen::Index r = static_cast<Eigen::Index>(w);
      const Eigen::RowVectorXd yq = run.wheel_y.row(r).array() / run.wheel_q.row(r).array().max(1.0);
      fmt::print(out, "  {:<24} {:>10.2f} {:>10.2f} {:>10.2f} {:>8.3f}\n", run.wheel_names[w],
                 run.wheel_y.row(r).cwiseAbs().maxCoeff() / 1e3, run.wheel_q.row(r).minCoeff() / 1e3,
                 run.wheel_q.row(r).maxCoeff() / 1e3, yq.cwiseAbs().maxCoeff());
    }
    for (size_t a = 0; a < run.axle_names.size(); ++a) {
      fmt::print(out, "  {:<24} max|sum Y| {:>8.2f} kN (Prud'homme limit 10 + P/3 = {:.2f} kN)\n", run.axle_names[a],
                 run.axle_sum_y.row(static_cast<Eigen::Index>(a)).cwiseAbs().maxCoeff() / 1e3,
                 run.prudhomme_limit_n[a] / 1e3);
    }
  }
  if (!run.frf.empty()) {
    fmt::print(out, "\nFRF COMPARISON: {} (steady state from rest, 3 periods fitted)\n", run.frf_output);
    fmt::print(out, "  {:>8} {:>12} {:>12} {:>9} {:>10} {:>10} {:>9}\n", "f (Hz)", "|H| linear",
               "|H| time", "diff %", "phase lin", "phase time", "diff deg");
    for (const FrfComparison& c : run.frf) {
      const double pl = std::arg(c.linear) * 180 / M_PI, pt = std::arg(c.time_domain) * 180 / M_PI;
      double dp = pt - pl;
      while (dp > 180) dp -= 360;
      while (dp < -180) dp += 360;
      fmt::print(out, "  {:>8.4g} {:>12.5g} {:>12.5g} {:>+9.3f} {:>10.2f} {:>10.2f} {:>+9.3f}\n",
                 c.frequency_hz, std::abs(c.linear), std::abs(c.time_domain),
                 100 * (std::abs(c.time_domain) / std::abs(c.linear) - 1), pl, pt, dp);
    }
  }
  if (!run.psd.empty()) {
    fmt::print(out, "\nPSD COMPARISON: car body displacement on the random track, band {:.4g}-{:.4g} Hz "
                    "(time record after a 10 % spin-up)\n", run.psd_band_lo_hz, run.psd_band_hi_hz);
    fmt::print(out, "  {:<14} {:>12} {:>12} {:>9} {:>10} {:>12} {:>6}\n", "output", "rms linear",
               "rms time", "diff %", "Gauss SE %", "Welch/lin", "bins");
    for (const PsdComparison& c : run.psd) {
      fmt::print(out, "  {:<14} {:>12.5g} {:>12.5g} {:>+9.2f} {:>10.2f} {:>12.4f} {:>6}\n", c.output,
                 c.rms_linear, c.rms_time, 100 * (c.rms_time / c.rms_linear - 1), 100 * c.gaussian_rms_se,
                 c.welch_mean_ratio, c.welch_bins);
    }
  }
  if (run.critical_ramp) PrintCriticalRamp(out, *run.critical_ramp);
  if (run.decay) {
    const DecayComparison& d = *run.decay;
    fmt::print(out, "\nDECAY COMPARISON: {} (signal {}, initial amplitude {:.3g})\n", d.mode_label, d.dof,
               d.amplitude);
    fmt::print(out, "  {:<22} {:>12} {:>12} {:>12}\n", "quantity", "linear", "time domain", "difference");
    fmt::print(out, "  {:<22} {:>12.5f} {:>12.5f} {:>+11.3f}%\n", "frequency (Hz)", d.linear_frequency_hz,
               d.measured_frequency_hz, 100 * (d.measured_frequency_hz / d.linear_frequency_hz - 1));
    fmt::print(out, "  {:<22} {:>12.5f} {:>12.5f} {:>+11.3f}%\n", "damping ratio", d.linear_damping_ratio,
               d.measured_damping_ratio, 100 * (d.measured_damping_ratio / d.linear_damping_ratio - 1));
    fmt::print(out, "  ({} maxima)\n", d.cycles);
  }
}

namespace {

void AddTimeHistoryFiles(const TimesimRun& run, std::vector<report::OutputFile>* out) {
  std::vector<report::OutputFile>& files = *out;
  auto csv = [&](const std::vector<std::string>& names, const Eigen::MatrixXd& m, const std::string& unit) {
    std::string s = "time_s";
    for (const std::string& n : names) s += "," + n + " [" + unit + "]";
    s += "\n";
    for (size_t k = 0; k < run.times_s.size(); ++k) {
      s += fmt::format("{}", run.times_s[k]);
      for (Eigen::Index i = 0; i < m.rows(); ++i) s += fmt::format(",{}", m(i, k));
      s += "\n";
    }
    return s;
  };
  files.push_back({"dofs.csv", csv(run.dof_names, run.q, "m or rad")});
  files.push_back({"lateral.csv", csv(run.lateral_names, run.lateral_relative, "m")});
  report::PlotSpec plot;
  plot.title = "Lateral position relative to the track centre line";
  plot.subtitle = "TIMESIM: " + run.title;
  plot.x_label = "Time (s)";
  plot.y_label = "y - delta (mm)";
  plot.log_x = plot.log_y = false;
  plot.notes = {fmt::format("V = {:.4g} m/s; {}", run.speed_start_mps, run.track_description)};
  plot.id = "railfreq-lateral";
  for (size_t b = 0; b < run.lateral_names.size(); ++b) {
    report::PlotCurve c;
    c.label = run.lateral_names[b];
    c.x = run.times_s;
    for (Eigen::Index k = 0; k < run.lateral_relative.cols(); ++k) c.y.push_back(run.lateral_relative(b, k) * 1e3);
    plot.curves.push_back(c);
  }
  files.push_back({"lateral_positions.svg", report::RenderSvg(plot)});
  if (run.wheel_names.empty()) return;
  std::string w = "time_s";
  for (const std::string& n : run.wheel_names) {
    w += fmt::format(",{0}.Y [N],{0}.Q [N],{0}.Y/Q [-],{0}.xi [-],{0}.eta [-],{0}.phi [1/m]", n);
  }
  for (const std::string& n : run.axle_names) w += fmt::format(",{}.sumY [N]", n);
  w += "\n";
  for (size_t k = 0; k < run.times_s.size(); ++k) {
    const Eigen::Index c = static_cast<Eigen::Index>(k);
    w += fmt::format("{}", run.times_s[k]);
    for (Eigen::Index r = 0; r < run.wheel_y.rows(); ++r) {
      w += fmt::format(",{},{},{},{},{},{}", run.wheel_y(r, c), run.wheel_q(r, c),
                       run.wheel_q(r, c) > 0.0 ? run.wheel_y(r, c) / run.wheel_q(r, c) : 0.0, run.wheel_xi(r, c),
                       run.wheel_eta(r, c), run.wheel_phi(r, c));
    }
    for (Eigen::Index a = 0; a < run.axle_sum_y.rows(); ++a) w += fmt::format(",{}", run.axle_sum_y(a, c));
    w += "\n";
  }
  files.push_back({"wheel_rail.csv", w});
  report::PlotSpec yq;
  yq.title = "Y/Q per wheel (lateral force on the rail over the wheel load)";
  yq.subtitle = "TIMESIM: " + run.title;
  yq.x_label = "Time (s)";
  yq.y_label = "Y/Q (-)";
  yq.log_x = yq.log_y = false;
  yq.id = "railfreq-y-over-q";
  yq.notes = {"Y: force of the wheel on the rail in the track frame, + left", "a wheel without load (Q = 0) is drawn at 0"};
  for (size_t i = 0; i < run.wheel_names.size(); ++i) {
    report::PlotCurve c;
    c.label = run.wheel_names[i];
    c.x = run.times_s;
    for (Eigen::Index k = 0; k < run.wheel_y.cols(); ++k) {
      const double q = run.wheel_q(static_cast<Eigen::Index>(i), k);
      c.y.push_back(q > 0.0 ? run.wheel_y(static_cast<Eigen::Index>(i), k) / q : 0.0);
    }
    yq.curves.push_back(c);
  }
  files.push_back({"y_over_q.svg", report::RenderSvg(yq)});
}

void AddCriticalRampFiles(const CriticalRampComparison& c, std::vector<report::OutputFile>* files) {
  std::string cycles = "ramp,time_s,speed_mps,amplitude_m,frequency_hz\n";
  report::PlotSpec plot;
  plot.title = "Hunting amplitude against speed (ramp method)";
  plot.subtitle = "TIMESIM critical ramp, signal " + c.signal;
  plot.x_label = "Speed (m/s)";
  plot.y_label = "Amplitude, half peak-to-peak (mm)";
  plot.log_x = false;
  plot.log_y = true;
  plot.id = "railfreq-critical-ramp";
  plot.notes = {fmt::format("linear critical speed {} m/s", Speed(c.linear_critical_mps)),
                fmt::format("ramp-up envelope minimum {} m/s", Speed(c.hopf_mps)),
                fmt::format("ramp down: limit cycle lost at {} m/s", Speed(c.nonlinear_critical_mps)),
                fmt::format("rate {:.3g} m/s per s", c.rate_mps2)};
  if (c.deck_linear_critical_mps) {
    plot.notes.push_back(fmt::format("deck's linear analysis {} m/s", Speed(c.deck_linear_critical_mps)));
  }
  for (const auto& [name, rec] : {std::pair<const char*, const std::optional<RampRecord>*>{"down", &c.down},
                                  {"up", &c.up}}) {
    if (!*rec) continue;
    const RampRecord& r = **rec;
    std::string s = "time_s,speed_mps," + c.signal + " [m or rad]\n";
    for (size_t k = 0; k < r.times_s.size(); ++k) {
      s += fmt::format("{},{},{}\n", r.times_s[k], r.speeds_mps[k], r.signal[k]);
    }
    files->push_back({fmt::format("ramp_{}.csv", name), s});
    report::PlotCurve curve;
    curve.label = fmt::format("ramp {}", name);
    for (const timesim::EnvelopeCycle& e : r.cycles) {
      cycles += fmt::format("{},{},{},{},{}\n", name, e.time_s, e.speed_mps, e.amplitude, e.frequency_hz);
      curve.x.push_back(e.speed_mps);
      curve.y.push_back(e.amplitude * 1e3);
    }
    plot.curves.push_back(curve);
  }
  files->push_back({"ramp_cycles.csv", cycles});
  if (c.linear_critical_mps && !plot.curves.empty()) {
    double lo = INFINITY, hi = 0.0;
    for (const report::PlotCurve& k : plot.curves) {
      for (double y : k.y) {
        if (y > 0.0) {
          lo = std::min(lo, y);
          hi = std::max(hi, y);
        }
      }
    }
    if (hi > 0.0) {
      report::PlotCurve mark;
      mark.label = "linear critical speed";
      mark.x = {*c.linear_critical_mps, *c.linear_critical_mps};
      mark.y = {lo, hi};
      plot.curves.push_back(mark);
    }
  }
  files->push_back({"critical_ramp.svg", report::RenderSvg(plot)});
}

nlohmann::json CriticalRampJson(const CriticalRampComparison& c) {
  auto opt = [](const std::optional<double>& v) { return v ? nlohmann::json(*v) : nlohmann::json(nullptr); };
  nlohmann::json j = {{"signal", c.signal},
                      {"rate_mps2", c.rate_mps2},
                      {"hold_s", c.hold_s},
                      {"v_max_mps", c.v_max_mps},
                      {"v_min_mps", c.v_min_mps},
                      {"v_up_start_mps", c.v_up_start_mps},
                      {"down_amplitude_m", c.down_amplitude_m},
                      {"up_amplitude_m", c.up_amplitude_m},
                      {"linear_critical_speed_mps", opt(c.linear_critical_mps)},
                      {"linear_frequency_hz", c.linear_frequency_hz},
                      {"linear_mode", c.linear_mode},
                      {"deck_linear_critical_speed_mps", opt(c.deck_linear_critical_mps)},
                      {"deck_linear_frequency_hz", c.deck_linear_frequency_hz},
                      {"deck_linear_contact", c.deck_linear_contact},
                      {"limit_cycle_amplitude_m", c.limit_cycle_amplitude_m},
                      {"limit_cycle_frequency_hz", c.limit_cycle_frequency_hz},
                      {"nonlinear_critical_speed_mps", opt(c.nonlinear_critical_mps)},
                      {"nonlinear_frequency_hz", c.nonlinear_frequency_hz},
                      {"hopf_speed_mps", opt(c.hopf_mps)},
                      {"hopf_frequency_hz", c.hopf_frequency_hz},
                      {"hopf_amplitude_m", c.hopf_amplitude_m},
                      {"jump_speed_mps", opt(c.jump_mps)},
                      {"warnings", c.warnings}};
  for (const auto& [name, rec] : {std::pair<const char*, const std::optional<RampRecord>*>{"down", &c.down},
                                  {"up", &c.up}}) {
    if (!*rec) continue;
    j[std::string("ramp_") + name] = {{"steps", (*rec)->stats.steps},
                                      {"wall_time_s", (*rec)->wall_time_s},
                                      {"absolute_tolerance_m", (*rec)->atol_m},
                                      {"cycles", (*rec)->cycles.size()}};
  }
  return j;
}

}  // namespace

std::vector<report::OutputFile> TimesimOutputFiles(const TimesimRun& run) {
  std::vector<report::OutputFile> files;
  if (!run.times_s.empty()) AddTimeHistoryFiles(run, &files);
  if (run.critical_ramp) AddCriticalRampFiles(*run.critical_ramp, &files);
  nlohmann::json j;
  j["program"] = "TIMESIM";
  j["title"] = run.title;
  j["speed_mps"] = {run.speed_start_mps, run.speed_end_mps};
  j["duration_s"] = run.duration_s;
  j["output_step_s"] = run.output_step_s;
  j["track"] = run.track_description;
  j["contact"] = run.contact_description;
  j["integrator"] = {{"method", run.integrator.method == timesim::Method::kBdf ? "CVODE BDF" : "CVODE Adams"},
                     {"relative_tolerance", run.integrator.relative_tolerance},
                     {"absolute_tolerance_m", run.integrator.absolute_tolerance_m},
                     {"steps", run.stats.steps},
                     {"rhs_evaluations", run.stats.rhs_evaluations},
                     {"jacobian_evaluations", run.stats.jacobian_evaluations},
                     {"error_test_failures", run.stats.error_test_failures}};
  j["wall_time_s"] = run.wall_time_s;
  nlohmann::json lat = nlohmann::json::array();
  for (size_t b = 0; b < run.lateral_names.size() && !run.times_s.empty(); ++b) {
    const Eigen::RowVectorXd r = run.lateral_relative.row(b);
    lat.push_back({{"body", run.lateral_names[b]},
                   {"max_abs_m", r.cwiseAbs().maxCoeff()},
                   {"final_m", r[r.size() - 1]}});
  }
  j["lateral_relative"] = lat;
  if (!run.wheel_names.empty() && run.wheel_q.cols() > 0) {
    nlohmann::json wr = nlohmann::json::array();
    for (size_t w = 0; w < run.wheel_names.size(); ++w) {
      const Eigen::Index r = static_cast<Eigen::Index>(w);
      const Eigen::RowVectorXd yq = run.wheel_y.row(r).array() / run.wheel_q.row(r).array().max(1.0);
      wr.push_back({{"wheel", run.wheel_names[w]},
                    {"max_abs_y_n", run.wheel_y.row(r).cwiseAbs().maxCoeff()},
                    {"min_q_n", run.wheel_q.row(r).minCoeff()},
                    {"max_q_n", run.wheel_q.row(r).maxCoeff()},
                    {"max_abs_y_over_q", yq.cwiseAbs().maxCoeff()}});
    }
    j["wheel_rail"] = wr;
    nlohmann::json ax = nlohmann::json::array();
    for (size_t a = 0; a < run.axle_names.size(); ++a) {
      ax.push_back({{"wheelset", run.axle_names[a]},
                    {"max_abs_sum_y_n", run.axle_sum_y.row(static_cast<Eigen::Index>(a)).cwiseAbs().maxCoeff()},
                    {"prudhomme_limit_n", run.prudhomme_limit_n[a]}});
    }
    j["axles"] = ax;
  }
  if (run.decay) {
    const DecayComparison& d = *run.decay;
    j["decay_comparison"] = {{"mode", d.mode_label},
                             {"signal", d.dof},
                             {"amplitude", d.amplitude},
                             {"linear_frequency_hz", d.linear_frequency_hz},
                             {"measured_frequency_hz", d.measured_frequency_hz},
                             {"linear_damping_ratio", d.linear_damping_ratio},
                             {"measured_damping_ratio", d.measured_damping_ratio},
                             {"maxima", d.cycles}};
  }
  if (!run.frf.empty()) {
    nlohmann::json a = nlohmann::json::array();
    for (const FrfComparison& c : run.frf) {
      a.push_back({{"frequency_hz", c.frequency_hz},
                   {"linear", {c.linear.real(), c.linear.imag()}},
                   {"time_domain", {c.time_domain.real(), c.time_domain.imag()}},
                   {"spin_up_periods", c.spin_up_periods},
                   {"wall_time_s", c.wall_time_s}});
    }
    j["frf_comparison"] = {{"output", run.frf_output}, {"points", a}};
  }
  if (run.critical_ramp) j["critical_ramp"] = CriticalRampJson(*run.critical_ramp);
  j["warnings"] = run.warnings;
  files.push_back({"results.json", j.dump(2) + "\n"});
  return files;
}

}  // namespace railfreq::studies
