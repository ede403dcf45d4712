// analysis::SolveTimeResponse: the exact first-order-hold discretisation against closed
// forms (single-DOF oscillator, steady state after the transient), against the frequency
// response (a massless series-damper node), its second-order input-interpolation error,
// numerical trouble as a status; and a random-phase realisation of the ERRI
// spectrum through FULL (and LATERAL) in the time domain against SolveRandomResponse.
#include "railfreq/analysis/time_response.h"

#include <algorithm>
#include <cmath>
#include <complex>
#include <iostream>
#include <string>
#include <vector>

#include <fmt/format.h>
#include <gtest/gtest.h>

#include "railfreq/analysis/complex_modes.h"
#include "railfreq/analysis/frequency_response.h"
#include "railfreq/analysis/random_response.h"
#include "railfreq/psd/spectral_integrals.h"
#include "railfreq/psd/track_realisation.h"
#include "railfreq/psd/track_spectrum.h"
#include "railfreq/psd/welch_psd.h"
#include "support/compare_matrices.h"
#include "support/standard_vehicles.h"

namespace railfreq::analysis {
namespace {

using Complex = std::complex<double>;
constexpr double kTwoPi = 6.28318530717958647692;
/// Steady-state agreement with a closed form at a step with (ωh)²/12 ~ 1e-7.
constexpr double kSteadyStateTol = 1e-6;

// Sinusoidal input samples u_j = U sin(ω t) (all inputs), with derivatives.
SampledInputs Sinusoid(int num_inputs, double amplitude, double w, double h, int n) {
  SampledInputs in;
  in.time_step_s = h;
  in.derivatives.assign(3, Eigen::MatrixXd(num_inputs, n));
  for (int i = 0; i < n; ++i) {
    const double t = i * h;
    in.derivatives[0].col(i).setConstant(amplitude * std::sin(w * t));
    in.derivatives[1].col(i).setConstant(amplitude * w * std::cos(w * t));
    in.derivatives[2].col(i).setConstant(-amplitude * w * w * std::sin(w * t));
  }
  return in;
}

// Largest |y_TD − Re(ŷ e^{iωt})| over the samples from `first`, relative to |ŷ|, for an input
// U sin ωt = Re(−iU e^{iωt}).
double SteadyStateError(const TimeResponse& r, int o, Complex y_hat_per_u, double amplitude,
                        double w, int first) {
  const Complex y_hat = y_hat_per_u * Complex(0.0, -amplitude);
  double worst = 0.0;
  for (int i = first; i < static_cast<int>(r.times_s.size()); ++i) {
    const double expected = (y_hat * std::exp(Complex(0.0, w * r.times_s[i]))).real();
    worst = std::max(worst, std::abs(r.outputs(o, i) - expected));
  }
  return worst / std::abs(y_hat);
}

// m ẍ + c ẋ + k x = k u + c u̇ (base excitation): x̂/û = (k + iωc)/(k − mω² + iωc).
linearize::LinearSystem Oscillator(double m, double c, double k) {
  linearize::LinearSystem s;
  s.M = Eigen::MatrixXd::Constant(1, 1, m);
  s.C = Eigen::MatrixXd::Constant(1, 1, c);
  s.K = Eigen::MatrixXd::Constant(1, 1, k);
  s.Ku = Eigen::MatrixXd::Constant(1, 1, k);
  s.Cu = Eigen::MatrixXd::Constant(1, 1, c);
  s.dof_names = {"x"};
  s.input_names = {"u"};
  s.input_x_m = {0.0};
  return s;
}

RandomOutput Dof(int n, int i, int derivative, const std::string& name) {
  RandomOutput o{{name, Eigen::RowVectorXd::Zero(n), {}}, derivative};
  o.map.Cq[i] = 1.0;
  return o;
}

TEST(TimeResponseTest, SingleDofSteadyStateAmplitudeAndPhaseInClosedForm) {
  const double m = 2.0, k = m * std::pow(kTwoPi * 1.5, 2), c = 2 * 0.1 * std::sqrt(k * m);
  const double w = kTwoPi * 1.0, amplitude = 0.01, h = 2e-4;
  const int n = static_cast<int>(30.0 / h);   // transient e^{−ζω_n t}: 6e-11 after 25 s
  const linearize::LinearSystem s = Oscillator(m, c, k);
  const TimeResponse r = SolveTimeResponse(
      s, {Dof(1, 0, 0, "x"), Dof(1, 0, 1, "v"), Dof(1, 0, 2, "a")}, Sinusoid(1, amplitude, w, h, n));
  ASSERT_TRUE(r.ok()) << r.message;
  const Complex hx = Complex(k, w * c) / Complex(k - m * w * w, w * c);
  const int first = static_cast<int>(25.0 / h);
  for (int d = 0; d < 3; ++d) {
    const double err = SteadyStateError(r, d, hx * std::pow(Complex(0, w), d), amplitude, w, first);
    std::cout << "[time response] SDOF derivative " << d << ": steady-state error " << err
              << " of the amplitude (tolerance " << kSteadyStateTol << ")\n";
    EXPECT_LT(err, kSteadyStateTol) << "derivative " << d;
  }
  EXPECT_DOUBLE_EQ(r.times_s[10], 10 * h);
}

TEST(TimeResponseTest, InputInterpolationErrorIsSecondOrderInTheStep) {
  // The discretisation is exact for a piecewise-linear input; for a sinusoid the error is
  // that of the interpolation, ≈ (ωh)²/12: halving h divides it by 4.
  const double m = 1.0, k = std::pow(kTwoPi * 2.0, 2), c = 2 * 0.2 * std::sqrt(k * m);
  const double w = kTwoPi * 3.0;
  const Complex hx = Complex(k, w * c) / Complex(k - m * w * w, w * c);
  std::vector<double> errors;
  for (double h : {1e-2, 5e-3}) {
    const int n = static_cast<int>(20.0 / h);
    const TimeResponse r =
        SolveTimeResponse(Oscillator(m, c, k), {Dof(1, 0, 0, "x")}, Sinusoid(1, 1.0, w, h, n));
    ASSERT_TRUE(r.ok()) << r.message;
    errors.push_back(SteadyStateError(r, 0, hx, 1.0, w, n / 2));
  }
  const double ratio = errors[0] / errors[1];
  EXPECT_GT(errors[0], 1e-5);   // well above round-off
  EXPECT_LT(errors[0], 2 * std::pow(w * 1e-2, 2) / 12);
  EXPECT_GT(ratio, 3.5);
  EXPECT_LT(ratio, 4.5);
}

// Mass m on k1 to the track input, and on k2 in series with a damper c to the input: the
// node p between k2 and c is massless (series damper, a zero row of M).
//   m z̈ + (k1 + k2) z − k2 p = k1 u,    c ṗ + k2 p − k2 z = c u̇.
linearize::LinearSystem SeriesDamperMass() {
  const double m = 500.0, k1 = 2.0e5, k2 = 5.0e5, c = 4.0e3;
  linearize::LinearSystem s;
  s.M = Eigen::Matrix2d{{m, 0}, {0, 0}};
  s.C = Eigen::Matrix2d{{0, 0}, {0, c}};
  s.K = Eigen::Matrix2d{{k1 + k2, -k2}, {-k2, k2}};
  s.Ku = Eigen::Vector2d(k1, 0);
  s.Cu = Eigen::Vector2d(0, c);
  s.dof_names = {"z", "p"};
  s.input_names = {"u"};
  s.input_x_m = {0.0};
  return s;
}

TEST(TimeResponseTest, MassLessSeriesNodeAgreesWithTheFrequencyResponse) {
  const linearize::LinearSystem s = SeriesDamperMass();
  // h = 4e-5: (ωh)²/12 = 2e-8; the accelerations lose a factor ω_n²/ω² ≈ 9 to cancellation.
  const double f = 2.0, w = kTwoPi * f, amplitude = 0.002, h = 4e-5;
  const int n = static_cast<int>(12.0 / h);
  RandomOutput rel{{"z - u", Eigen::RowVector2d(1, 0), Eigen::RowVectorXd::Constant(1, -1.0)}, 2};
  const std::vector<RandomOutput> outs = {Dof(2, 0, 0, "z"), Dof(2, 0, 1, "z'"),
                                          Dof(2, 0, 2, "z''"), Dof(2, 1, 0, "p"),
                                          Dof(2, 1, 1, "p'"), rel};
  const TimeResponse r = SolveTimeResponse(s, outs, Sinusoid(1, amplitude, w, h, n));
  ASSERT_TRUE(r.ok()) << r.message;
  const std::vector<FrequencyResponse> frs =
      SolveFrequencyResponses(s, {f}, {[](double) { return Eigen::VectorXcd::Ones(1); }});
  ASSERT_EQ(frs.size(), 1u);
  const FrequencyResponse& fr = frs[0];
  ASSERT_TRUE(fr.ok()) << fr.message;
  for (size_t o = 0; o < outs.size(); ++o) {
    const Complex y = fr.Output(outs[o].map)[0] * std::pow(Complex(0, w), outs[o].derivative);
    const double err = SteadyStateError(r, static_cast<int>(o), y, amplitude, w, n - 5000);
    std::cout << "[time response] series node, " << outs[o].map.name << ": error " << err << "\n";
    EXPECT_LT(err, kSteadyStateTol) << outs[o].map.name;
  }
}

TEST(TimeResponseTest, TrackInputsCarryTheDelaysOfTheFrequencyDomain) {
  // ξ(x) = cos(Ω x): u_j(t) must equal Re(û_j e^{iωt}) with TrackInputPhasors' û_j, ω = ΩV.
  linearize::LinearSystem s = SeriesDamperMass();
  s.Ku = Eigen::MatrixXd::Zero(2, 3);
  s.Cu = Eigen::MatrixXd::Zero(2, 3);
  s.input_x_m = {1.2, 7.0, -3.1};
  const double omega = 0.9, v = 25.0;
  TrackProfile p{"cos", Eigen::Vector3d(1, 1, 1),
                 [&](double x0, double dx, int n, int max_d) {
                   Eigen::MatrixXd out(max_d + 1, n);
                   for (int i = 0; i < n; ++i) {
                     const double x = x0 + i * dx;
                     for (int d = 0; d <= max_d; ++d) {
                       out(d, i) = std::pow(omega, d) * std::cos(omega * x + d * kTwoPi / 4);
                     }
                   }
                   return out;
                 }};
  const SampledInputs in = SampleTrackInputs(s, {p}, v, 0.3, 0.01, 50, 2);
  const Eigen::VectorXcd phasor = TrackInputPhasors(s, omega * v / kTwoPi, v);
  for (int d = 0; d <= 2; ++d) {
    for (int i = 0; i < 50; ++i) {
      const double t = 0.3 + 0.01 * i;
      for (int j = 0; j < 3; ++j) {
        const double expected =
            (phasor[j] * std::pow(Complex(0, omega * v), d) * std::exp(Complex(0, omega * v * t)))
                .real();
        EXPECT_NEAR(in.derivatives[d](j, i), expected, 1e-12 * std::pow(omega * v, d));
      }
    }
  }
  EXPECT_THROW(SampleTrackInputs(s, {p}, 0.0, 0, 0.01, 5, 0), std::invalid_argument);
  p.gains = Eigen::Vector2d(1, 1);
  EXPECT_THROW(SampleTrackInputs(s, {p}, v, 0, 0.01, 5, 0), std::invalid_argument);
}

TEST(TimeResponseTest, NumericalTroubleIsAStatusNeverNaN) {
  // A massless node tied only by springs (no damper: not a first-order state).
  linearize::LinearSystem s = SeriesDamperMass();
  s.C.setZero();
  s.Cu.setZero();
  const SampledInputs in = Sinusoid(1, 1.0, 1.0, 1e-3, 100);
  TimeResponse r = SolveTimeResponse(s, {Dof(2, 0, 0, "z")}, in);
  EXPECT_EQ(r.status, core::SolveStatus::kSingular);
  EXPECT_NE(r.message.find("C00 singular"), std::string::npos);
  EXPECT_EQ(r.outputs.size(), 0);
  // Non-finite input, missing input derivatives, inconsistent output.
  SampledInputs bad = in;
  bad.derivatives[0](0, 7) = NAN;
  EXPECT_EQ(SolveTimeResponse(SeriesDamperMass(), {Dof(2, 0, 0, "z")}, bad).status,
            core::SolveStatus::kInvalidInput);
  SampledInputs short_in = in;
  short_in.derivatives.resize(1);
  r = SolveTimeResponse(SeriesDamperMass(), {Dof(2, 0, 2, "z''")}, short_in);
  EXPECT_EQ(r.status, core::SolveStatus::kInvalidInput);
  EXPECT_NE(r.message.find("derivatives up to order 2"), std::string::npos);
  EXPECT_EQ(SolveTimeResponse(SeriesDamperMass(), {Dof(3, 0, 0, "z")}, in).status,
            core::SolveStatus::kInvalidInput);
  SampledInputs no_step = in;
  no_step.time_step_s = 0.0;
  EXPECT_EQ(SolveTimeResponse(SeriesDamperMass(), {}, no_step).status, core::SolveStatus::kInvalidInput);
  // An unstable system (negative stiffness, e^{1000 t}) overflows: a status, not inf/NaN.
  linearize::LinearSystem unstable = Oscillator(1.0, 0.0, -1e6);
  r = SolveTimeResponse(unstable, {Dof(1, 0, 0, "x")}, Sinusoid(1, 1.0, 1.0, 1e-2, 200));
  EXPECT_EQ(r.status, core::SolveStatus::kNoConvergence);
  EXPECT_EQ(r.outputs.size(), 0);
  // Singular mass matrix among the DOFs with mass.
  linearize::LinearSystem two = SeriesDamperMass();
  two.M = Eigen::Matrix2d{{1, 1}, {1, 1}};
  EXPECT_EQ(SolveTimeResponse(two, {}, in).status, core::SolveStatus::kSingular);
}

// ---- Time-domain realisation against the frequency-domain random response ----
//
// The realisation is ξ(x) = Σ a_m cos(Ω_m x + φ_m) with Ω_m = (k0 + m)ΔΩ: at speed V the
// inputs are harmonics f_m = VΩ_m/2π, integer multiples of 1/T_p (T_p = 2π/(ΔΩ V)), and the
// steady response y = Σ A_m cos(2πf_m t + θ_m) with A_m²/2 = S_y(f_m) Δf (Δf = VΔΩ/2π,
// S_y from SolveRandomResponse). The bounds used:
//  (a) rms. Over one full period, sampled at M = T_p/h > 2 max(k0 + m) points, the mean
//      square of y is exactly Σ S_y(f_m) Δf whatever the phases: the random-phase record of
//      one period has no statistical error in its mean square (a Gaussian record of the
//      same length would have a relative SE of the rms of 1/(2√(B_eff T)), printed for
//      comparison). The time-domain errors are deterministic: the input interpolation
//      (each harmonic met with sinc²(ωh/2), so the mean square is low by at most
//      Σ S_y Δf (1 − sinc⁴)/Σ S_y Δf; bound twice that) and the start-up transient (whole
//      periods of spin-up until the slowest mode seen by the output is down to 1e-7;
//      +1e-6). Σ S_y Δf vs ∫ S_y df is the midpoint rule: bound twice its Richardson
//      estimate (4/3)|Σ_Δf − Σ_Δf/2|. The rms bound is half the sum of the two relative
//      mean-square bounds.
//  (b) Welch. For independent uniform phases the expected estimate is exactly
//      E P_k = 2/(f_s Σw²) Σ_m (A_m²/4)(|W(f_k − f_m)|² + |W(f_k + f_m)|²), W the Hann
//      window's transform (the frequency-domain S_y seen through the estimator's spectral
//      window; bins ≥ 2 are unaffected by the per-segment mean removal). Many harmonics per
//      bin make the DFT nearly complex Gaussian, so P_k/E P_k ≈ χ²_ν/ν with ν = (seeds) ×
//      the Welch ν of one period: per-bin bound ±4.5 sd (Wilson–Hilferty quantiles), and
//      the mean ratio over the bins within 4 sd = 4 √(2·1.94/(ν · bins)) (1.94: correlation
//      of neighbouring Hann bins). The bias E P/S_y − 1 at the S_y peak is printed: it is
//      the window smoothing, not an error of either route.

struct RealisationCheck {
  double ms_fd_integral = 0.0;   ///< ∫ S_y df over the realised band (fine log grid)
  double ms_fd_discrete = 0.0;   ///< Σ S_y(f_m) Δf at the harmonics
  double midpoint_bound = 0.0;   ///< 2 × Richardson estimate of the midpoint-rule error
  double interpolation_bound = 0.0;   ///< 2 × Σ S_y Δf (1 − sinc⁴(ωh/2)) / Σ S_y Δf + 1e-6
  std::vector<double> ms_td;     ///< mean square over one period, per seed
  double gaussian_rms_se = 0.0;  ///< relative SE of the rms of a Gaussian record of one period
  double welch_nu = 0.0, welch_lo = 0.0, welch_hi = 0.0, welch_worst = 1.0,
         welch_mean_ratio = 0.0, welch_mean_bound = 0.0;
  double welch_peak_hz = 0.0, welch_peak_bias = 0.0;   ///< E[P]/S_y − 1 at the S_y peak
  double welch_total_ratio = 0.0;   ///< Σ P Δf over every bin / Σ S_y Δf
  int welch_bins = 0;
  int spin_up_periods = 0;
  double period_s = 0.0, time_step_s = 0.0;
};

// Dirichlet kernel D(q) = Σ_{j<L} e^{−2πi q j/M} and the periodic Hann window's transform
// W(q) = ½D(q) − ¼D(q − M/L) − ¼D(q + M/L), at θ = 2πq/M (integer q).
Complex Dirichlet(long q, int len, long m) {
  if (q % m == 0) return Complex(len, 0.0);
  const double t = M_PI * static_cast<double>(q) / static_cast<double>(m);
  return std::exp(Complex(0.0, -t * (len - 1))) * (std::sin(t * len) / std::sin(t));
}
Complex HannTransform(long q, int len, long m) {
  const long r = m / len;
  return 0.5 * Dirichlet(q, len, m) - 0.25 * Dirichlet(q - r, len, m) -
         0.25 * Dirichlet(q + r, len, m);
}

RealisationCheck RunRealisationCheck(const linearize::LinearSystem& s, const RandomOutput& out,
                                     const psd::TrackSpectrum& spectrum,
                                     const Eigen::VectorXd& gains, double v,
                                     const psd::TrackRealisationOptions& band,
                                     const std::vector<std::uint64_t>& seeds, int samples_per_period,
                                     int segment_length) {
  RealisationCheck c;
  // Frequency domain at the harmonics (band and grid do not depend on the seed).
  const psd::TrackRealisation shape(spectrum, band);
  const int nh = band.num_harmonics;
  const double dw = shape.delta_omega_rad_per_m();
  const double df = v * dw / kTwoPi, period_s = shape.period_m() / v;
  const double h = period_s / samples_per_period, fs = 1.0 / h;
  std::vector<double> f_harm(nh), f_half(2 * nh);
  for (int k = 0; k < nh; ++k) f_harm[k] = v * shape.wavenumbers_rad_per_m()[k] / kTwoPi;
  for (int k = 0; k < 2 * nh; ++k) f_half[k] = f_harm[0] + (k / 2.0 - 0.25) * df;
  const double f_lo = f_harm[0] - 0.5 * df, f_hi = f_harm[nh - 1] + 0.5 * df;
  std::vector<double> f_fine(6000);
  for (size_t k = 0; k < f_fine.size(); ++k) {
    f_fine[k] = f_lo * std::pow(f_hi / f_lo, static_cast<double>(k) / (f_fine.size() - 1));
  }
  const RandomComponent comp{spectrum.name(), gains,
                             [&](double f) { return spectrum.Temporal(f, v); }};
  const RandomResponse rh = SolveRandomResponse(s, {out}, f_harm, {comp}, v);
  const RandomResponse r2 = SolveRandomResponse(s, {out}, f_half, {comp}, v);
  const RandomResponse rf = SolveRandomResponse(s, {out}, f_fine, {comp}, v);
  if (!rh.ok() || !r2.ok() || !rf.ok()) {
    ADD_FAILURE() << "random response failed: " << rh.message << r2.message << rf.message;
    return c;
  }
  double ms_half = 0.0, foh = 0.0, s2 = 0.0;
  for (int k = 0; k < nh; ++k) {
    const double p = rh.psd(0, k) * df;
    c.ms_fd_discrete += p;
    s2 += rh.psd(0, k) * rh.psd(0, k) * df;
    const double x = kTwoPi * f_harm[k] * h / 2;
    foh += p * (1.0 - std::pow(std::sin(x) / x, 4));
  }
  for (int k = 0; k < 2 * nh; ++k) ms_half += r2.psd(0, k) * df / 2;
  const std::vector<double> g(rf.psd.row(0).data(), rf.psd.row(0).data() + rf.psd.cols());
  c.ms_fd_integral = psd::MeanSquare(f_fine, g, f_lo, f_hi);
  c.midpoint_bound = 2.0 * std::abs(4.0 / 3.0 * (c.ms_fd_discrete - ms_half));
  c.interpolation_bound = 2.0 * foh / c.ms_fd_discrete + 1e-6;
  // Gaussian process, record T: var(ms)/ms² ≈ 1/(B_eff T), B_eff = (∫S)²/∫S²; rms half.
  c.gaussian_rms_se =
      0.5 / std::sqrt(c.ms_fd_discrete * c.ms_fd_discrete / s2 * period_s);

  // Spin-up: whole periods until the slowest mode seen by the output has decayed by 1e-7
  // (FULL's truck pitch modes are undamped but do not reach the car body: |Cq φ| = 0).
  const ModesResult modes = ComputeModes(s);
  if (!modes.ok() || modes.modes.empty()) {
    ADD_FAILURE() << "modes: " << modes.message;
    return c;
  }
  double sigma = INFINITY;
  for (const Mode& md : modes.modes) {
    if (std::abs((out.map.Cq.cast<Complex>() * md.shape).value()) > 1e-9) sigma = std::min(sigma, -md.eigenvalue.real());
  }
  if (!(sigma > 0.0)) {
    ADD_FAILURE() << "the system is not asymptotically stable (slowest decay rate " << sigma << ")";
    return c;
  }
  const int spin_up = static_cast<int>(std::ceil(std::log(1e7) / (sigma * period_s)));
  const int total = (spin_up + 1) * samples_per_period;
  c.spin_up_periods = spin_up;
  c.period_s = period_s;
  c.time_step_s = h;

  std::vector<double> welch_sum;
  psd::WelchPsd last;
  for (std::uint64_t seed : seeds) {
    psd::TrackRealisationOptions o = band;
    o.seed = seed;
    const psd::TrackRealisation real(spectrum, o);
    const TrackProfile profile{
        spectrum.name(), gains,
        [&](double x0, double dx, int n, int max_d) { return real.Sample(x0, dx, n, max_d); }};
    const SampledInputs in = SampleTrackInputs(s, {profile}, v, 0.0, h, total, out.derivative);
    const TimeResponse tr = SolveTimeResponse(s, {out}, in);
    if (!tr.ok()) {
      ADD_FAILURE() << "time response: " << tr.message;
      return c;
    }
    const Eigen::VectorXd y = tr.outputs.row(0).tail(samples_per_period).transpose();
    c.ms_td.push_back(y.squaredNorm() / samples_per_period);
    const std::vector<double> yv(y.data(), y.data() + y.size());
    last = psd::EstimateWelchPsd(yv, fs, {segment_length});
    if (welch_sum.empty()) welch_sum.assign(last.psd.size(), 0.0);
    for (size_t k = 0; k < last.psd.size(); ++k) welch_sum[k] += last.psd[k] / seeds.size();
  }
  // Expected Welch estimate of the harmonic sum (independent uniform phases):
  //   E P_k = 2/(f_s Σw²) Σ_m (A_m²/4)(|W(f_k − f_m)|² + |W(f_k + f_m)|²),  A_m² = 2 S_y(f_m) Δf.
  const long m_samples = samples_per_period;
  const long ratio_bins = m_samples / segment_length;   // f_k = k·ratio/T_p, f_m = (k0+m)/T_p
  const double sum_w2 = 3.0 * segment_length / 8.0;
  c.welch_nu = last.equivalent_dof * static_cast<double>(seeds.size());
  c.welch_lo = std::pow(1 - 2 / (9 * c.welch_nu) - 4.5 * std::sqrt(2 / (9 * c.welch_nu)), 3);
  c.welch_hi = std::pow(1 - 2 / (9 * c.welch_nu) + 4.5 * std::sqrt(2 / (9 * c.welch_nu)), 3);
  double peak_sy = 0.0;
  for (size_t k = 0; k < welch_sum.size(); ++k) {
    const double fk = last.frequencies_hz[k];
    if (fk < f_lo + 3 * last.resolution_hz || fk > f_hi - 3 * last.resolution_hz) continue;
    double expected = 0.0;
    for (int mh = 0; mh < nh; ++mh) {
      const long idx = shape.first_harmonic_index() + mh;
      const double a2 = 2.0 * rh.psd(0, mh) * df;
      expected += a2 / 4.0 *
                  (std::norm(HannTransform(static_cast<long>(k) * ratio_bins - idx,
                                           segment_length, m_samples)) +
                   std::norm(HannTransform(static_cast<long>(k) * ratio_bins + idx,
                                           segment_length, m_samples)));
    }
    expected *= 2.0 / (fs * sum_w2);
    const double ratio = welch_sum[k] / expected;
    EXPECT_GT(ratio, c.welch_lo) << fk << " Hz";
    EXPECT_LT(ratio, c.welch_hi) << fk << " Hz";
    if (std::abs(ratio - 1) > std::abs(c.welch_worst - 1)) c.welch_worst = ratio;
    c.welch_mean_ratio += ratio;
    ++c.welch_bins;
    const double sy = psd::InterpolatePsd(f_fine, g, fk);
    if (sy > peak_sy) {
      peak_sy = sy;
      c.welch_peak_hz = fk;
      c.welch_peak_bias = expected / sy - 1;
    }
  }
  c.welch_mean_ratio /= std::max(1, c.welch_bins);
  for (double p : welch_sum) c.welch_total_ratio += p * last.resolution_hz / c.ms_fd_discrete;
  c.welch_mean_bound =
      4.0 * std::sqrt(2.0 / (c.welch_nu * c.welch_bins) * (1.0 + 8.0 / 9.0 + 1.0 / 18.0));
  return c;
}

void ReportAndCheck(const std::string& what, const RealisationCheck& c) {
  const double rms_fd = std::sqrt(c.ms_fd_integral);
  std::cout << fmt::format(
      "[realisation vs random response] {}\n"
      "  FD: rms sqrt(int S_y df) = {:.6g}, sqrt(sum S_y df) at the harmonics = {:.6g}, "
      "midpoint rule difference {:.3e} of the mean square (bound {:.3e})\n",
      what, rms_fd, std::sqrt(c.ms_fd_discrete),
      (c.ms_fd_discrete - c.ms_fd_integral) / c.ms_fd_integral,
      c.midpoint_bound / c.ms_fd_integral);
  EXPECT_LE(std::abs(c.ms_fd_discrete - c.ms_fd_integral), c.midpoint_bound + 1e-9 * c.ms_fd_integral)
      << what;
  for (size_t i = 0; i < c.ms_td.size(); ++i) {
    const double rel = c.ms_td[i] / c.ms_fd_discrete - 1;
    const double rel_rms = std::sqrt(c.ms_td[i]) / rms_fd - 1;
    std::cout << fmt::format(
        "  TD seed {}: rms = {:.6g}; vs FD sum {:+.3e} in mean square (bound {:.3e}, exact for "
        "random phases over a full period up to interpolation); vs FD integral {:+.3e} in rms "
        "(bound {:.3e}; a Gaussian record of the same length would have SE {:.3e})\n",
        i + 1, std::sqrt(c.ms_td[i]), rel, c.interpolation_bound, rel_rms,
        0.5 * (c.interpolation_bound + c.midpoint_bound / c.ms_fd_integral),
        c.gaussian_rms_se);
    EXPECT_LE(std::abs(rel), c.interpolation_bound) << what << " seed " << i + 1;
    EXPECT_LE(std::abs(rel_rms), 0.5 * (c.interpolation_bound + c.midpoint_bound / c.ms_fd_integral))
        << what << " seed " << i + 1;
  }
  std::cout << fmt::format(
      "  Welch ({} seeds averaged, nu = {:.1f}): {} bins, per-bin bound [{:.3f}, {:.3f}] "
      "(4.5 sd, Wilson-Hilferty), worst ratio to E[P] {:.3f}, mean ratio {:.4f} (bound 1 +- "
      "{:.4f}); window bias E[P]/S_y - 1 at the S_y peak ({:.3f} Hz) {:+.3f}; "
      "sum P df / sum S_y df = {:.4f}\n"
      "  record: period {:.3f} s, step {:.3e} s, {} spin-up period(s)\n",
      c.ms_td.size(), c.welch_nu, c.welch_bins, c.welch_lo, c.welch_hi, c.welch_worst,
      c.welch_mean_ratio, c.welch_mean_bound, c.welch_peak_hz, c.welch_peak_bias,
      c.welch_total_ratio, c.period_s,
      c.time_step_s, c.spin_up_periods);
  EXPECT_GT(c.welch_bins, 50) << what;
  EXPECT_NEAR(c.welch_mean_ratio, 1.0, c.welch_mean_bound) << what;
  ::testing::Test::RecordProperty("rms_fd", fmt::format("{:.6g}", rms_fd));
  if (!c.ms_td.empty()) {
    ::testing::Test::RecordProperty("rms_td_seed1", fmt::format("{:.6g}", std::sqrt(c.ms_td[0])));
  }
}

TEST(TimeResponseTest, FullOnErriHighRealisationMatchesTheRandomResponse) {
  const testing::FullCar fc = testing::LoadFullCar("full/intercity_1970s_random_erri.deck");
  ASSERT_EQ(fc.psd_spec, "ERRI:high");
  // fc: β = 0.05, the lightest damping
  RandomOutput centre = Dof(fc.system.num_dofs(), fc.car_z, 2, "car body centre acceleration");
  psd::TrackRealisationOptions band;   // 1–100 m: 0.36–36 Hz at 80 mph
  band.min_wavelength_m = 1.0;
  band.max_wavelength_m = 100.0;
  band.num_harmonics = 1000;
  const RealisationCheck c = RunRealisationCheck(
      fc.system, centre, psd::Erri(true, psd::Irregularity::kVertical),
      Eigen::VectorXd::Ones(fc.system.num_inputs()), fc.speed_mps, band, {1, 2, 3, 4}, 1 << 15,
      1 << 13);
  ReportAndCheck(fmt::format("FULL amfleet coach, beta {}, {:.2f} m/s, ERRI high vertical "
                             "1-100 m, 1000 harmonics, car body centre acceleration (m/s^2)",
                             fc.damping_ratio, fc.speed_mps),
                 c);
}

TEST(TimeResponseTest, LateralOnErriHighAlignmentRealisationMatchesTheRandomResponse) {
  const testing::LateralSample run = testing::LoadLateralSample("lateral/tsc_sample_iopt1.deck");
  ASSERT_EQ(run.iopt, 1);
  Eigen::VectorXd gains = Eigen::VectorXd::Zero(run.system.num_inputs());
  for (int j : run.wheelset_input) gains[j] = 1.0;   // alignment met by the four wheelsets
  RandomOutput body = Dof(run.system.num_dofs(), run.dof[6], 2, "car body lateral acceleration");
  psd::TrackRealisationOptions band;
  band.min_wavelength_m = 1.0;
  band.max_wavelength_m = 100.0;
  band.num_harmonics = 1000;
  const RealisationCheck c = RunRealisationCheck(
      run.system, body, psd::Erri(true, psd::Irregularity::kAlignment), gains, run.speed_mps, band,
      {1, 2, 3}, 1 << 15, 1 << 13);   // three seeds: five spin-up periods (0.44 Hz sway)
  ReportAndCheck(fmt::format("LATERAL TSC sample vehicle (IOPT 1), {:.2f} m/s, ERRI high "
                             "alignment 1-100 m, 1000 harmonics, car body lateral acceleration "
                             "(m/s^2)",
                             run.speed_mps),
                 c);
}

}  // namespace
}  // namespace railfreq::analysis
