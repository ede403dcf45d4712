#include "railfreq/contact/kalker.h"

#include <algorithm>
#include <cmath>
#include <stdexcept>

#include <gtest/gtest.h>

#include "support/compare_matrices.h"

namespace railfreq::contact {
namespace {

using testing::CompareRelative;

constexpr double kPi = 3.14159265358979323846;

std::array<double, 4> AsArray(const KalkerCoefficients& c) { return {c.c11, c.c22, c.c23, c.c33}; }
std::array<std::array<double, 3>, 4> AsArray(const KalkerTableRow& r) {
  return {r.c11, r.c22, r.c23, r.c33};
}

TEST(KalkerTest, ReproducesEveryTableNodeExactly) {
  for (int branch = 0; branch < 2; ++branch) {
    const auto& table = branch == 0 ? KalkerTableAOverBAtMostOne() : KalkerTableBOverAAtMostOne();
    for (const KalkerTableRow& row : table) {
      const double a_over_b = branch == 0 ? row.g : 1.0 / row.g;
      for (int k = 0; k < 3; ++k) {
        const KalkerCoefficients c = KalkerLinearCoefficients(a_over_b, kKalkerPoissonNodes[k]);
        const auto expected = AsArray(row);
        const auto got = AsArray(c);
        for (int j = 0; j < 4; ++j) {
          EXPECT_EQ(got[j], expected[j][k]) << "branch " << branch << " g " << row.g << " nu "
                                            << kKalkerPoissonNodes[k] << " C" << j;
        }
        EXPECT_FALSE(c.clamped);
      }
    }
  }
}

TEST(KalkerTest, ReproducesThePartialTableOfContactMd) {
  // Kalker, Three-dimensional elastic bodies in rolling contact (Kluwer 1990), table E.3:
  // a second transcription, independent of the one in kalker.cc. Values for ν = 0 / 0.25 / 0.5.
  struct Row {
    double a_over_b;
    double c11[3], c22[3], c23[3];
  };
  const Row rows[] = {
      {0.1, {2.51, 3.31, 4.85}, {2.51, 2.52, 2.53}, {0.334, 0.473, 0.731}},
      {0.5, {2.88, 3.62, 4.83}, {2.88, 3.01, 3.14}, {0.827, 0.929, 1.07}},
      {1.0, {3.40, 4.12, 5.20}, {3.40, 3.67, 3.98}, {1.33, 1.47, 1.63}},
      {10.0, {10.7, 11.7, 12.9}, {10.7, 12.8, 16.0}, {12.2, 14.6, 18.0}},  // b/a = 0.1
  };
  for (const Row& r : rows) {
    for (int k = 0; k < 3; ++k) {
      const KalkerCoefficients c = KalkerLinearCoefficients(r.a_over_b, kKalkerPoissonNodes[k]);
      EXPECT_EQ(c.c11, r.c11[k]) << r.a_over_b << " " << k;
      EXPECT_EQ(c.c22, r.c22[k]) << r.a_over_b << " " << k;
      EXPECT_EQ(c.c23, r.c23[k]) << r.a_over_b << " " << k;
    }
  }
}

TEST(KalkerTest, InterpolationLiesBetweenNeighbours) {
  // Between two ν nodes at a tabulated g, and inside the four corners of a (g, ν) cell.
  for (int branch = 0; branch < 2; ++branch) {
    const auto& table = branch == 0 ? KalkerTableAOverBAtMostOne() : KalkerTableBOverAAtMostOne();
    for (int i = 0; i < 10; ++i) {
      const int i1 = std::min(i + 1, 9);
      for (int k = 0; k < 2; ++k) {
        for (int s = 0; s <= 20; ++s) {
          const double nu = kKalkerPoissonNodes[k] + 0.25 * s / 20.0;
          for (int t = 0; t <= (i1 == i ? 0 : 10); ++t) {
            const double g = table[i].g + (table[i1].g - table[i].g) * t / 10.0;
            const double a_over_b = branch == 0 ? g : 1.0 / g;
            const auto got = AsArray(KalkerLinearCoefficients(a_over_b, nu));
            const auto lo = AsArray(table[i]);
            const auto hi = AsArray(table[i1]);
            for (int j = 0; j < 4; ++j) {
              // At a tabulated g only that row's two ν neighbours count.
              double cmin = std::min(lo[j][k], lo[j][k + 1]);
              double cmax = std::max(lo[j][k], lo[j][k + 1]);
              if (t == 10) {
                cmin = std::min(hi[j][k], hi[j][k + 1]);
                cmax = std::max(hi[j][k], hi[j][k + 1]);
              } else if (t > 0) {
                cmin = std::min({cmin, hi[j][k], hi[j][k + 1]});
                cmax = std::max({cmax, hi[j][k], hi[j][k + 1]});
              }
              EXPECT_GE(got[j], cmin * (1.0 - 1e-15)) << branch << " g " << g << " nu " << nu;
              EXPECT_LE(got[j], cmax * (1.0 + 1e-15)) << branch << " g " << g << " nu " << nu;
            }
          }
        }
      }
    }
  }
}

TEST(KalkerTest, TableIdentitiesHold) {
  const auto& lo = KalkerTableAOverBAtMostOne();
  const auto& hi = KalkerTableBOverAAtMostOne();
  // The two branches meet at a circle.
  for (int k = 0; k < 3; ++k) {
    EXPECT_EQ(lo[9].c11[k], hi[9].c11[k]);
    EXPECT_EQ(lo[9].c22[k], hi[9].c22[k]);
    EXPECT_EQ(lo[9].c23[k], hi[9].c23[k]);
    EXPECT_EQ(lo[9].c33[k], hi[9].c33[k]);
  }
  // With ν = 0 longitudinal and lateral creepage are indistinguishable: C11 = C22.
  for (int i = 0; i < 10; ++i) {
    EXPECT_EQ(lo[i].c11[0], lo[i].c22[0]) << i;
    EXPECT_EQ(hi[i].c11[0], hi[i].c22[0]) << i;
  }
  // Continuity through a/b = 1 and monotonicity in a/b: C22, C23 grow, C33 falls; C11 grows
  // except at ν near 0.5 (the table has 4.85, 4.81, 4.80 at a/b = 0.1, 0.2, 0.3, ν = 0.5).
  for (double nu : {0.0, 0.1, 0.28, 0.5}) {
    const KalkerCoefficients below = KalkerLinearCoefficients(1.0 - 1e-9, nu);
    const KalkerCoefficients above = KalkerLinearCoefficients(1.0 + 1e-9, nu);
    EXPECT_TRUE(CompareRelative(below.c11, above.c11, 1e-7));
    EXPECT_TRUE(CompareRelative(below.c33, above.c33, 1e-7));
    KalkerCoefficients prev = KalkerLinearCoefficients(0.1, nu);
    for (int i = 1; i <= 200; ++i) {
      const double a_over_b = 0.1 * std::pow(100.0, i / 200.0);
      const KalkerCoefficients c = KalkerLinearCoefficients(a_over_b, nu);
      if (nu <= 0.28) {
        EXPECT_GE(c.c11, prev.c11) << a_over_b;
      }
      EXPECT_GE(c.c22, prev.c22) << a_over_b;
      EXPECT_GE(c.c23, prev.c23) << a_over_b;
      EXPECT_LE(c.c33, prev.c33) << a_over_b;
      prev = c;
    }
  }
}

TEST(KalkerTest, TableEdgesAgreeWithSlenderAsymptotes) {
  // Kalker's g → 0 expansions against the table at g = 0.1: within 6.5 % (worst C23 at
  // a/b = 0.1, ν = 0.5: 6.0 %). Checks the transcription at both ends of the table.
  for (double nu : kKalkerPoissonNodes) {
    for (double a_over_b : {0.1, 10.0}) {
      const KalkerCoefficients t = KalkerLinearCoefficients(a_over_b, nu);
      const KalkerCoefficients a = KalkerSlenderAsymptotes(a_over_b, nu);
      EXPECT_TRUE(CompareRelative(a.c11, t.c11, 0.065)) << a_over_b << " " << nu;
      EXPECT_TRUE(CompareRelative(a.c22, t.c22, 0.065)) << a_over_b << " " << nu;
      EXPECT_TRUE(CompareRelative(a.c23, t.c23, 0.065)) << a_over_b << " " << nu;
      EXPECT_TRUE(std::isnan(a.c33));
    }
  }
  // The a/b → 0 limits are exact closed forms.
  const KalkerCoefficients a = KalkerSlenderAsymptotes(0.01, 0.3);
  EXPECT_DOUBLE_EQ(a.c11, kPi * kPi / (4.0 * 0.7));
  EXPECT_DOUBLE_EQ(a.c22, kPi * kPi / 4.0);
}

TEST(KalkerTest, ClampsOutsideTheTableWithFlag) {
  const KalkerCoefficients edge_lo = KalkerLinearCoefficients(0.1, 0.3);
  const KalkerCoefficients below = KalkerLinearCoefficients(0.05, 0.3);
  EXPECT_TRUE(below.clamped);
  EXPECT_EQ(below.c11, edge_lo.c11);
  EXPECT_EQ(below.c33, edge_lo.c33);
  const KalkerCoefficients edge_hi = KalkerLinearCoefficients(10.0, 0.3);
  const KalkerCoefficients above = KalkerLinearCoefficients(25.0, 0.3);
  EXPECT_TRUE(above.clamped);
  EXPECT_EQ(above.c22, edge_hi.c22);
  EXPECT_EQ(above.c23, edge_hi.c23);
  EXPECT_FALSE(edge_lo.clamped);
  EXPECT_FALSE(edge_hi.clamped);
}

// ∂C/∂(a/b) of the interpolant: inside a table interval the interpolant is linear in g (so
// in a/b for a/b ≤ 1, in b/a above), and a difference with a step of 1e-7 of a/b agrees to
// round-off (~1e-9 relative; the O(h) curvature of b/a on a/b > 1 is ~1e-7 relative in a
// one-sided difference). At a node the derivative is that of the larger-g interval, i.e. a
// one-sided difference towards larger g: towards larger a/b on a/b < 1, smaller a/b on
// a/b > 1 and at a/b = 1. Clamped: 0.
TEST(KalkerTest, DerivativeInAOverBIsThatOfTheInterpolant) {
  const double nu = 0.3;
  // (C(q + h) − C(q − h'))/(h + h') with h' = h (central) or h' = 0 (one-sided, h of any sign).
  auto expect_slope = [nu](double q, double h, bool central) {
    KalkerCoefficients d;
    const KalkerCoefficients c = KalkerLinearCoefficients(q, nu, &d);
    const KalkerCoefficients plain = KalkerLinearCoefficients(q, nu);
    EXPECT_EQ(c.c11, plain.c11);
    EXPECT_EQ(c.c33, plain.c33);
    EXPECT_FALSE(d.clamped);
    const double back = central ? h : 0.0;
    const std::array<double, 4> dv = AsArray(d);
    const std::array<double, 4> pv = AsArray(KalkerLinearCoefficients(q + h, nu));
    const std::array<double, 4> mv = AsArray(KalkerLinearCoefficients(q - back, nu));
    for (int i = 0; i < 4; ++i) {
      const double fd = (pv[i] - mv[i]) / (h + back);
      EXPECT_NEAR(dv[i], fd, 1e-6 * std::abs(fd)) << "a/b = " << q << ", coefficient " << i;
      EXPECT_NE(dv[i], 0.0);
    }
  };
  for (double q : {0.13, 0.37, 0.55, 0.96, 1.04, 1.6, 2.9, 7.3}) expect_slope(q, 1e-7 * q, true);
  expect_slope(0.5, 1e-7, false);    // g = 0.5 on [0.5, 0.6]
  expect_slope(1.0, -1e-7, false);   // [0.9, 1] of a/b ≤ 1
  expect_slope(2.0, -2e-7, false);   // g = b/a = 0.5 on [0.5, 0.6]
  for (double q : {0.05, 25.0}) {
    KalkerCoefficients d;
    EXPECT_TRUE(KalkerLinearCoefficients(q, nu, &d).clamped);
    EXPECT_EQ(d.c11, 0.0);
    EXPECT_EQ(d.c23, 0.0);
    EXPECT_TRUE(d.clamped);
  }
}

TEST(KalkerTest, C11AgreesWithContactExactTheoryAtSmallCreepage) {
  // eve70a/CONTACT examples/tractcurv.ref_out, case 1: Kalker's exact theory solved
  // numerically (1384 elements in contact) for a = 6.304 mm, b = 12.61 mm, G = 82000 N/mm²,
  // ν = 0.28, ξ = 1e-5: FX = −247.0 N (2 of 1384 elements slip: linear regime). So
  // C11 = −FX / (G a b ξ) = 3.789; the table gives 3.734 — 1.5 %, the discretisation
  // error of that run; allow 2 %.
  const double c11_contact = 247.0 / (82000.0 * 6.304 * 12.61 * 1e-5);
  const KalkerCoefficients c = KalkerLinearCoefficients(6.304 / 12.61, 0.28);
  EXPECT_TRUE(CompareRelative(c.c11, c11_contact, 0.02));
}

TEST(KalkerTest, RejectsInvalidArguments) {
  EXPECT_THROW(KalkerLinearCoefficients(0.0, 0.3), std::invalid_argument);
  EXPECT_THROW(KalkerLinearCoefficients(-1.0, 0.3), std::invalid_argument);
  EXPECT_THROW(KalkerLinearCoefficients(std::nan(""), 0.3), std::invalid_argument);
  EXPECT_THROW(KalkerLinearCoefficients(1.0, -0.1), std::invalid_argument);
  EXPECT_THROW(KalkerLinearCoefficients(1.0, 0.51), std::invalid_argument);
  EXPECT_THROW(KalkerSlenderAsymptotes(1.0, 0.6), std::invalid_argument);
}

}  // namespace
}  // namespace railfreq::contact
