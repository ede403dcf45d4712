#include "railfreq/studies/critical_ramp.h"

#include <algorithm>
#include <cmath>
#include <stdexcept>
#include <utility>

#include <fmt/format.h>
#include <fmt/ranges.h>

#include "railfreq/analysis/critical_speed.h"
#include "railfreq/analysis/mode_labels.h"
#include "railfreq/core/numerical_error.h"
#include "railfreq/general_vehicle/vehicle_system.h"
#include "railfreq/timesim/run_limits.h"
#include "railfreq/timesim/vehicle_ode.h"
#include "studies/internal/critical_speed_search.h"

namespace railfreq::studies {
namespace {

// The limit cycle is lost below 10 % of its amplitude at VMAX (hunting_envelope.h).
constexpr double kLossFraction = 0.1;

int SignalDof(const general_vehicle::GeneralVehicle& gv, const std::string& name) {
  const model::Vehicle& v = gv.vehicle;
  if (!name.empty()) {
    const int d = general_vehicle::FindDofIgnoringCase(v, name);
    if (d >= 0) return d;
    throw std::invalid_argument(fmt::format("critical ramp: no DOF named '{}' (names as BODY.axis)", name));
  }
  // The leading wheelset's y.
  const general_vehicle::GeneralWheelsetInputs* lead = nullptr;
  for (const general_vehicle::GeneralWheelsetInputs& w : gv.track_inputs) {
    if (!lead || w.x_m > lead->x_m) lead = &w;
  }
  if (!lead) throw std::invalid_argument("critical ramp: the deck has no wheelset");
  const int d = v.DofIndex(lead->wheelset + ".y");
  if (d < 0) throw std::invalid_argument("critical ramp: the leading wheelset has no y DOF");
  return d;
}

// One ramp from rest with the signal DOF displaced: V(t) = v0 for t < hold, then linear to v1.
// `initial`: full-size (q, q̇) at t = 0; empty: the signal DOF displaced by `amplitude`.
RampRecord Ramp(const general_vehicle::GeneralVehicle& gv, int signal, double amplitude, double v0, double v1, double rate,
                double hold, double output_step, const timesim::IntegratorOptions& io,
                const timesim::OutputCallback& progress, bool stop_when_quiet,
                const std::optional<std::pair<Eigen::VectorXd, Eigen::VectorXd>>& initial = {}) {
  const model::Vehicle& v = gv.vehicle;
  const double ramp_time = std::abs(v1 - v0) / rate, duration = hold + ramp_time;
  const double dir = v1 >= v0 ? 1.0 : -1.0;
  auto speed = [=](double t) {
    return t <= hold ? v0 : v0 + dir * rate * std::min(t - hold, ramp_time);
  };
  const timesim::VehicleOde ode(v, gv.blocked_dofs, {}, speed);
  Eigen::VectorXd q0 = Eigen::VectorXd::Zero(v.num_dofs()), qd0 = q0;
  q0[signal] = amplitude;
  if (initial) {
    q0 = initial->first;
    qd0 = initial->second;
  }
  const int n = static_cast<int>(std::ceil(duration / output_step - 1e-9));
  std::vector<double> t(n + 1);
  for (int k = 0; k <= n; ++k) t[k] = std::min(duration, k * output_step);
  // Stop a ramp down once the oscillation has died out: peak-to-peak of the signal below 2 %
  // of the initial displacement over the last 2 s after the hold.
  std::vector<std::pair<double, double>> window;
  const timesim::OutputCallback stop = [&](int k, double tk, const Eigen::VectorXd& x) {
    if (progress && !progress(k, tk, x)) return false;
    if (!stop_when_quiet || tk <= hold) return true;
    Eigen::VectorXd q, qd;
    ode.Expand(tk, x, &q, &qd);
    window.emplace_back(tk, q[signal]);
    while (!window.empty() && window.front().first < tk - 2.0) window.erase(window.begin());
    if (tk - hold < 2.0) return true;
    double lo = INFINITY, hi = -INFINITY;
    for (const auto& w : window) {
      lo = std::min(lo, w.second);
      hi = std::max(hi, w.second);
    }
    return hi - lo >= 0.02 * std::abs(amplitude);
  };
  const timesim::TimeHistory h = timesim::Integrate(ode, ode.State(q0, qd0), t, io, stop);
  if (!h.ok()) throw core::NumericalError(h.status, h.message);
  RampRecord r;
  r.stats = h.stats;
  r.wall_time_s = h.wall_time_s;
  r.atol_m = io.absolute_tolerance_m;
  r.times_s = h.times_s;
  for (size_t k = 0; k < h.times_s.size(); ++k) {
    Eigen::VectorXd q, qd;
    ode.Expand(h.times_s[k], h.states.col(k), &q, &qd);
    r.speeds_mps.push_back(speed(h.times_s[k]));
    r.signal.push_back(q[signal]);
  }
  // Hysteresis floor: 10 × atol, below which extrema are integration noise.
  r.cycles = timesim::CycleEnvelope(r.times_s, r.signal, speed, 10.0 * io.absolute_tolerance_m);
  return r;
}

// The default start of the ramp up: the speed below the linear critical speed V_c from which
// the critical mode, ramped at rate a, decays by a factor 1000 before reaching V_c:
//   ∫_{V_up}^{V_c} σ(V) dV / a = −ln 1000  (σ = Re λ of the critical track, trapezoids over the
// scan points), so the envelope minimum stands well above the integration error; not below
// 0.5 V_c.
double UpStartSpeed(const analysis::CriticalSpeedResult& lin, double rate) {
  const double vc = lin.critical_speed_mps, budget = std::log(1000.0);
  std::vector<std::pair<double, double>> sigma;   // (V, σ) below V_c, descending V
  for (auto it = lin.scan.rbegin(); it != lin.scan.rend(); ++it) {
    if (it->speed_mps >= vc) continue;
    for (size_t m = 0; m < it->modes.size(); ++m) {
      if (it->track_ids[m] == lin.critical_track_id) sigma.emplace_back(it->speed_mps, it->modes[m].eigenvalue.real());
    }
  }
  double integral = 0.0, v_prev = vc, s_prev = 0.0;
  for (const auto& [v, s] : sigma) {
    const double piece = 0.5 * (s + s_prev) * (v_prev - v) / rate;   // ≤ 0
    if (integral + piece <= -budget) {
      // Linear interpolation inside the step.
      const double frac = piece < 0.0 ? (-budget - integral) / piece : 1.0;
      return std::max(0.5 * vc, v_prev - frac * (v_prev - v));
    }
    integral += piece;
    v_prev = v;
    s_prev = s;
  }
  return std::max(0.5 * vc, sigma.empty() ? 0.9 * vc : v_prev);
}

// The linear critical speed of the time-domain model (and of the deck's own linear contact
// when it differs) into c; *co the search options, *critical_sys the system at V_c.
analysis::CriticalSpeedResult LinearCriticalSpeeds(const general_vehicle::VehicleInputs& in,
                                                   const general_vehicle::GeneralVehicle& gv,
                                                   const general_vehicle::GeneralVehicle* deck_linear,
                                                   const CriticalRampOptions& o, CriticalRampComparison* c_out,
                                                   analysis::CriticalSpeedOptions* co_out,
                                                   linearize::LinearSystem* critical_sys_out) {
  CriticalRampComparison& c = *c_out;
  analysis::CriticalSpeedOptions& co = *co_out;
  linearize::LinearSystem& critical_sys = *critical_sys_out;   // at V_c: the critical mode's DOFs and mass matrix
  SpeedRange range;
  range.min_mps = o.linear_min_mps.value_or(in.has_critical_range ? in.critical_min_mps : 10.0);
  range.max_mps = o.linear_max_mps.value_or(in.has_critical_range ? in.critical_max_mps : 150.0);
  range.step_mps = o.linear_step_mps.value_or(in.has_critical_range ? in.critical_step_mps : 2.0);
  // Errors of the range at its origin: --critical, else the CRITICAL card (the stability
  // study's checks: the tolerance, the number of speeds, the memory of the scan).
  const std::string origin = o.linear_min_mps ? "--critical" : "";
  co = internal::CriticalSpeedSearch(in, range, 0.0, gv.vehicle.num_dofs(), origin);
  auto checked = [&](analysis::CriticalSpeedResult r) {
    if (r.status == analysis::CriticalSpeedStatus::kNumericalFailure) {
      throw core::NumericalError(core::SolveStatus::kNoConvergence, r.message);
    }
    if (r.status == analysis::CriticalSpeedStatus::kInvalidOptions) internal::ThrowRangeError(in, origin, r.message);
    return r;
  };
  const analysis::CriticalSpeedResult lin = checked(analysis::FindCriticalSpeed(
      [&](double v) { return general_vehicle::LinearSystemAt(gv, v); }, co));
  if (lin.found()) {
    c.linear_critical_mps = lin.critical_speed_mps;
    c.linear_frequency_hz = lin.critical_mode.damped_frequency_hz;
    critical_sys = general_vehicle::LinearSystemAt(gv, lin.critical_speed_mps);
    c.linear_mode = analysis::LabelMode(lin.critical_mode, critical_sys.M, general_vehicle::LabelingFor(gv, critical_sys));
  } else {
    c.warnings.push_back(fmt::format("no linear critical speed in {:.4g}-{:.4g} m/s ({})", co.v_min_mps,
                                     co.v_max_mps, analysis::ToString(lin.status)));
  }
  if (deck_linear) {
    const analysis::CriticalSpeedResult d = checked(analysis::FindCriticalSpeed(
        [&](double v) { return general_vehicle::LinearSystemAt(*deck_linear, v); }, co));
    if (d.found()) {
      c.deck_linear_critical_mps = d.critical_speed_mps;
      c.deck_linear_frequency_hz = d.critical_mode.damped_frequency_hz;
    }
    std::vector<std::string> desc;
    for (const general_vehicle::GeneralContact& k : deck_linear->contacts) desc.push_back(k.name + ": " + k.description);
    c.deck_linear_contact = fmt::format("{}", fmt::join(desc, "; "));
  }
  return lin;
}

// The ramp speeds, rate, hold and amplitudes: the options', else the defaults from V_c.
void ResolveRampSettings(const CriticalRampOptions& o, const analysis::CriticalSpeedResult& lin,
                         const analysis::CriticalSpeedOptions& co, CriticalRampComparison* c_out) {
  CriticalRampComparison& c = *c_out;
  const double vc = c.linear_critical_mps.value_or(0.0);
  auto need = [&](const std::optional<double>& given, double factor, const char* what) -> double {
    if (given) return *given;
    if (!c.linear_critical_mps) {
      throw std::invalid_argument(fmt::format(
          "critical ramp: no linear critical speed in {:.4g}-{:.4g} m/s to derive {} from; give it "
          "(RAMP card or --ramp-speeds)", co.v_min_mps, co.v_max_mps, what));
    }
    return factor * vc;
  };
  c.v_max_mps = need(o.v_max_mps, 1.15, "VMAX");
  c.v_min_mps = need(o.v_min_mps, 0.5, "VMIN");
  c.rate_mps2 = o.rate_mps2.value_or(1.0);
  if (o.v_up_start_mps) {
    c.v_up_start_mps = *o.v_up_start_mps;
  } else {
    need(std::nullopt, 1.0, "VUP");
    c.v_up_start_mps = UpStartSpeed(lin, c.rate_mps2);
  }
  c.hold_s = o.hold_s.value_or(5.0);
  c.down_amplitude_m = o.down_amplitude_m.value_or(5e-3);
  c.up_amplitude_m = o.up_amplitude_m.value_or(5e-4);
  if (!(c.rate_mps2 > 0.0)) throw std::invalid_argument("critical ramp: the rate must be > 0");
  if (!(c.hold_s >= 0.0)) throw std::invalid_argument("critical ramp: the hold time must be >= 0");
  if (!(c.v_min_mps > 0.0 && c.v_min_mps < c.v_max_mps && c.v_up_start_mps > 0.0 &&
        c.v_up_start_mps < c.v_max_mps)) {
    throw std::invalid_argument(fmt::format(
        "critical ramp: need 0 < VMIN < VMAX and 0 < VUP < VMAX, got VMIN {:.4g}, VUP {:.4g}, VMAX {:.4g} m/s",
        c.v_min_mps, c.v_up_start_mps, c.v_max_mps));
  }
}

// Both ramps' output times against timesim::kMaxOutputTimes. @throws RampSizeError.
void CheckRampSizes(const CriticalRampComparison& c, double step) {
  const double down = (c.hold_s + std::abs(c.v_max_mps - c.v_min_mps) / c.rate_mps2) / step;
  const double up = std::abs(c.v_max_mps - c.v_up_start_mps) / c.rate_mps2 / step;
  const double count = std::max(down, up);
  if (!(count <= timesim::kMaxOutputTimes)) {
    throw RampSizeError(fmt::format(
        "the ramps (HOLD {:.4g} s, VMIN {:.4g}, VUP {:.4g}, VMAX {:.4g} m/s at RATE {:.4g} m/s per s) need "
        "{:.3g} output times at the {:.4g} s step; the limit is {:.0e}", c.hold_s, c.v_min_mps,
        c.v_up_start_mps, c.v_max_mps, c.rate_mps2, count, step, timesim::kMaxOutputTimes));
  }
}

// The ramp down's limit cycle at VMAX and the speed where it is lost.
void AnalyseRampDown(CriticalRampComparison* c_out) {
  CriticalRampComparison& c = *c_out;
  const std::vector<timesim::EnvelopeCycle>& cy = c.down->cycles;
  // The limit cycle at the end of the hold: the last three cycles before the ramp starts.
  std::vector<size_t> hold_cycles;
  for (size_t k = 0; k < cy.size(); ++k) {
    if (cy[k].time_s <= c.hold_s) hold_cycles.push_back(k);
  }
  if (hold_cycles.size() < 6) {
    c.warnings.push_back("ramp down: fewer than 6 cycles during the hold (no hunting at VMAX, or HOLD too short)");
  } else {
    // Mean amplitude and frequency of the last five cycles of the hold, against the five before.
    const size_t n = hold_cycles.size(), m = std::min<size_t>(5, n / 2);
    double a = 0.0, f = 0.0, before = 0.0;
    for (size_t i = n - m; i < n; ++i) {
      a += cy[hold_cycles[i]].amplitude / m;
      f += cy[hold_cycles[i]].frequency_hz / m;
    }
    for (size_t i = n - 2 * m; i < n - m; ++i) before += cy[hold_cycles[i]].amplitude / m;
    c.limit_cycle_amplitude_m = a;
    c.limit_cycle_frequency_hz = f;
    if (std::abs(a / before - 1.0) > 0.1) {
      c.warnings.push_back(fmt::format(
          "ramp down: the mean amplitude of the last {} cycles of the hold differs by {:.1f} % from the "
          "{} before: the limit cycle is not settled (lengthen HOLD)", m, 100 * (a / before - 1.0), m));
    }
    if (a < 0.2 * c.down_amplitude_m) {
      c.warnings.push_back(fmt::format(
          "ramp down: the oscillation at VMAX decays ({:.3g} mm after the hold from {:.3g} mm): "
          "no hunting limit cycle at {:.4g} m/s",
          a * 1e3, c.down_amplitude_m * 1e3, c.v_max_mps));
    } else {
      const auto last = timesim::LastCycleAbove(cy, a, kLossFraction, hold_cycles.back());
      if (!last) {
        c.warnings.push_back(fmt::format("ramp down: the hunting persists down to VMIN = {:.4g} m/s", c.v_min_mps));
      } else {
        c.nonlinear_critical_mps = cy[*last].speed_mps;
        const size_t k0 = *last >= 2 ? *last - 2 : 0;
        double f3 = 0.0;
        for (size_t k = k0; k <= *last; ++k) f3 += cy[k].frequency_hz;
        c.nonlinear_frequency_hz = f3 / static_cast<double>(*last - k0 + 1);
      }
    }
  }
}

// The ramp up from the critical mode's shape: the envelope minimum (Hopf point) and the jump.
void RunRampUp(const general_vehicle::GeneralVehicle& gv, int signal, const analysis::CriticalSpeedResult& lin,
               const linearize::LinearSystem& critical_sys, double step, const timesim::IntegratorOptions& io,
               const timesim::OutputCallback& progress, CriticalRampComparison* c_out) {
  CriticalRampComparison& c = *c_out;
  timesim::IntegratorOptions up_io = io;
  // The envelope minimum (~1e-3 of the initial amplitude with the default VUP) must stand
  // well above the error tolerance: BDF's amplitude error at |x| ~ atol shifts the apparent
  // σ. Measured on the suspended wheelset (closed-form V_c 64.8434 m/s, rate 1 m/s²): atol
  // 1e-6 A_up gives +0.12 %, 1e-7 A_up +0.04 % (used), 1e-8 A_up +0.03 % (the rate's own bias).
  up_io.absolute_tolerance_m = std::min(io.absolute_tolerance_m, 1e-7 * c.up_amplitude_m);
  // The perturbed state: the critical mode's shape at V_c (Re φ, Re λφ), scaled so that its
  // largest component is the up amplitude, so that the other modes (e.g. the second hunting
  // mode of a two-bogie vehicle, close in frequency and damping) are hardly excited and the
  // envelope minimum is the critical mode's. Without a linear critical speed: the signal DOF.
  std::optional<std::pair<Eigen::VectorXd, Eigen::VectorXd>> initial;
  if (lin.found()) {
    const linearize::LinearSystem& sys = critical_sys;
    const analysis::Mode& m = lin.critical_mode;
    const double scale = c.up_amplitude_m / m.shape.cwiseAbs().maxCoeff();
    Eigen::VectorXd q = Eigen::VectorXd::Zero(gv.vehicle.num_dofs()), qd = q;
    for (int i = 0; i < sys.num_dofs(); ++i) {
      const int d = gv.vehicle.DofIndex(sys.dof_names[i]);
      q[d] = scale * m.shape[i].real();
      qd[d] = scale * (m.eigenvalue * m.shape[i]).real();
    }
    initial.emplace(q, qd);
  }
  c.up = Ramp(gv, signal, c.up_amplitude_m, c.v_up_start_mps, c.v_max_mps, c.rate_mps2, 0.0, step, up_io,
              progress, false, initial);
  const std::vector<timesim::EnvelopeCycle>& cy = c.up->cycles;
  const auto tmin = timesim::EnvelopeMinimumTime(cy);
  if (!tmin) {
    c.warnings.push_back("ramp up: no envelope minimum inside the record (the oscillation decays or grows "
                         "throughout: widen VUP-VMAX)");
  } else {
    c.hopf_mps = std::min(c.v_max_mps, c.v_up_start_mps + c.rate_mps2 * *tmin);
    size_t near = 0;
    for (size_t k = 0; k < cy.size(); ++k) {
      if (std::abs(cy[k].time_s - *tmin) < std::abs(cy[near].time_s - *tmin)) near = k;
    }
    c.hopf_frequency_hz = cy[near].frequency_hz;
    c.hopf_amplitude_m = cy[near].amplitude;
    if (c.hopf_amplitude_m < 20 * up_io.absolute_tolerance_m) {
      c.warnings.push_back("ramp up: the amplitude at the minimum is within 20 x atol: raise the "
                           "up amplitude or start VUP closer to the critical speed");
    }
  }
  if (c.limit_cycle_amplitude_m > 0.0) {
    for (const timesim::EnvelopeCycle& e : cy) {
      if (e.amplitude >= 0.5 * c.limit_cycle_amplitude_m && (!tmin || e.time_s > *tmin)) {
        c.jump_mps = e.speed_mps;
        break;
      }
    }
  }
}

}  // namespace

CriticalRampComparison RunCriticalRamp(const general_vehicle::VehicleInputs& in, const general_vehicle::GeneralVehicle& gv,
                                       const general_vehicle::GeneralVehicle* deck_linear,
                                       const CriticalRampOptions& o,
                                       const timesim::IntegratorOptions& io,
                                       const timesim::OutputCallback& progress) {
  CriticalRampComparison c;
  const int signal = SignalDof(gv, o.signal);
  c.signal = gv.vehicle.dofs()[signal].name;
  analysis::CriticalSpeedOptions co;
  linearize::LinearSystem critical_sys;
  const analysis::CriticalSpeedResult lin = LinearCriticalSpeeds(in, gv, deck_linear, o, &c, &co, &critical_sys);
  ResolveRampSettings(o, lin, co, &c);
  // 40 samples per period of the fastest expected hunting (the linear mode, or 10 Hz).
  const double f_ref = std::max(c.linear_frequency_hz, 1.0);
  const double step = std::min(0.005, 1.0 / (40.0 * std::max(f_ref, 2.0)));
  CheckRampSizes(c, step);

  if (o.run_down) {
    c.down = Ramp(gv, signal, c.down_amplitude_m, c.v_max_mps, c.v_min_mps, c.rate_mps2, c.hold_s, step, io,
                  progress, true);
    AnalyseRampDown(&c);
  }
  if (o.run_up) RunRampUp(gv, signal, lin, critical_sys, step, io, progress, &c);
  return c;
}

}  // namespace railfreq::studies
