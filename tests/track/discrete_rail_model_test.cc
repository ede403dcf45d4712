#include "railfreq/track/discrete_rail_model.h"

#include <algorithm>
#include <chrono>
#include <cmath>
#include <complex>
#include <iostream>
#include <stdexcept>
#include <string>
#include <vector>

#include <Eigen/Dense>
#include <fmt/format.h>
#include <gtest/gtest.h>

#include "railfreq/track/beam_on_foundation.h"
#include "railfreq/track/layered_support.h"
#include "support/compare_matrices.h"

namespace railfreq::track {
namespace {

using Complex = std::complex<double>;

// The receptances of a run that must succeed (the status is part of the check).
Eigen::MatrixXcd SolvedReceptances(const DiscreteRailModel& model, const std::vector<double>& x,
                                   double omega_rad_s) {
  const ReceptanceResult r = model.Receptances(x, omega_rad_s);
  EXPECT_EQ(r.status, core::SolveStatus::kSuccess) << r.message;
  return r.h;
}

using testing::CompareMatrices;
using testing::CompareRelative;

/// FE rail vs the closed-form infinite beam, away from resonance peaks (the HALF track-model check).
constexpr double kModelTol = 0.01;
/// Discrete supports vs the smeared continuous support s = SupportStiffness/d at 1 Hz.
constexpr double kSmearedSupportTol = 0.03;
/// H − Hᵀ relative to max |H|: round-off of the complex LU of D(ω) (seen ~2e-12).
constexpr double kSymmetryTol = 1e-10;

// UIC60 on ballasted track (../shared/data/track.md).
constexpr double kE = 210e9, kI = 3.055e-5, kMass = 60.64;
constexpr double kSpacing = 0.6;
constexpr double kWheelbase = 2.5;

RailBeam Uic60() { return RailBeam{kE * kI, kMass}; }

LayeredSupport Ballasted() {
  LayeredSupport s{};
  s.pad_stiffness_n_per_m = 200e6;
  s.pad_damping_ns_per_m = 28e3;
  s.sleeper_mass_kg = 150.0;
  s.ballast_stiffness_n_per_m = 40e6;
  s.ballast_damping_ns_per_m = 47e3;
  s.spacing_m = kSpacing;
  return s;
}

DiscreteRailOptions Continuous(double s, double c) {
  DiscreteRailOptions o;
  o.rail = Uic60();
  o.support = DiscreteRailOptions::Support::kContinuous;
  o.continuous_stiffness_n_per_m2 = s;
  o.continuous_damping_ns_per_m2 = c;
  o.node_points_x_m = {0.0, kWheelbase};
  return o;
}

DiscreteRailOptions Discrete() {
  DiscreteRailOptions o;
  o.rail = Uic60();
  o.support = DiscreteRailOptions::Support::kDiscrete;
  o.discrete = Ballasted();
  o.support_offset_m = 0.0;  // a support under x = 0; x = d/2 is mid-span
  return o;
}

// "Ballast-like" continuous foundation of the brief: the ballast layer smeared over d.
constexpr double kS = 40e6 / kSpacing, kC = 47e3 / kSpacing;
double TrackResonanceHz() { return std::sqrt(kS / kMass) / (2 * M_PI); }
double RelativeError(Complex a, Complex b) { return std::abs(a - b) / std::abs(b); }

TEST(DiscreteRailModelTest, ContinuousFoundationMatchesBeamReceptance) {
  const DiscreteRailModel model(Continuous(kS, kC));
  const std::vector<double> points{0.0, kWheelbase};
  const double f_res = TrackResonanceHz();
  const std::vector<double> f_hz{20, 50, 100, f_res, 200, 400, 800};
  std::cout << fmt::format("FE ({} DOFs) vs BeamReceptance, s = {:.4g} N/m², c = {:.4g} N·s/m², "
                           "track resonance {:.1f} Hz\n",
                           model.num_dofs(), kS, kC, f_res);
  double worst = 0.0, worst_mag = 0.0;
  for (double f : f_hz) {
    const double w = 2 * M_PI * f;
    const Eigen::MatrixXcd h = SolvedReceptances(model, points, w);
    for (int i = 0; i < 2; ++i) {
      const Complex exact = BeamReceptance(Uic60(), Complex(kS, w * kC), w, points[i]);
      const double err = RelativeError(h(i, 0), exact);
      const double mag_err = std::abs(std::abs(h(i, 0)) / std::abs(exact) - 1.0);
      std::cout << fmt::format("  f = {:7.2f} Hz  x = {:3.1f} m  |α| = {:.5e} m/N  "
                               "complex error {:.2e}  magnitude error {:.2e}{}\n",
                               f, points[i], std::abs(exact), err, mag_err,
                               f == f_res ? "  (resonance)" : "");
      worst = std::max(worst, err);
      worst_mag = std::max(worst_mag, mag_err);
      EXPECT_LT(err, kModelTol) << "f = " << f << " Hz, x = " << points[i] << " m";
    }
  }
  std::cout << fmt::format("  worst complex error {:.2e}, worst magnitude error {:.2e}\n", worst,
                           worst_mag);
}

TEST(DiscreteRailModelTest, HalvingTheElementSizeChangesLessThanTheTolerance) {
  DiscreteRailOptions coarse = Continuous(kS, kC);
  DiscreteRailOptions fine = coarse;
  fine.max_element_length_m = 0.5 * coarse.max_element_length_m;
  const DiscreteRailModel a(coarse), b(fine);
  const std::vector<double> points{0.0, kWheelbase};
  double worst = 0.0;
  for (double f : {20.0, TrackResonanceHz(), 800.0, 2000.0}) {
    const Eigen::MatrixXcd ha = SolvedReceptances(a, points, 2 * M_PI * f);
    const Eigen::MatrixXcd hb = SolvedReceptances(b, points, 2 * M_PI * f);
    for (int i = 0; i < 2; ++i) {
      const double change = RelativeError(ha(i, 0), hb(i, 0));
      worst = std::max(worst, change);
      EXPECT_LT(change, kModelTol) << "f = " << f << " Hz, x = " << points[i] << " m";
    }
  }
  std::cout << fmt::format("h = {} m → {} m: largest change {:.2e} (20 Hz … 2 kHz)\n",
                           coarse.max_element_length_m, fine.max_element_length_m, worst);
}

TEST(DiscreteRailModelTest, StaticLimitIsZimmermann) {
  const DiscreteRailModel model(Continuous(kS, kC));
  const double w = 2 * M_PI * 1e-3;
  const Eigen::MatrixXcd h = SolvedReceptances(model, {0.0, kWheelbase}, w);
  const double beta = std::pow(kS / (4 * kE * kI), 0.25);
  const double w0 = beta / (2 * kS);
  const double bl = beta * kWheelbase;
  const double ratio = std::exp(-bl) * (std::cos(bl) + std::sin(bl));
  std::cout << fmt::format("static: FE {:.6e} m/N, Zimmermann β/(2s) = {:.6e} m/N; "
                           "G12/G11 FE {:.6f}, e^(−βℓ)(cos βℓ + sin βℓ) = {:.6f}\n",
                           h(0, 0).real(), w0, (h(1, 0) / h(0, 0)).real(), ratio);
  EXPECT_TRUE(CompareRelative(h(0, 0).real(), w0, 1e-4));
  EXPECT_LT(std::abs(h(0, 0).imag()), 1e-4 * w0);
  EXPECT_NEAR((h(1, 0) / h(0, 0)).real(), ratio, 1e-4);
}

TEST(DiscreteRailModelTest, DiscreteSupportsAtLowFrequencyMatchSmearedSupport) {
  const DiscreteRailModel model(Discrete());
  const double w = 2 * M_PI * 1.0;
  const Eigen::MatrixXcd h = SolvedReceptances(model, {0.0, 0.5 * kSpacing}, w);
  const Complex s = SupportStiffness(Ballasted(), w) / kSpacing;
  const Complex smeared = BeamReceptance(Uic60(), s, w, 0.0);
  const double above = RelativeError(h(0, 0), smeared);
  const double mid = RelativeError(h(1, 1), smeared);
  std::cout << fmt::format("1 Hz: smeared {:.5e} m/N; above a support {:.5e} m/N ({:+.2f} %), "
                           "mid-span {:.5e} m/N ({:+.2f} %)\n",
                           std::abs(smeared), std::abs(h(0, 0)),
                           100 * (std::abs(h(0, 0)) / std::abs(smeared) - 1), std::abs(h(1, 1)),
                           100 * (std::abs(h(1, 1)) / std::abs(smeared) - 1));
  EXPECT_LT(above, kSmearedSupportTol);
  EXPECT_LT(mid, kSmearedSupportTol);
  // Mid-span is softer than above a support.
  EXPECT_GT(std::abs(h(1, 1)), std::abs(h(0, 0)));
}

TEST(DiscreteRailModelTest, PinnedPinnedResonanceIsAMidSpanPeak) {
  const DiscreteRailModel model(Discrete());  // the default model (d/8 elements, 120 m)
  // Euler–Bernoulli pinned-pinned frequency (π/d)² sqrt(EI/m)/2π = 1419 Hz for d = 0.6 m
  // (shear deformation, absent here, brings the measured value near 1 kHz).
  const double f_pp = std::pow(M_PI / kSpacing, 2) * std::sqrt(kE * kI / kMass) / (2 * M_PI);
  const std::vector<double> points{0.0, 0.5 * kSpacing};
  std::vector<double> f_hz, mid, above;
  const auto start = std::chrono::steady_clock::now();
  for (int k = 0; k <= 80; ++k) {
    const double f = (0.9 + 0.0025 * k) * f_pp;
    const Eigen::MatrixXcd h = SolvedReceptances(model, points, 2 * M_PI * f);
    f_hz.push_back(f);
    above.push_back(std::abs(h(0, 0)));
    mid.push_back(std::abs(h(1, 1)));
  }
  const double seconds =
      std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
  const int n = static_cast<int>(f_hz.size());
  int peak = 0, dip = 0;
  for (int k = 1; k < n; ++k) {
    if (mid[k] > mid[peak]) peak = k;
    if (above[k] < above[dip]) dip = k;
  }
  std::cout << fmt::format("pinned-pinned: EB estimate {:.1f} Hz; mid-span peak at {:.1f} Hz, "
                           "|α_mid| = {:.3e} m/N ({:.1f} × its value at 0.9 f_pp), "
                           "|α_support| there = {:.3e} m/N (ratio {:.1f}), support minimum at "
                           "{:.1f} Hz; {} DOFs, {:.2f} ms per frequency (2 points)\n",
                           f_pp, f_hz[peak], mid[peak], mid[peak] / mid[0], above[peak],
                           mid[peak] / above[peak], f_hz[dip], model.num_dofs(),
                           1e3 * seconds / n);
  // An interior maximum of the mid-span receptance within 1 % of the estimate, standing
  // well above the band edges and the support receptance.
  EXPECT_GT(peak, 0);
  EXPECT_LT(peak, n - 1);
  EXPECT_NEAR(f_hz[peak] / f_pp, 1.0, 0.01);
  EXPECT_GT(mid[peak], 2 * std::max(mid[0], mid[n - 1]));
  EXPECT_GT(mid[peak] / above[peak], 3.0);
  // Above a support there is no peak in the band ±10 % (a dip instead).
  for (int k = 1; k + 1 < n; ++k) {
    EXPECT_FALSE(above[k] > above[k - 1] && above[k] > above[k + 1])
        << "support receptance peaks at " << f_hz[k] << " Hz";
  }
  EXPECT_LT(above[peak], above[0]);
}

TEST(DiscreteRailModelTest, ReceptanceMatrixIsSymmetric) {
  DiscreteRailOptions o = Discrete();
  o.node_points_x_m = {-1.23, kWheelbase};
  const DiscreteRailModel model(o);
  // Node points, a support, mid-span, and two points inside elements (interpolated).
  const std::vector<double> points{-1.23, 0.0, 0.3, 0.7777, kWheelbase, 3.01};
  for (double f : {1.0, 150.0, 1000.0}) {
    const Eigen::MatrixXcd h = SolvedReceptances(model, points, 2 * M_PI * f);
    EXPECT_TRUE(CompareMatrices(h, h.transpose(), kSymmetryTol * h.cwiseAbs().maxCoeff(),
                                testing::MatrixCompareType::kAbsolute))
        << "f = " << f << " Hz";
    EXPECT_GT(std::abs(h(0, 4)), 0.0);
  }
}

TEST(DiscreteRailModelTest, OffNodePointsAreHermiteInterpolated) {
  DiscreteRailOptions with_node = Continuous(kS, kC);
  DiscreteRailOptions without = with_node;
  without.node_points_x_m = {0.0};  // 2.5 m falls inside an element of h = 0.075 m
  const DiscreteRailModel a(with_node), b(without);
  double worst = 0.0;
  for (double f : {20.0, 200.0, 800.0}) {
    const Eigen::MatrixXcd ha = SolvedReceptances(a, {0.0, kWheelbase}, 2 * M_PI * f);
    const Eigen::MatrixXcd hb = SolvedReceptances(b, {0.0, kWheelbase}, 2 * M_PI * f);
    worst = std::max(worst, RelativeError(hb(1, 0), ha(1, 0)));
    EXPECT_LT(RelativeError(hb(1, 1), ha(1, 1)), kModelTol) << "f = " << f << " Hz";
    EXPECT_LT(RelativeError(hb(1, 0), ha(1, 0)), kModelTol) << "f = " << f << " Hz";
  }
  std::cout << fmt::format("off-node x = 2.5 m vs node: largest transfer difference {:.2e}\n",
                           worst);
}

TEST(DiscreteRailModelTest, EndDampingRampSuppressesReflections) {
  // A lightly damped foundation (c/10): without the ramp the free ends reflect.
  DiscreteRailOptions ramp = Continuous(kS, 0.1 * kC);
  DiscreteRailOptions bare = ramp;
  bare.end_damping_ns_per_m2 = 0.0;
  const DiscreteRailModel with_ramp(ramp), without_ramp(bare);
  double worst_ramp = 0.0, worst_bare = 0.0;
  for (double f : {250.0, 400.0, 800.0, 1500.0}) {
    const double w = 2 * M_PI * f;
    const Complex exact = BeamReceptance(Uic60(), Complex(kS, w * 0.1 * kC), w, 0.0);
    const double e_ramp = RelativeError(SolvedReceptances(with_ramp, {0.0}, w)(0, 0), exact);
    const double e_bare = RelativeError(SolvedReceptances(without_ramp, {0.0}, w)(0, 0), exact);
    std::cout << fmt::format("  c/10, f = {:6.1f} Hz: error with ramp {:.2e}, without {:.2e}\n",
                             f, e_ramp, e_bare);
    worst_ramp = std::max(worst_ramp, e_ramp);
    worst_bare = std::max(worst_bare, e_bare);
    EXPECT_LT(e_ramp, kModelTol) << "f = " << f << " Hz";
  }
  EXPECT_GT(worst_bare, 3 * worst_ramp);
}

TEST(DiscreteRailModelTest, InvalidOptionsThrowWithAMessage) {
  std::vector<std::pair<std::string, DiscreteRailOptions>> cases;
  auto add = [&](const std::string& name, auto edit) {
    DiscreteRailOptions o = Discrete();
    edit(o);
    cases.emplace_back(name, o);
  };
  add("EI", [](DiscreteRailOptions& o) { o.rail.bending_stiffness_n_m2 = 0.0; });
  add("mass", [](DiscreteRailOptions& o) { o.rail.mass_per_length_kg_per_m = -1.0; });
  add("length", [](DiscreteRailOptions& o) { o.track_length_m = NAN; });
  add("element", [](DiscreteRailOptions& o) { o.max_element_length_m = 0.0; });
  add("ramp", [](DiscreteRailOptions& o) { o.end_damping_length_m = 70.0; });
  add("ramp damping", [](DiscreteRailOptions& o) { o.end_damping_ns_per_m2 = -1.0; });
  add("node point", [](DiscreteRailOptions& o) { o.node_points_x_m = {61.0}; });
  add("spacing", [](DiscreteRailOptions& o) { o.discrete.spacing_m = 0.0; });
  add("pad", [](DiscreteRailOptions& o) { o.discrete.pad_stiffness_n_per_m = 0.0; });
  add("sleeper", [](DiscreteRailOptions& o) { o.discrete.sleeper_mass_kg = -150.0; });
  add("continuous", [](DiscreteRailOptions& o) {
    o.support = DiscreteRailOptions::Support::kContinuous;
    o.continuous_stiffness_n_per_m2 = -1.0;
  });
  for (const auto& [name, o] : cases) {
    std::string why;
    EXPECT_FALSE(o.IsValid(&why)) << name;
    EXPECT_FALSE(why.empty()) << name;
    try {
      DiscreteRailModel model(o);
      ADD_FAILURE() << name << ": no exception";
    } catch (const std::invalid_argument& e) {
      EXPECT_NE(std::string(e.what()).find(why), std::string::npos) << name << ": " << e.what();
    }
  }
  std::string why;
  EXPECT_TRUE(Discrete().IsValid(&why)) << why;
  const DiscreteRailModel model(Discrete());
  EXPECT_THROW(model.Receptances({60.5}, 1.0), std::invalid_argument);
  EXPECT_THROW(model.Receptances({0.0}, NAN), std::invalid_argument);
}

TEST(DiscreteRailModelTest, SingularDynamicStiffnessIsReturnedAsStatus) {
  // A free rail (no foundation, no ramp) at ω = 0: rigid-body modes, K singular.
  DiscreteRailOptions o = Continuous(0.0, 0.0);
  o.end_damping_ns_per_m2 = 0.0;
  const DiscreteRailModel model(o);
  const ReceptanceResult r = model.Receptances({0.0}, 0.0);
  EXPECT_EQ(r.status, core::SolveStatus::kSingular);
  EXPECT_NE(r.message.find("singular"), std::string::npos) << r.message;
  EXPECT_EQ(r.h.size(), 0);
}

// --- Large models (issue 16, goal 5): the band LU against independent routes -------------

/// FE rail (h = 0.075 m) vs the closed form below 400 Hz: the discretisation error, O(h⁴)
/// (the 120 m model shows 2e-6 there and halving h changes the result by < 2.2e-4 up to 2 kHz).
constexpr double kLongTrackTol = 1e-4;
/// Band LU (and UMFPACK) vs a dense LU of the same D(ω): two pivoted LUs of one matrix,
/// round-off only (seen ~1e-13 relative to max |H|).
constexpr double kSolverAgreementTol = 1e-10;

// H at node points by a dense partial-pivot LU of D(ω) = K + iωC − ω²M (unit loads on w).
Eigen::MatrixXcd DenseNodeReceptances(const DiscreteRailModel& model,
                                      const std::vector<double>& x, double w) {
  const Eigen::MatrixXcd d =
      Eigen::MatrixXd(model.stiffness_matrix()).cast<Complex>() +
      Complex(0.0, w) * Eigen::MatrixXd(model.damping_matrix()).cast<Complex>() -
      (w * w) * Eigen::MatrixXd(model.mass_matrix()).cast<Complex>();
  std::vector<int> dofs;
  for (double xp : x) {
    const auto& nx = model.node_x_m();
    const auto it = std::min_element(nx.begin(), nx.end(), [xp](double a, double b) {
      return std::abs(a - xp) < std::abs(b - xp);
    });
    EXPECT_LT(std::abs(*it - xp), 1e-9) << xp << " m is not a node";
    dofs.push_back(2 * static_cast<int>(it - nx.begin()));
  }
  Eigen::MatrixXcd b = Eigen::MatrixXcd::Zero(model.num_dofs(), x.size());
  for (size_t p = 0; p < x.size(); ++p) b(dofs[p], p) = 1.0;
  const Eigen::MatrixXcd sol = d.partialPivLu().solve(b);
  Eigen::MatrixXcd h(x.size(), x.size());
  for (size_t p = 0; p < x.size(); ++p) h.row(p) = sol.row(dofs[p]);
  return h;
}

TEST(DiscreteRailModelTest, BandAndSparseLuEqualDenseLuOnASmallModel) {
  DiscreteRailOptions o = Discrete();
  o.track_length_m = 12.0;   // 20 bays, 345 DOFs
  o.end_damping_length_m = 3.0;
  o.node_points_x_m = {kWheelbase};
  const DiscreteRailModel band(o);
  o.solver = DiscreteRailOptions::Solver::kSparseLu;
  const DiscreteRailModel sparse(o);
  EXPECT_EQ(band.bandwidth(), 4);
  // A support, mid-span, a node point, and a point near the end ramp.
  const std::vector<double> points{0.0, 0.5 * kSpacing, kWheelbase, -4.8};
  double worst_band = 0.0, worst_sparse = 0.0;
  for (double f : {0.5, 50.0, 150.0, 1000.0, 1419.0, 3000.0}) {
    const double w = 2 * M_PI * f;
    const Eigen::MatrixXcd dense = DenseNodeReceptances(band, points, w);
    const Eigen::MatrixXcd hb = SolvedReceptances(band, points, w);
    const Eigen::MatrixXcd hs = SolvedReceptances(sparse, points, w);
    const double scale = dense.cwiseAbs().maxCoeff();
    worst_band = std::max(worst_band, (hb - dense).cwiseAbs().maxCoeff() / scale);
    worst_sparse = std::max(worst_sparse, (hs - dense).cwiseAbs().maxCoeff() / scale);
    EXPECT_TRUE(CompareMatrices(hb, dense, kSolverAgreementTol * scale,
                                testing::MatrixCompareType::kAbsolute)) << "band, f = " << f;
    EXPECT_TRUE(CompareMatrices(hs, dense, kSolverAgreementTol * scale,
                                testing::MatrixCompareType::kAbsolute)) << "UMFPACK, f = " << f;
  }
  std::cout << fmt::format("{} DOFs: band LU vs dense LU {:.2e}, UMFPACK vs dense {:.2e} "
                           "(relative to max |H|, 0.5 Hz … 3 kHz)\n",
                           band.num_dofs(), worst_band, worst_sparse);
}

TEST(DiscreteRailModelTest, SweepEqualsSingleFrequencyCallsAndSurvivesASingularOne) {
  for (auto solver : {DiscreteRailOptions::Solver::kBandLu, DiscreteRailOptions::Solver::kSparseLu}) {
    // A free rail (no foundation, no ramp): singular at ω = 0 only.
    DiscreteRailOptions o = Continuous(0.0, 0.0);
    o.track_length_m = 12.0;
    o.end_damping_length_m = 0.0;
    o.solver = solver;
    const DiscreteRailModel model(o);
    const std::vector<double> omegas{2 * M_PI * 33.0, 0.0, 2 * M_PI * 410.0};
    const std::vector<ReceptanceResult> sweep = model.ReceptanceSweep({0.0, kWheelbase}, omegas);
    ASSERT_EQ(sweep.size(), omegas.size());
    EXPECT_EQ(sweep[1].status, core::SolveStatus::kSingular);
    for (size_t k : {0u, 2u}) {
      ASSERT_EQ(sweep[k].status, core::SolveStatus::kSuccess) << sweep[k].message;
      const ReceptanceResult one = model.Receptances({0.0, kWheelbase}, omegas[k]);
      EXPECT_EQ(sweep[k].h, one.h);   // the same arithmetic, bit for bit
    }
  }
}

// The discrete-support track at 50 000 DOFs (1.77 km, 8 elements per bay). Far from the
// ends the track is uniform: at 1 Hz the rail's deflection decays within a few metres
// (β = (s/4EI)^¼ ≈ 1.3 /m), so the large model must give the 120 m model's centre
// receptance and the same one 300 bays further on, and match the smeared support as
// the 120 m model does (DiscreteSupportsAtLowFrequencyMatchSmearedSupport).
TEST(DiscreteRailModelTest, FiftyThousandDofTrackIsUniformFarFromItsEnds) {
  DiscreteRailOptions o = Discrete();
  o.track_length_m = 1765.0;
  const double far = 300 * kSpacing;
  o.node_points_x_m = {far};
  const DiscreteRailModel large(o);
  const DiscreteRailModel small(Discrete());
  EXPECT_GE(large.num_dofs(), 50000);
  EXPECT_EQ(large.bandwidth(), 4);
  const double w = 2 * M_PI * 1.0;
  const std::vector<double> points{0.0, 0.5 * kSpacing, far, far + 0.5 * kSpacing};
  const Eigen::MatrixXcd h = SolvedReceptances(large, points, w);
  const Eigen::MatrixXcd h_small = SolvedReceptances(small, {0.0, 0.5 * kSpacing}, w);
  const Complex smeared =
      BeamReceptance(Uic60(), SupportStiffness(Ballasted(), w) / kSpacing, w, 0.0);
  std::cout << fmt::format("{} DOFs at 1 Hz: above a support {:.6e} m/N (120 m model: change "
                           "{:.1e}; 180 m further: {:.1e}; smeared {:+.2f} %), mid-span {:.6e} m/N\n",
                           large.num_dofs(), std::abs(h(0, 0)),
                           RelativeError(h(0, 0), h_small(0, 0)),
                           RelativeError(h(2, 2), h(0, 0)),
                           100 * (std::abs(h(0, 0)) / std::abs(smeared) - 1), std::abs(h(1, 1)));
  // Same local mesh, ends beyond any influence: round-off of the LU (1e-10).
  EXPECT_LT(RelativeError(h(0, 0), h_small(0, 0)), kSolverAgreementTol);
  EXPECT_LT(RelativeError(h(1, 1), h_small(1, 1)), kSolverAgreementTol);
  EXPECT_LT(RelativeError(h(2, 2), h(0, 0)), kSolverAgreementTol);
  EXPECT_LT(RelativeError(h(3, 3), h(1, 1)), kSolverAgreementTol);
  EXPECT_LT(RelativeError(h(0, 0), smeared), kSmearedSupportTol);
  EXPECT_LT(RelativeError(h(1, 1), smeared), kSmearedSupportTol);
  EXPECT_GT(std::abs(h(1, 1)), std::abs(h(0, 0)));
  // Transfer to a point 180 m away: nothing (the static decay e^(−β·180 m)).
  EXPECT_LT(std::abs(h(0, 2)), 1e-12 * std::abs(h(0, 0)));
}

// The same length on a continuous foundation (47 000 DOFs) against the closed-form
// receptance of the infinite beam (BeamReceptance), the reference of
// ContinuousFoundationMatchesBeamReceptance, from 1 Hz through the track resonance.
TEST(DiscreteRailModelTest, LongContinuousTrackMatchesBeamReceptance) {
  DiscreteRailOptions o = Continuous(kS, kC);
  o.track_length_m = 1765.0;
  const DiscreteRailModel model(o);
  EXPECT_GT(model.num_dofs(), 45000);
  EXPECT_EQ(model.bandwidth(), 3);
  const std::vector<double> points{0.0, kWheelbase};
  std::vector<double> omegas;
  for (double f : {1.0, 20.0, TrackResonanceHz(), 400.0}) omegas.push_back(2 * M_PI * f);
  const std::vector<ReceptanceResult> sweep = model.ReceptanceSweep(points, omegas);
  double worst = 0.0;
  for (size_t k = 0; k < omegas.size(); ++k) {
    ASSERT_EQ(sweep[k].status, core::SolveStatus::kSuccess) << sweep[k].message;
    const double w = omegas[k];
    for (int i = 0; i < 2; ++i) {
      const Complex exact = BeamReceptance(Uic60(), Complex(kS, w * kC), w, points[i]);
      const double err = RelativeError(sweep[k].h(i, 0), exact);
      worst = std::max(worst, err);
      EXPECT_LT(err, kLongTrackTol) << "f = " << w / (2 * M_PI) << " Hz, x = " << points[i];
    }
  }
  std::cout << fmt::format("{} DOFs, continuous foundation: largest error vs BeamReceptance "
                           "{:.2e} (1 Hz … 400 Hz)\n", model.num_dofs(), worst);
}

TEST(DiscreteRailModelTest, AbsurdSizesAreRefusedBeforeAllocation) {
  // 50 000 DOFs pass; a bound on the DOFs is known before the model is built.
  DiscreteRailOptions ok = Discrete();
  ok.track_length_m = 1765.0;
  std::string why;
  EXPECT_TRUE(ok.IsValid(&why)) << why;
  for (double length : {12.0, 120.0, 1765.0}) {
    DiscreteRailOptions o = Discrete();
    o.track_length_m = length;
    o.end_damping_length_m = std::min(20.0, 0.25 * length);
    o.node_points_x_m = {kWheelbase, -1.11};
    const DiscreteRailModel model(o);
    EXPECT_GE(o.MaxDofs(), model.num_dofs()) << length;
    EXPECT_LE(o.MaxDofs(), 1.25 * model.num_dofs()) << length;
  }
  // 2e11 supports, or 1.2e11 elements: refused (the old code went on to allocate them).
  DiscreteRailOptions supports = Discrete();
  supports.discrete.spacing_m = 6e-10;
  supports.max_element_length_m = 1.0;
  DiscreteRailOptions elements = Continuous(kS, kC);
  elements.max_element_length_m = 1e-9;
  for (const DiscreteRailOptions& o : {supports, elements}) {
    EXPECT_FALSE(o.IsValid(&why));
    EXPECT_NE(why.find("DOFs"), std::string::npos) << why;
    EXPECT_NE(why.find("limit"), std::string::npos) << why;
    EXPECT_THROW(DiscreteRailModel{o}, std::invalid_argument);
  }
}

}  // namespace
}  // namespace railfreq::track
