#include "studies/internal/timesim_comparisons.h"

#include <algorithm>
#include <cmath>
#include <complex>
#include <memory>
#include <optional>
#include <stdexcept>
#include <vector>

#include <fmt/format.h>

#include "railfreq/analysis/frequency_response.h"
#include "railfreq/analysis/mode_labels.h"
#include "railfreq/analysis/random_response.h"
#include "railfreq/core/numerical_error.h"
#include "railfreq/core/text.h"
#include "railfreq/general_vehicle/vehicle_system.h"
#include "railfreq/psd/spectral_integrals.h"
#include "railfreq/psd/welch_psd.h"
#include "railfreq/timesim/harmonic_fit.h"
#include "railfreq/timesim/vehicle_ode.h"

namespace railfreq::studies {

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


namespace internal {
namespace {

using core::Upper;

// The vehicle body of the first ROLE=CARBODY body. @throws std::invalid_argument naming `option`.
int CarBody(const general_vehicle::VehicleInputs& in, const general_vehicle::GeneralVehicle& gv,
            const std::string& option) {
  int car = -1;
  for (size_t b = 0; b < in.bodies.size(); ++b) {
    if (in.bodies[b].role == general_vehicle::VehicleBodyRole::kCarBody) {
      car = gv.body_index[b];
      break;
    }
  }
  if (car < 0) throw std::invalid_argument(option + ": the deck has no ROLE=CARBODY body");
  return car;
}

}  // namespace


// --compare-frf: per frequency, the harmonic steady state of the car body's lateral or vertical
// displacement from rest (spin-up until the least-damped mode has decayed by 1e-4) against
// the transfer function of the same model linearised at V.
void RunFrfComparison(const general_vehicle::VehicleInputs& in, const TimesimOptions& o,
                      const general_vehicle::GeneralVehicle& gv, double speed,
                      const timesim::IntegratorOptions& io, TimesimRun* run) {
  const model::Vehicle& v = gv.vehicle;
  psd::Irregularity comp;
  if (o.frf_component == "alignment") comp = psd::Irregularity::kAlignment;
  else if (o.frf_component == "vertical") comp = psd::Irregularity::kVertical;
  else if (o.frf_component == "cross-level") comp = psd::Irregularity::kCrossLevel;
  else throw std::invalid_argument("--frf-component: alignment, vertical or cross-level, got '" + o.frf_component + "'");
  const int car = CarBody(in, gv, "--compare-frf");
  const model::Axis axis = comp == psd::Irregularity::kVertical ? model::Axis::kZ : model::Axis::kY;
  const int out = v.BodyDof(car, axis);
  if (out < 0) throw std::invalid_argument("--compare-frf: the car body has no such DOF");
  run->frf_output = fmt::format("{} per unit {} ({})", v.dofs()[out].name, psd::ToString(comp),
                                comp == psd::Irregularity::kCrossLevel ? "m/rad" : "m/m");
  const linearize::LinearSystem sys = general_vehicle::LinearSystemAt(gv, speed);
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



// --compare-psd: frequency-domain PSD of the car body's y and z over the realised band
// against the time-domain record (rms after a 10 % spin-up; Welch, 16 segments).
void ComparePsd(const general_vehicle::VehicleInputs& in, const general_vehicle::GeneralVehicle& gv, const Track& track, TimesimRun* run) {
  const model::Vehicle& v = gv.vehicle;
  const double speed = run->speed_start_mps;
  const int car = CarBody(in, gv, "--compare-psd");
  const linearize::LinearSystem sys = general_vehicle::LinearSystemAt(gv, speed);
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


DecayStart PrepareDecay(const general_vehicle::VehicleInputs& in, const TimesimOptions& o,
                        const general_vehicle::GeneralVehicle& gv, double speed, Eigen::VectorXd* q0,
                        Eigen::VectorXd* qd0) {
  if (o.speed_ramp) throw std::invalid_argument("--compare-decay needs a constant speed");
  DecayStart start;
  start.system = general_vehicle::LinearSystemAt(gv, speed);
  const linearize::LinearSystem& sys = start.system;
  std::optional<analysis::Mode> found;
  const analysis::ModesResult modes = analysis::ComputeModes(sys);
  if (!modes.ok()) throw core::NumericalError(modes.status, modes.message);
  const analysis::ModeLabeling labeling = general_vehicle::LabelingFor(gv, sys);
  const std::string filter = Upper(o.decay_mode_filter);
  for (const analysis::Mode& m : modes.modes) {
    if (m.damped_frequency_hz < 0.05 || m.damped_frequency_hz > in.max_mode_frequency_hz) continue;
    const std::string label = analysis::LabelMode(m, sys.M, labeling);
    if (!filter.empty() && Upper(label).find(filter) == std::string::npos) continue;
    if (!found || m.damping_ratio < found->damping_ratio) {
      found = m;
      start.label = label;
    }
  }
  if (!found) {
    throw std::invalid_argument(fmt::format("--compare-decay: no oscillatory mode below FMAX{}",
                                            filter.empty() ? "" : " whose label contains '" + o.decay_mode_filter + "'"));
  }
  q0->setZero();
  qd0->setZero();
  for (int i = 0; i < sys.num_dofs(); ++i) {
    const int d = gv.vehicle.DofIndex(sys.dof_names[i]);
    (*q0)[d] = o.decay_amplitude * found->shape[i].real();
    (*qd0)[d] = o.decay_amplitude * (found->eigenvalue * found->shape[i]).real();
  }
  start.mode = *found;
  return start;
}

void CompareDecay(const DecayStart& start, const TimesimOptions& o, TimesimRun* run) {
  // The dominant rigid DOF of the mode.
  int best = 0;
  double mag = -1.0;
  for (int i = 0; i < start.mode.shape.size(); ++i) {
    if (std::abs(start.mode.shape[i]) > mag) {
      mag = std::abs(start.mode.shape[i]);
      best = i;
    }
  }
  const std::string dof = start.system.dof_names[best];
  const auto it = std::find(run->dof_names.begin(), run->dof_names.end(), dof);
  std::vector<double> y(run->times_s.size());
  for (size_t k = 0; k < y.size(); ++k) y[k] = run->q(it - run->dof_names.begin(), k);
  DecayComparison d;
  d.mode_label = start.label;
  d.dof = dof;
  d.linear_frequency_hz = start.mode.damped_frequency_hz;
  d.linear_damping_ratio = start.mode.damping_ratio;
  d.amplitude = o.decay_amplitude;
  if (!MeasureDecay(run->times_s, y, &d.measured_frequency_hz, &d.measured_damping_ratio, &d.cycles)) {
    run->warnings.push_back("--compare-decay: fewer than 3 maxima in the record; lengthen --duration");
  } else if (std::abs(d.measured_frequency_hz / d.linear_frequency_hz - 1.0) > 0.25) {
    run->warnings.push_back(fmt::format(
        "--compare-decay: the measured frequency {:.4g} Hz is far from the mode's {:.4g} Hz: the "
        "record is not a single-mode decay (other modes excited, or the mode too heavily damped "
        "for {} maxima); the comparison is not meaningful",
        d.measured_frequency_hz, d.linear_frequency_hz, d.cycles));
  }
  run->decay = d;
}

}  // namespace internal
}  // namespace railfreq::studies
