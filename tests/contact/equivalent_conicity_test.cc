// Equivalent conicity (EN 15302): closed forms (cone, cone with a flat zone, Duffing
// oscillator via the elliptic integral, regression of a cubic), independence of e0 r0, the
// Standard's benchmark E1–E4 from its Δr files and from the reference profiles, the Δr
// file reader.
#include "railfreq/contact/equivalent_conicity.h"

#include <algorithm>
#include <array>
#include <cmath>
#include <filesystem>
#include <fstream>
#include <iostream>
#include <sstream>
#include <string>
#include <vector>

#include <gtest/gtest.h>

#include "railfreq/contact/contact_geometry.h"
#include "railfreq/contact/delta_r_io.h"
#include "railfreq/contact/profile_io.h"
#include "support/compare_matrices.h"
#include "support/en15302_benchmark.h"

namespace railfreq::contact {
namespace {

using testing::CompareRelative;
using testing::kTightTol;

constexpr double kPi = 3.14159265358979323846;
const std::filesystem::path kEn15302 = testing::En15302DataDir();

DeltaRFunction Tabulate(double y_max, double h, const std::function<double(double)>& f) {
  std::vector<double> y, dr;
  const int n = static_cast<int>(std::lround(y_max / h));
  for (int i = -n; i <= n; ++i) {
    y.push_back(i * h);
    dr.push_back(f(i * h));
  }
  return DeltaRFunction(y, dr);
}

TEST(EquivalentConicityTest, ConeGivesItsConicityAndKlingelsWavelength) {
  // Δr = 2λy: the kinematic equation is harmonic, λ_w = 2π √(e0 r0 / λ), tan γe = λ at
  // every amplitude; the regression gives λ too.
  const double lambda = 0.15;
  const DeltaRFunction dr = Tabulate(0.012, 1e-4, [&](double y) { return 2.0 * lambda * y; });
  KinematicConicityOptions o;
  o.e0_m = 0.75;
  o.r0_m = 0.46;
  const std::vector<double> amps = AmplitudeGrid(1e-4, 1e-4, 0.01);
  ASSERT_EQ(amps.size(), 100u);
  EXPECT_NEAR(amps.back(), 0.01, 1e-15);
  const auto k = KinematicEquivalentConicity(dr, amps, o);
  const auto r = RegressionEquivalentConicity(dr, amps);
  for (std::size_t i = 0; i < amps.size(); ++i) {
    ASSERT_EQ(k[i].status, ConicityStatus::kOk);
    EXPECT_TRUE(CompareRelative(k[i].tan_gamma_e, lambda, 1e-9)) << amps[i];
    EXPECT_TRUE(CompareRelative(k[i].wavelength_m, 2.0 * kPi * std::sqrt(0.75 * 0.46 / lambda),
                                1e-9));
    EXPECT_NEAR(k[i].y_lower_m, -amps[i], 1e-14);
    EXPECT_NEAR(k[i].y_upper_m, amps[i], 1e-14);
    EXPECT_TRUE(CompareRelative(r[i].tan_gamma_e, lambda, 1e-12)) << amps[i];
  }
}

TEST(EquivalentConicityTest, OffCentreConeOscillatesAboutItsEquilibrium) {
  // Δr = 2λ(y − y0): the same cone, displaced; turning points y0 ± ŷ.
  const double lambda = 0.08, y0 = 0.0013;
  const DeltaRFunction dr =
      Tabulate(0.012, 1e-4, [&](double y) { return 2.0 * lambda * (y - y0); });
  double eq = 0.0;
  ASSERT_TRUE(dr.Equilibrium(&eq));
  EXPECT_NEAR(eq, y0, 1e-15);
  const auto k = KinematicEquivalentConicity(dr, {0.001, 0.004, 0.0105});
  for (const auto& p : k) {
    ASSERT_EQ(p.status, ConicityStatus::kOk);
    EXPECT_TRUE(CompareRelative(p.tan_gamma_e, lambda, 1e-9));
    EXPECT_NEAR(p.y_lower_m, y0 - p.amplitude_m, 1e-14);
  }
  // ŷ = 0.011: the lower turning point y0 − ŷ = −9.7 mm fits, the upper 12.3 mm does not.
  EXPECT_EQ(KinematicEquivalentConicity(dr, {0.011})[0].status, ConicityStatus::kOutOfRange);
}

TEST(EquivalentConicityTest, ConeWithAFlatZoneByHand) {
  // Δr = 0 for |y| ≤ a, 2λ(y ∓ a) outside (case E4's shape). The wheelset crosses the flat
  // zone at the constant slope ω(ŷ − a), ω² = λ/(e0 r0), and spends half a harmonic period
  // π/ω on each cone:  L = (2π/ω)(1 + 2a/(π(ŷ − a))), so
  //   tan γe = λ / (1 + 2a/(π(ŷ − a)))²,   and 0 (L = ∞) for ŷ ≤ a.
  const double lambda = 0.3, a = 0.0017;
  const DeltaRFunction dr = Tabulate(0.01, 1e-4, [&](double y) {
    return std::abs(y) <= a ? 0.0 : 2.0 * lambda * (y - std::copysign(a, y));
  });
  for (double amp : {0.0018, 0.0025, 0.004, 0.0085}) {
    const auto p = KinematicEquivalentConicity(dr, {amp})[0];
    ASSERT_EQ(p.status, ConicityStatus::kOk);
    const double expected = lambda / std::pow(1.0 + 2.0 * a / (kPi * (amp - a)), 2);
    EXPECT_TRUE(CompareRelative(p.tan_gamma_e, expected, 1e-6)) << amp;
  }
  for (double amp : {0.0005, 0.0017}) {
    const auto p = KinematicEquivalentConicity(dr, {amp})[0];
    EXPECT_EQ(p.status, ConicityStatus::kInfiniteWavelength) << amp;
    EXPECT_EQ(p.tan_gamma_e, 0.0);
    EXPECT_TRUE(std::isinf(p.wavelength_m));
  }
}

TEST(EquivalentConicityTest, CubicDeltaRMatchesTheDuffingPeriod) {
  // Δr = 2λy + c y³ gives Duffing's equation y'' + αy + βy³ = 0, α = λ/(e0 r0),
  // β = c/(2 e0 r0), whose period at amplitude A is 4 K(k)/√(α + βA²),
  // k² = βA² / (2(α + βA²)) (K the complete elliptic integral of the first kind). Hence
  //   tan γe = π² (λ + cA²/2) / (4 K(k)²).
  // The table is linear between points 2 µm apart: O(h²) from the exact cubic.
  const double lambda = 0.1, c = 4000.0;  // 1/m²: Δr(10 mm) = 2 mm + 4 mm
  const DeltaRFunction dr =
      Tabulate(0.011, 2e-6, [&](double y) { return 2.0 * lambda * y + c * y * y * y; });
  KinematicConicityOptions o;
  o.e0_m = 0.7;
  o.r0_m = 0.5;
  const double alpha = lambda / (o.e0_m * o.r0_m), beta = c / (2.0 * o.e0_m * o.r0_m);
  for (double amp : {0.0005, 0.003, 0.007, 0.01}) {
    const double k = std::sqrt(beta * amp * amp / (2.0 * (alpha + beta * amp * amp)));
    const double kk = std::comp_ellint_1(k);
    const double expected = kPi * kPi * (lambda + 0.5 * c * amp * amp) / (4.0 * kk * kk);
    const auto p = KinematicEquivalentConicity(dr, {amp}, o)[0];
    ASSERT_EQ(p.status, ConicityStatus::kOk);
    EXPECT_TRUE(CompareRelative(p.tan_gamma_e, expected, 2e-6)) << amp;
    EXPECT_TRUE(CompareRelative(p.wavelength_m, 4.0 * kk / std::sqrt(alpha + beta * amp * amp),
                                1e-6));
    // Annex C regression: ½ slope of the least-squares line over ±ŷ = λ + 0.3 c ŷ² (exact
    // for the cubic; its linear interpolant between points h apart lies above it by up to
    // ≈ c|y|h²/4, which shifts the slope by ~c h² = 1.6e-8: absolute tolerance 2e-8).
    const auto g = RegressionEquivalentConicity(dr, {amp})[0];
    EXPECT_NEAR(g.tan_gamma_e, lambda + 0.3 * c * amp * amp, 2e-8) << amp;
  }
}

TEST(EquivalentConicityTest, IndependentOfE0AndR0) {
  // λ_w ∝ √(e0 r0) while tan γe = e0 r0 (2π/λ_w)² does not change.
  const DeltaRFunction dr =
      Tabulate(0.01, 1e-4, [](double y) { return 0.2 * y + 3e4 * y * std::abs(y); });
  KinematicConicityOptions a, b;
  a.e0_m = 0.75;
  a.r0_m = 0.46;
  b.e0_m = 0.5;
  b.r0_m = 0.3;
  const auto pa = KinematicEquivalentConicity(dr, {0.002, 0.006}, a);
  const auto pb = KinematicEquivalentConicity(dr, {0.002, 0.006}, b);
  for (int i = 0; i < 2; ++i) {
    EXPECT_TRUE(CompareRelative(pa[i].tan_gamma_e, pb[i].tan_gamma_e, 1e-13));
    EXPECT_TRUE(CompareRelative(pa[i].wavelength_m / pb[i].wavelength_m,
                                std::sqrt(0.75 * 0.46 / (0.5 * 0.3)), 1e-13));
  }
}

TEST(EquivalentConicityTest, StatusesAndErrors) {
  const DeltaRFunction positive = Tabulate(0.005, 1e-4, [](double y) { return 1e-3 + 0.1 * y; });
  // Δr > 0 from −5 mm (Δr = 0.5 mm) on: a zero only outside the table.
  EXPECT_EQ(KinematicEquivalentConicity(positive, {0.001})[0].status,
            ConicityStatus::kNoEquilibrium);
  const DeltaRFunction cone = Tabulate(0.005, 1e-4, [](double y) { return 0.1 * y; });
  EXPECT_EQ(KinematicEquivalentConicity(cone, {0.006})[0].status, ConicityStatus::kOutOfRange);
  EXPECT_EQ(RegressionEquivalentConicity(cone, {0.006})[0].status, ConicityStatus::kOutOfRange);
  EXPECT_THROW(KinematicEquivalentConicity(cone, {0.0}), std::invalid_argument);
  EXPECT_THROW(KinematicEquivalentConicity(cone, {NAN}), std::invalid_argument);
  KinematicConicityOptions bad;
  bad.e0_m = -1.0;
  EXPECT_THROW(KinematicEquivalentConicity(cone, {0.001}, bad), std::invalid_argument);
  EXPECT_THROW(DeltaRFunction({0.0, 0.0}, {0.0, 1.0}), std::invalid_argument);
  EXPECT_THROW(AmplitudeGrid(0.0, 1e-4, 1e-3), std::invalid_argument);
  EXPECT_STREQ(ToString(ConicityStatus::kInfiniteWavelength), "infinite_wavelength");
}

TEST(EquivalentConicityTest, AmplitudeAtTheTableEndIsComputedOrAbsent) {
  // Δr = 2λ(y − y_eq) on the grid −6.8 … 6.8 mm: tan γe = λ for every amplitude (a cone),
  // also ŷ = 6.8 mm whose turning points are the table's ends. An equilibrium 0.25 nm off
  // centre (Δr offset by 1e-10 m) made S(6.8) ≠ S(−6.8) by 1e-12 m², and the edge case
  // returned tan γe = 0, "infinite_wavelength".
  constexpr double kLambda = 0.2;
  constexpr double kQuadratureTol = 1e-9;
  for (double offset : {0.0, 1e-10, -1e-10}) {
    const DeltaRFunction dr =
        Tabulate(0.0068, 1e-4, [&](double y) { return 2.0 * kLambda * y + offset; });
    const std::vector<ConicityPoint> k = KinematicEquivalentConicity(dr, {0.0067, 0.0068});
    for (const ConicityPoint& p : k) {
      EXPECT_EQ(p.status, ConicityStatus::kOk) << offset << " " << p.amplitude_m;
      EXPECT_TRUE(CompareRelative(p.tan_gamma_e, kLambda, kQuadratureTol))
          << offset << " " << p.amplitude_m;
    }
    EXPECT_NEAR(k[1].y_lower_m, -0.0068, 1e-15);
    EXPECT_NEAR(k[1].y_upper_m, 0.0068, 1e-15);
  }
  // An asymmetric Δr (2λy + κy², κ = 10 1/m): the oscillation of amplitude 6.8 mm about
  // y = 0 needs a lower turning point 0.39 mm below the table (S(y) = λy² + κy³/3 and
  // S(y1) = S(y1 + 2ŷ) give y1 ≈ −ŷ − κŷ²/(6λ)): no value.
  const DeltaRFunction asym =
      Tabulate(0.0068, 1e-4, [&](double y) { return 2.0 * kLambda * y + 10.0 * y * y; });
  const ConicityPoint edge = KinematicEquivalentConicity(asym, {0.0068})[0];
  EXPECT_EQ(edge.status, ConicityStatus::kOutOfRange);
}

TEST(EquivalentConicityTest, NonMonotoneDeltaRBetweenTheTurningPointsHasNoValue) {
  // Odd Δr (mm): y on [0, 1], 2 − y on [1, 3], y − 4 beyond. S(y) = ∫Δr is even with
  // S(2) = 1, S(4) = 0, S(5) = 0.5, S(5.5) = 1.125 (mm²). At ŷ = 5 mm the turning points are
  // ±5 mm, and S(±2 mm) = 1 > C = 0.5: the wheelset turns back at 2 mm. It is no
  // oscillation of amplitude 5 mm, and its wavelength is finite: no value, not tan γe = 0
  // ("infinite_wavelength" before). At ŷ = 5.5 mm, C = 1.125 > 1: it passes over.
  const DeltaRFunction dr = Tabulate(0.007, 1e-4, [](double y) {
    const double a = std::abs(y) * 1e3;
    const double v = a <= 1.0 ? a : a <= 3.0 ? 2.0 - a : a - 4.0;
    return (y < 0.0 ? -v : v) * 1e-3;
  });
  const std::vector<ConicityPoint> k = KinematicEquivalentConicity(dr, {0.005, 0.0055});
  EXPECT_EQ(k[0].status, ConicityStatus::kNoOscillation);
  EXPECT_STREQ(ToString(k[0].status), "no_oscillation");
  EXPECT_EQ(k[1].status, ConicityStatus::kOk);
  EXPECT_GT(k[1].tan_gamma_e, 0.0);
}

TEST(EquivalentConicityTest, DeltaRFileFormats) {
  const DeltaRFunction one =
      ParseDeltaRTable("-0.2\n\n  -0.1 \n0\n0.1\n0.2\n", "d.dat", {-0.2e-3, 0.1e-3});
  ASSERT_EQ(one.y().size(), 5u);
  EXPECT_NEAR(one.y().back(), 0.2e-3, 1e-18);
  EXPECT_NEAR(one.Value(0.05e-3), 0.05e-3, 1e-18);
  const DeltaRFunction two = ParseDeltaRTable("# y dr\n-1 -0.1\n1 0.1\n", "d.dat");
  EXPECT_NEAR(two.Value(0.0), 0.0, 1e-18);
  auto message = [](const std::string& text, DeltaRGrid g) {
    try {
      ParseDeltaRTable(text, "d.dat", g);
    } catch (const ProfileError& e) {
      return std::string(e.what());
    }
    return std::string("no error");
  };
  EXPECT_EQ(message("1\n2\n", {}),
            "d.dat: error: one Δr value per line: the grid (y start and y step) must be given");
  EXPECT_EQ(message("1 1\n2\n", {}), "d.dat:2: error: 1 value(s) here but 2 on line 1");
  EXPECT_EQ(message("1 1\n0 2\n", {}), "d.dat:2: error: y = 0 mm does not increase (previous line: 1 mm)");
  EXPECT_EQ(message("1\nx\n", {0.0, 1e-4}), "d.dat:2:1: error: Δr value \"x\" is not a finite number");
  EXPECT_EQ(message("1 1\n2 2\n", {0.0, 1e-4}),
            "d.dat:1: error: the file gives y in its first column; a y start and step are not "
            "used with it");
  // The Standard's file: 137 values, blank lines between them.
  const DeltaRFunction e1 = ReadDeltaRFile(kEn15302 / "dr_ce_E1.dat", {-6.8e-3, 1e-4});
  EXPECT_EQ(e1.y().size(), 137u);
  EXPECT_NEAR(e1.Value(0.0001), 0.032e-3, 1e-15);
}

using BenchmarkRow = testing::En15302BenchmarkRow;

std::vector<BenchmarkRow> ReadBenchmark(int c) { return testing::ReadEn15302Benchmark(c); }

// The band limits are printed to 3 decimals: a value within half a unit of the last digit
// of a limit is inside.
constexpr double kPrintedTol = 5e-4;

TEST(EquivalentConicityTest, En15302BenchmarkFromTheStandardsDeltaR) {
  // The Standard's method on the Standard's Δr: must reproduce tan γe to the reference's
  // rounding (3 decimals) at every ŷ whose turning points lie inside the Δr table
  // (|y| ≤ 6.8 mm for E1–E3, 7.1 mm for E4); ben_En.dat continues to ŷ = 7.5 mm, which
  // needs Δr beyond the file (those ŷ are checked from the profiles below).
  for (int c = 1; c <= 4; ++c) {
    SCOPED_TRACE("case E" + std::to_string(c));
    const double y0 = c == 4 ? -7.1e-3 : -6.8e-3;
    const DeltaRFunction dr =
        ReadDeltaRFile(kEn15302 / ("dr_ce_E" + std::to_string(c) + ".dat"), {y0, 1e-4});
    const std::vector<BenchmarkRow> ben = ReadBenchmark(c);
    ASSERT_EQ(ben.size(), 66u);
    std::vector<double> amps;
    for (const auto& r : ben) amps.push_back(r.amplitude_mm * 1e-3);
    const auto k = KinematicEquivalentConicity(dr, amps);
    double worst = 0.0, worst_at = 0.0;
    int checked = 0;
    for (std::size_t i = 0; i < ben.size(); ++i) {
      if (amps[i] > -y0 + 1e-12) {
        EXPECT_EQ(k[i].status, ConicityStatus::kOutOfRange) << ben[i].amplitude_mm;
        continue;
      }
      ++checked;
      ASSERT_TRUE(k[i].status == ConicityStatus::kOk ||
                  k[i].status == ConicityStatus::kInfiniteWavelength)
          << ben[i].amplitude_mm;
      const double t = k[i].tan_gamma_e;
      EXPECT_LE(t, ben[i].upper + kPrintedTol) << "ŷ = " << ben[i].amplitude_mm;
      EXPECT_GE(t, ben[i].lower - kPrintedTol) << "ŷ = " << ben[i].amplitude_mm;
      const double d = std::abs(t - ben[i].tan_gamma_e);
      if (d > worst) {
        worst = d;
        worst_at = ben[i].amplitude_mm;
      }
    }
    EXPECT_LE(worst, 1e-3);  // the reference's rounding (5e-4) plus margin
    std::cout << "E" << c << " (Standard's Δr): " << checked << " amplitudes, max |Δ tanγe| = "
              << worst << " at ŷ = " << worst_at << " mm\n";
  }
}

ContactGeometry En15302Case(const std::string& wheel) {
  WheelsetTrackSetup s;
  s.wheel_left = s.wheel_right = ReadProfile(kEn15302 / ("RUIC519" + wheel + ".dat"),
                                             ProfileKind::kWheel);
  s.rail_left = s.rail_right = ReadProfile(kEn15302 / "SUIC519A.dat", ProfileKind::kRail);
  s.track_gauge_m = 1.43516;
  s.gauge_reference_z_m = 0.0;  // see contact_geometry.h
  s.back_to_back_m = 1.360;
  return ContactGeometry(s);
}

TEST(EquivalentConicityTest, En15302BenchmarkFromTheProfiles) {
  // The whole chain: reference profiles -> our Δr on ±8 mm -> tan γe at every ŷ of
  // ben_En.dat, within Annex F's wider band (the jumps of Δr sit within ±0.1 mm of the
  // Standard's, which moves the steep rises of tan γe(ŷ) by as much); cases E1 and E3 also
  // within the strict band everywhere.
  const char* wheels[] = {"A", "B", "H", "I"};
  for (int c = 1; c <= 4; ++c) {
    const ContactGeometry g = En15302Case(wheels[c - 1]);
    const std::vector<BenchmarkRow> ben = ReadBenchmark(c);
    std::vector<double> amps;
    for (const auto& r : ben) amps.push_back(r.amplitude_mm * 1e-3);
    for (RollTreatment roll : {RollTreatment::kIgnore, RollTreatment::kSolve}) {
      const std::string label = std::string("E") + std::to_string(c) +
                                (roll == RollTreatment::kIgnore ? " roll ignored" : " roll solved");
      SCOPED_TRACE(label);
      ContactSearchOptions o;
      o.roll = roll;
      const ContactTable t = ComputeContactTable(g, SymmetricGrid(8e-3, 1e-4), o);
      ASSERT_EQ(t.status, core::SolveStatus::kSuccess) << t.message;
      const auto k = KinematicEquivalentConicity(DeltaRFunction(t.Y(), t.DeltaR()), amps);
      double worst = 0.0, worst_at = 0.0, worst_ratio = 0.0;
      int strict_misses = 0;
      for (std::size_t i = 0; i < ben.size(); ++i) {
        ASSERT_NE(k[i].status, ConicityStatus::kOutOfRange);
        const double tg = k[i].tan_gamma_e;
        EXPECT_LE(tg, ben[i].upper_wide + kPrintedTol) << "ŷ = " << ben[i].amplitude_mm;
        EXPECT_GE(tg, ben[i].lower_wide - kPrintedTol) << "ŷ = " << ben[i].amplitude_mm;
        const bool strict =
            tg <= ben[i].upper + kPrintedTol && tg >= ben[i].lower - kPrintedTol;
        strict_misses += !strict;
        if (c == 1 || c == 3) {
          EXPECT_TRUE(strict) << "ŷ = " << ben[i].amplitude_mm << ": " << tg;
        }
        const double d = std::abs(tg - ben[i].tan_gamma_e);
        const double tol = std::min(0.05, 0.5 * ben[i].tan_gamma_e);
        if (d > worst) {
          worst = d;
          worst_at = ben[i].amplitude_mm;
        }
        if (tol > 0.0) worst_ratio = std::max(worst_ratio, d / tol);
      }
      std::cout << label << ": max |Δ tanγe| = " << worst << " at ŷ = " << worst_at
                << " mm, max |Δ|/tol = " << worst_ratio << ", outside the strict band at "
                << strict_misses << " of " << ben.size() << " ŷ\n";
    }
  }
}

TEST(EquivalentConicityTest, ConeProfilesGiveTheirConicity) {
  // The whole chain on cones (z_w = λ s) over knife-edge rails: Δr = 2λy exactly without
  // roll (contact_geometry_test.cc), hence tan γe = λ at every amplitude.
  const double lambda = 0.04;
  std::vector<double> s, zs;
  for (double v = -0.07; v <= 0.06 + 1e-12; v += 0.01) {
    s.push_back(v);
    zs.push_back(lambda * v);
  }
  WheelsetTrackSetup st;
  st.wheel_left = st.wheel_right = Profile(s, zs, ProfileInterpolation::kLinear);
  st.rail_left = st.rail_right =
      Profile({-0.04, 0.0, 0.04}, {-0.02, 0.0, -0.02}, ProfileInterpolation::kLinear);
  st.track_gauge_m = 2.0 * (0.75 - 0.028);
  const ContactGeometry g(st);
  ContactSearchOptions o;
  o.roll = RollTreatment::kIgnore;
  const ContactTable t = ComputeContactTable(g, SymmetricGrid(0.01, 1e-4), o);
  ASSERT_EQ(t.status, core::SolveStatus::kSuccess);
  const auto k = KinematicEquivalentConicity(DeltaRFunction(t.Y(), t.DeltaR()),
                                             AmplitudeGrid(5e-4, 5e-4, 0.01));
  for (const auto& p : k) {
    ASSERT_EQ(p.status, ConicityStatus::kOk);
    EXPECT_TRUE(CompareRelative(p.tan_gamma_e, lambda, 1e-9)) << p.amplitude_m;
  }
}

// EN 15302 Annex E's asymmetric cases, reference values as coded in
// criogenox/B_ECC-Equivalent-Conicity-Calculation, data/ben_E5.dat and ben_E9.dat (MIT,
// © 2023 Emilio Tamburini; not among the shared data files, so the rows used are quoted
// here): ŷ (mm), tan γe, upper and lower limit of the strict band.
//   E5: R-UIC519-A on both sides, wheel diameters 920 (right) / 918 (left) mm.
//   E9: R-UIC519-A right, R-UIC519-B left, 920 / 920 mm.
TEST(EquivalentConicityTest, En15302AsymmetricCasesE5AndE9) {
  struct Row {
    double amplitude_mm, tan_gamma_e, upper, lower;
  };
  const std::vector<Row> e5 = {{1.0, 0.280, 0.330, 0.230}, {2.0, 0.272, 0.322, 0.222},
                               {3.0, 0.261, 0.311, 0.211}, {4.0, 0.269, 0.319, 0.219},
                               {5.0, 0.307, 0.357, 0.257}, {6.0, 0.395, 0.445, 0.345},
                               {7.0, 0.492, 0.542, 0.442}};
  const std::vector<Row> e9 = {{1.0, 0.137, 0.187, 0.087}, {2.0, 0.104, 0.154, 0.054},
                               {3.0, 0.132, 0.182, 0.082}, {4.0, 0.225, 0.275, 0.175},
                               {5.0, 0.271, 0.321, 0.221}, {6.0, 0.307, 0.357, 0.257},
                               {7.0, 0.493, 0.543, 0.443}};
  const Profile a = ReadProfile(kEn15302 / "RUIC519A.dat", ProfileKind::kWheel);
  const Profile b = ReadProfile(kEn15302 / "RUIC519B.dat", ProfileKind::kWheel);
  const Profile rail = ReadProfile(kEn15302 / "SUIC519A.dat", ProfileKind::kRail);
  for (int c : {5, 9}) {
    WheelsetTrackSetup s;
    s.wheel_right = a;
    s.wheel_left = c == 5 ? a : b;
    s.rail_left = s.rail_right = rail;
    s.track_gauge_m = 1.43516;
    s.gauge_reference_z_m = 0.0;
    s.back_to_back_m = 1.360;
    s.nominal_radius_right_m = 0.460;
    s.nominal_radius_left_m = c == 5 ? 0.459 : 0.460;
    const ContactGeometry g(s);
    const std::vector<Row>& ref = c == 5 ? e5 : e9;
    std::vector<double> amps;
    for (const Row& r : ref) amps.push_back(r.amplitude_mm * 1e-3);
    for (RollTreatment roll : {RollTreatment::kIgnore, RollTreatment::kSolve}) {
      SCOPED_TRACE("E" + std::to_string(c) +
                   (roll == RollTreatment::kIgnore ? " roll ignored" : " roll solved"));
      ContactSearchOptions o;
      o.roll = roll;
      const ContactTable t = ComputeContactTable(g, SymmetricGrid(9e-3, 1e-4), o);
      ASSERT_EQ(t.status, core::SolveStatus::kSuccess) << t.message;
      if (c == 5 && roll == RollTreatment::kIgnore) {
        // Centred, each wheel on its own rail as for 920/920 mm: r_L − r_R = 459 − 460 mm.
        // (With roll the smaller left wheel tilts the wheelset and both contacts move.)
        EXPECT_NEAR(t.states[90].DeltaR(), -1e-3, 1e-12);
      }
      const auto k = KinematicEquivalentConicity(DeltaRFunction(t.Y(), t.DeltaR()), amps);
      double worst = 0.0;
      for (std::size_t i = 0; i < ref.size(); ++i) {
        ASSERT_EQ(k[i].status, ConicityStatus::kOk);
        EXPECT_LE(k[i].tan_gamma_e, ref[i].upper + kPrintedTol) << ref[i].amplitude_mm;
        EXPECT_GE(k[i].tan_gamma_e, ref[i].lower - kPrintedTol) << ref[i].amplitude_mm;
        worst = std::max(worst, std::abs(k[i].tan_gamma_e - ref[i].tan_gamma_e));
      }
      std::cout << "E" << c << (roll == RollTreatment::kIgnore ? " roll ignored" : " roll solved")
                << ": max |Δ tanγe| = " << worst << " at ŷ = 1 … 7 mm\n";
    }
  }
}

}  // namespace
}  // namespace railfreq::contact
