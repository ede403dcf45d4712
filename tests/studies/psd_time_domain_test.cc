// railfreq-psd's linear problem in the time domain: the three applied components (vertical,
// alignment, cross-level) realised as independent random-phase profiles, met by both
// wheelsets with their delays, integrated exactly (analysis::SolveTimeResponse) and compared
// with the frequency-domain mean square (analysis::SolveRandomResponse) at the harmonics.
//
// The three profiles share the harmonic grid Ω_k (one period L for all), so over one period
// the time-domain mean square is that of the phase-resolved sum
//   y(t) = Σ_k Re(Y_k e^{iω_k t}),  Y_k = Σ_c a_ck e^{iφ_ck} (iω_k)^r H_c(ω_k),
//   mean square = Σ_k |Y_k|²/2,
// H_c the response to the component's unit phasors g_cj e^{−iωτ_j}: a deterministic check
// of the delays, gains and relative phases of the components. Its bound (see
// tests/analysis/time_response_test.cc): the input interpolation of the exact piecewise-
// linear-input integrator, each harmonic met with sinc²(ωh/2) (twice Σ|Y|²(1 − sinc⁴)/Σ|Y|²),
// and the start-up transient (whole periods of spin-up until the slowest mode has decayed
// by 1e-7; + 1e-6). The PSD route Σ_c Σ_k S_y,c(f_k) Δf (= Σ_k Σ_c |a H_c|²/2, the
// expectation over the phases) then differs from it only by the cross terms of the
// components at the same frequencies, a statistical error: its standard deviation over the
// phases, √(Σ_k Σ_{c<c'} |Y_ck|²|Y_c'k|²)/(Σ|Y|²/2)·…, is computed and the difference held
// within 4 of them.
#include <cmath>
#include <complex>
#include <iostream>
#include <string>

#include <fmt/format.h>
#include <gtest/gtest.h>

#include "railfreq/analysis/complex_modes.h"
#include "railfreq/analysis/frequency_response.h"
#include "railfreq/analysis/random_response.h"
#include "railfreq/analysis/time_response.h"
#include "railfreq/studies/psd_study.h"
#include "railfreq/general_vehicle/vehicle_deck.h"
#include "railfreq/psd/track_realisation.h"

namespace railfreq::studies {
namespace {

TEST(PsdTimeDomainTest, ThreeComponentRealisationMatchesTheRandomResponse) {
  const std::string deck =
      "UNITS SI\nSPEED 30\nPSD ERRI:high\n"
      "CONTACT c TYPE=CONICAL LAMBDA=0.2 R0=0.45 L=0.75 F11=1e7 F22=1e7 F23=0 F33=0 KN=1e9\n"
      "BODY car ROLE=CARBODY MASS=30000 IXX=5e4 IYY=1.5e6 IZZ=1.5e6 X=0 Z=1.5 "
      "DOF=y+z+roll+pitch+yaw\n"
      "WHEELSET w1 MASS=1500 IXX=800 IYY=100 IZZ=800 X=8 CONTACT=c DOF=y+z+roll+yaw\n"
      "WHEELSET w2 MASS=1500 IXX=800 IYY=100 IZZ=800 X=-8 CONTACT=c DOF=y+z+roll+yaw\n"
      "SPRING p1 A=w1 B=car X=8 Y=1 Z=0.45 KX=5e6 KY=2.5e6 KZ=1e6 CY=1e4 CZ=1.5e4 MIRROR=Y\n"
      "SPRING p2 A=w2 B=car X=-8 Y=1 Z=0.45 KX=5e6 KY=2.5e6 KZ=1e6 CY=1e4 CZ=1.5e4 MIRROR=Y\n"
      "RIDEPOINT front X=8 Y=1 Z=1.5\n";
  const PsdProblem problem = BuildPsdProblem(general_vehicle::ParseVehicleDeck(deck, "td.deck"));
  ASSERT_EQ(problem.components.size(), 3u);
  const linearize::LinearSystem& sys = problem.system;
  const double v = problem.run.speed_mps;
  psd::TrackRealisationOptions band;
  band.min_wavelength_m = 1.0;
  band.max_wavelength_m = 100.0;
  band.num_harmonics = 600;
  std::vector<psd::TrackRealisation> profiles;
  std::vector<analysis::TrackProfile> track;
  for (size_t c = 0; c < problem.components.size(); ++c) {
    band.seed = 11 + c;
    profiles.emplace_back(problem.spectra[c], band);
  }
  for (size_t c = 0; c < profiles.size(); ++c) {
    const psd::TrackRealisation* r = &profiles[c];
    track.push_back({problem.components[c].name, problem.components[c].gains,
                     [r](double x0, double dx, int n, int d) { return r->Sample(x0, dx, n, d); }});
  }
  const psd::TrackRealisation& shape = profiles[0];
  const int nh = band.num_harmonics;
  const double df = v * shape.delta_omega_rad_per_m() / (2 * M_PI);
  const double period_s = shape.period_m() / v;
  const int per_period = 1 << 15;
  const double h = period_s / per_period;
  std::vector<double> f_harm(nh);
  for (int k = 0; k < nh; ++k) f_harm[k] = v * shape.wavenumbers_rad_per_m()[k] / (2 * M_PI);
  // Outputs: front vertical and lateral acceleration, and the car body roll angle.
  std::vector<analysis::RandomOutput> outputs = {problem.outputs[0], problem.outputs[1]};
  for (size_t i = 0; i < problem.dof_rows.size(); ++i) {
    if (sys.dof_names[problem.dof_rows[i]] == "CAR.roll") {
      outputs.push_back(problem.outputs[2 * problem.run.points.size() + i]);
    }
  }
  ASSERT_EQ(outputs.size(), 3u);
  const analysis::RandomResponse fd =
      analysis::SolveRandomResponse(sys, outputs, f_harm, problem.components, v);
  ASSERT_TRUE(fd.ok()) << fd.message;
  // Phase-resolved harmonic amplitudes Y_ck of each output.
  std::vector<Eigen::MatrixXcd> y(outputs.size(), Eigen::MatrixXcd::Zero(profiles.size(), nh));
  for (size_t c = 0; c < profiles.size(); ++c) {
    const Eigen::VectorXd g = problem.components[c].gains;
    const analysis::FrequencyResponse fr = analysis::SolveFrequencyResponse(
        sys, f_harm, [&](double f) -> Eigen::VectorXcd {
          return g.cast<std::complex<double>>().cwiseProduct(analysis::TrackInputPhasors(sys, f, v));
        });
    ASSERT_TRUE(fr.ok()) << fr.message;
    for (size_t o = 0; o < outputs.size(); ++o) {
      const Eigen::VectorXcd out = fr.Output(outputs[o].map);
      for (int k = 0; k < nh; ++k) {
        const std::complex<double> iw(0.0, 2 * M_PI * f_harm[k]);
        y[o](c, k) = profiles[c].amplitudes()[k] * std::polar(1.0, profiles[c].phases_rad()[k]) *
                     std::pow(iw, outputs[o].derivative) * out[k];
      }
    }
  }
  // Spin-up from the slowest decay rate of the system.
  const analysis::ModesResult modes = analysis::ComputeModes(sys);
  ASSERT_TRUE(modes.ok());
  double sigma = INFINITY;
  for (const analysis::Mode& m : modes.modes) sigma = std::min(sigma, -m.eigenvalue.real());
  ASSERT_GT(sigma, 0.0);
  const int spin_up = static_cast<int>(std::ceil(std::log(1e7) / (sigma * period_s)));
  ASSERT_LE(spin_up, 20);
  const int total = (spin_up + 1) * per_period;
  const analysis::SampledInputs u = analysis::SampleTrackInputs(sys, track, v, 0.0, h, total, 2);
  const analysis::TimeResponse td = analysis::SolveTimeResponse(sys, outputs, u);
  ASSERT_TRUE(td.ok()) << td.message;
  for (size_t o = 0; o < outputs.size(); ++o) {
    double ms_phase = 0.0, foh = 0.0, ms_psd = 0.0, cross_var = 0.0;
    for (int k = 0; k < nh; ++k) {
      const double p = 0.5 * std::norm(y[o].col(k).sum());
      const double x = M_PI * f_harm[k] * h;
      ms_phase += p;
      foh += p * (1.0 - std::pow(std::sin(x) / x, 4));
      ms_psd += fd.psd(o, k) * df;
      // Cross term Re(Y_c conj Y_c') of independent uniform phases: variance |Y_c|²|Y_c'|²/2.
      for (int c = 0; c < y[o].rows(); ++c) {
        for (int c2 = c + 1; c2 < y[o].rows(); ++c2) {
          cross_var += 0.5 * std::norm(y[o](c, k)) * std::norm(y[o](c2, k));
        }
      }
    }
    double ms_td = 0.0;
    for (int i = spin_up * per_period; i < total; ++i) ms_td += td.outputs(o, i) * td.outputs(o, i);
    ms_td /= per_period;
    const double bound = 2.0 * foh / ms_phase + 1e-6;
    const double rel = ms_td / ms_phase - 1.0;
    const double rel_psd = ms_psd / ms_phase - 1.0, sd_psd = std::sqrt(cross_var) / ms_phase;
    std::cout << fmt::format(
        "  {}: rms TD {:.6g}, phase-resolved {:.6g} (difference {:+.2e} in mean square, bound "
        "{:.2e}); PSD route {:.6g} ({:+.2e}, 4 sd of the component cross terms {:.2e}); period "
        "{:.2f} s, spin-up {} periods\n",
        outputs[o].map.name, std::sqrt(ms_td), std::sqrt(ms_phase), rel, bound, std::sqrt(ms_psd),
        rel_psd, 4 * sd_psd, period_s, spin_up);
    EXPECT_LE(std::abs(rel), bound) << outputs[o].map.name;
    EXPECT_LE(std::abs(rel_psd), 4 * sd_psd + 1e-9) << outputs[o].map.name;
    // Σ_c |Y_ck|² is the PSD route harmonic by harmonic (the amplitudes are √(2 S ΔΩ)).
    double ms_sum = 0.0;
    for (int k = 0; k < nh; ++k) ms_sum += 0.5 * y[o].col(k).squaredNorm();
    EXPECT_NEAR(ms_sum / ms_psd, 1.0, 1e-9) << outputs[o].map.name;
  }
}

}  // namespace
}  // namespace railfreq::studies
